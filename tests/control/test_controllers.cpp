// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>

#include "glidetrack/control/backstepping.h"
#include "glidetrack/control/pid.h"
#include "glidetrack/references/paper_references.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;

namespace {

State gliding_state() {
  State s;
  s.x << 0.4, 0.3, 0.5, 0.0, -0.7, 0.6, 0.035, 0.002, 0.02, 0.0, 0.001, 0.003;
  return s;
}

BacksteppingConfig config(BacksteppingLaw law, YawChannel yaw, double c = kPi / 9.0) {
  BacksteppingConfig k;
  k.law = law;
  k.yaw = yaw;
  k.errors.c = c;
  // Generous limits, so that the law's own solution acts unchanged.
  k.limits.m0 = {-10, 10, 1e6};
  k.limits.rp1 = {-10, 10, 1e6};
  k.limits.delta = {-100, 100, 1e6};
  return k;
}

Eigen::Vector3d target(const ErrorDynamics& ed, const BacksteppingGains& k) {
  return {-k.k1 * ed.zeta[0] - k.k_z * ed.e_a[0], -k.k2 * ed.zeta[1] - k.k_psi * ed.e_a[1],
          -k.k3 * ed.zeta[2] - k.k_xi * ed.e_a[2]};
}

}  // namespace

TEST(Backstepping, FullLawSolvesEq11Exactly) {
  // Given the full law with the faithful yaw row and no saturation
  const GliderModel model(miniglider_params());
  BacksteppingController c(model, config(BacksteppingLaw::kFull, YawChannel::kFaithful));
  const State s = gliding_state();
  const ReferenceSample r = linear_glide_reference().sample(10.0);
  // When the command is computed
  const Input u = c.compute(s, r, 10.0, ControlContext{Input{0.0, 0.0, 0.0}, 0.01});
  // Then the three target dynamics of Eq. (10) hold at that input
  const ErrorDynamics& ed = c.last();
  const Eigen::Vector3d got = ed.zeta_dot(u.m0, u.rp1, u.delta);
  const Eigen::Vector3d want = target(ed, c.config().gains);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 1e-9 * (1.0 + std::abs(want[i]))) << i;
}

TEST(Backstepping, SimplifiedLawIsEq19) {
  const GliderModel model(miniglider_params());
  BacksteppingController c(model, config(BacksteppingLaw::kSimplified, YawChannel::kFaithful));
  const State s = gliding_state();
  const ReferenceSample r = linear_glide_reference().sample(10.0);
  const Input u = c.compute(s, r, 10.0, ControlContext{Input{}, 0.01});
  const ErrorDynamics& ed = c.last();
  const BacksteppingGains& k = c.config().gains;
  const Eigen::Vector3d G = target(ed, k) - ed.f5;
  // u3 = Gamma2 / f23, u1 = (Gamma1 - f13 u3 - f14 u3^2) / f11, u2 = Gamma3 / f32, each returned
  // within its range (bounded_command)
  const ActuatorLimits& lim = c.config().limits;
  EXPECT_NEAR(u.delta, clamp_to_range(lim.delta, G[1] / ed.F(1, 2)), 1e-12 * std::abs(u.delta));
  EXPECT_NEAR(u.m0, clamp_to_range(lim.m0, (G[0] - ed.F(0, 2) * u.delta - ed.F(0, 3) * u.delta * u.delta) / ed.F(0, 0)),
              1e-12);
  EXPECT_NEAR(u.rp1, clamp_to_range(lim.rp1, G[2] / ed.F(2, 1)), 1e-12);
  // and its f_ij are those of phi = 0, eta_ddot = 0: rp1 and m0 leave the yaw row
  EXPECT_EQ(ed.F(1, 0), 0.0);
  EXPECT_EQ(ed.F(1, 1), 0.0);
}

TEST(Backstepping, DepthUsesTheTailAngleThatWillAct) {
  // Given a tail rate limit, the m0 row is solved with the rate-limited tail angle
  const GliderModel model(miniglider_params());
  BacksteppingConfig k = config(BacksteppingLaw::kSimplified, YawChannel::kFaithful);
  k.limits = ActuatorLimits::paper();
  BacksteppingController c(model, k);
  const State s = gliding_state();
  const ReferenceSample r = linear_glide_reference().sample(10.0);
  const ControlContext ctx{Input{0.0, 0.0, 0.3}, 0.1};
  const Input u = c.compute(s, r, 10.0, ctx);
  const double acting = channel_step(k.limits.delta, 0.3, u.delta, 0.1);
  const ErrorDynamics& ed = c.last();
  const Eigen::Vector3d G = target(ed, k.gains) - ed.f5;
  EXPECT_NE(acting, u.delta);
  EXPECT_NEAR(u.m0, clamp_to_range(k.limits.m0, (G[0] - ed.F(0, 2) * acting - ed.F(0, 3) * acting * acting) / ed.F(0, 0)),
              1e-12);
}

TEST(Backstepping, BaselineIsTheSameDesignWithCZero) {
  const GliderModel model(miniglider_params());
  BacksteppingController b(model, config(BacksteppingLaw::kFull, YawChannel::kSideslip, 0.0));
  const State s = gliding_state();
  const ReferenceSample r = linear_glide_reference().sample(10.0);
  b.compute(s, r, 10.0, ControlContext{Input{}, 0.01});
  EXPECT_DOUBLE_EQ(b.last().e_a[2], b.last().errors.e_theta);
}

TEST(Backstepping, SideslipYawTurnsTowardTheTarget) {
  // Given the target to the left of the heading (e_psi > 0)
  const GliderModel model(miniglider_params());
  BacksteppingController c(model, config(BacksteppingLaw::kFull, YawChannel::kSideslip));
  State s = gliding_state();
  s.x[kPsi] = 0.0;
  s.x[kV2] = 0.0;
  s.x[kW3] = 0.0;
  ReferenceSample r;
  r.P << 0.4, 3.3, 0.5, -0.7;  // 3 m to the left
  const Input u = c.compute(s, r, 0.0, ControlContext{Input{}, 0.01});
  ASSERT_GT(c.last().e_a[1], 0.0);
  // Then the tail deflects negative, the direction that yaws the vehicle to +psi
  // through the sideslip path (docs/notation.md)
  EXPECT_LT(u.delta, 0.0);
}

TEST(Backstepping, RejectsBadGains) {
  const GliderModel model(miniglider_params());
  BacksteppingConfig k;
  k.gains.k1 = 0.0;
  EXPECT_THROW(BacksteppingController(model, k), std::invalid_argument);
  k = BacksteppingConfig{};
  k.errors.c = 1.6;
  EXPECT_THROW(BacksteppingController(model, k), std::invalid_argument);
}

TEST(Pid, SignsFollowTheModel) {
  PidController pid(PidConfig{});
  State s = gliding_state();
  ReferenceSample r;
  // deeper, more nose-up and more to the left than now
  r.P << s.x[kX] + std::cos(s.x[kPsi] + 0.3), s.x[kY] + std::sin(s.x[kPsi] + 0.3), s.x[kZ] + 0.01, s.x[kTheta] + 0.01;
  const Input u = pid.compute(s, r, 0.0, ControlContext{Input{}, 0.01});
  EXPECT_GT(u.m0, 0.0);     // heavier to sink
  EXPECT_LT(u.rp1, 0.0);    // mass aft to pitch up
  EXPECT_LT(u.delta, 0.0);  // negative tail to yaw to +psi
}

TEST(Pid, IntegratorDoesNotWindUpInSaturation) {
  // Given an output that is saturated and an error pushing further into the limit
  const PidGains g{1.0, 0.5, 0.0};
  const ChannelLimits lim{-0.01, 0.01, 1.0};
  double integral = 0.0;
  for (int i = 0; i < 1000; ++i) pid_update(g, lim, +1.0, 1.0, 0.0, 0.1, true, integral);
  // Then the integral does not grow
  EXPECT_EQ(integral, 0.0);
  // When the error reverses, the output leaves saturation at once
  const double u = pid_update(g, lim, +1.0, -0.001, 0.0, 0.1, true, integral);
  EXPECT_LT(u, lim.max);
  // And away from saturation the integral accumulates normally
  double i2 = 0.0;
  for (int i = 0; i < 10; ++i) pid_update(g, {-100, 100, 1}, +1.0, 1.0, 0.0, 0.1, true, i2);
  EXPECT_NEAR(i2, 1.0, 1e-12);
}

TEST(Pid, DerivativeActsOnTheMeasuredError) {
  const PidGains g{0.0, 0.0, 2.0};
  const ChannelLimits lim{-100, 100, 1.0};
  double integral = 0.0;
  // first sample: no previous error, no derivative kick
  EXPECT_EQ(pid_update(g, lim, 1.0, 5.0, 5.0, 0.1, false, integral), 0.0);
  EXPECT_NEAR(pid_update(g, lim, 1.0, 5.1, 0.1, 0.1, true, integral), 2.0, 1e-12);
}
