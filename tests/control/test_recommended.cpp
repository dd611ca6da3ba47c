// SPDX-License-Identifier: BSD-3-Clause
// The recommended design (docs/control.md): glide-path scheduling on the along-track error and
// integral action in depth and across the track, on top of the proposed law.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "glidetrack/control/backstepping.h"
#include "glidetrack/control/controller_config.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/model/steady_glide.h"
#include "glidetrack/references/paper_references.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;

namespace {

BacksteppingConfig proposed() {
  BacksteppingConfig k;
  k.errors.c = kPi / 9.0;
  k.yaw = YawChannel::kTurnRate;
  return k;
}

BacksteppingConfig scheduled(double k_t, double k_i = 0.0, double max_ratio = 0.3) {
  BacksteppingConfig k = proposed();
  k.glide_path.k_t = k_t;
  k.glide_path.k_i = k_i;
  k.glide_path.max_ratio = max_ratio;
  k.glide_path.fold_margin = 0.1;
  return k;
}

// The robot on the Sec. 4.2 linear glide at time t, displaced by `along` [m] along the
// reference's horizontal direction (positive: ahead of P_d) and `across` [m] to its left.
State on_linear_glide(double t, double along, double across = 0.0) {
  const LinearGlide ref = linear_glide_reference();
  const ReferenceSample r = ref.sample(t);
  const Eigen::Vector2d t_hat = r.P_dot.head<2>().normalized();
  const Eigen::Vector2d n_hat(-t_hat[1], t_hat[0]);
  State s;
  s.x.setZero();
  s.x.head<2>() = r.P.head<2>() + along * t_hat + across * n_hat;
  s.x[kZ] = r.P[2];
  s.x[kTheta] = r.P[3];
  s.x[kPsi] = std::atan2(t_hat[1], t_hat[0]);
  s.x[kV1] = 0.04;
  s.x[kV3] = 0.003;
  return s;
}

std::vector<ControllerSpec> read(const std::string& yaml, const std::vector<std::string>& names) {
  return read_controller_presets(ConfigNode::parse(yaml, "presets.yaml"), names, ActuatorLimits::paper());
}

// The message with which the reader refuses preset "r" of `yaml` (empty, and a failure, if it
// accepts it).
std::string refusal(const std::string& yaml) {
  try {
    read(yaml, {"r"});
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "the reader accepted:\n" << yaml;
  return {};
}

const char* const kPreset =
    "controllers:\n"
    "  r:\n"
    "    type: backstepping\n"
    "    law: full\n"
    "    yaw: turn_rate\n"
    "    c: 0.35\n"
    "    gains: {k_z: 0.08, k_psi: 1, k_xi: 4, k1: 0.9, k2: 0.1, k3: 4}\n"
    "    turn_rate: {k_psi: 0.12, heading_distance: 0.25, tail_budget: 0.6, v_min: 0.002, lookahead: 1.5, "
    "tail_filter: 2.0}\n";

}  // namespace

TEST(GlidePath, WithoutGainsTheLawIsTheProposedOne) {
  const GliderModel model(miniglider_params());
  BacksteppingConfig off = proposed();
  off.glide_path.max_ratio = 0.5;  // bounds alone change nothing
  off.integral.depth_max = 0.5;
  BacksteppingController a(model, proposed()), b(model, off);
  const LinearGlide ref = linear_glide_reference();
  const ControlContext ctx{Input{0.003, 0.02, 0.0}, 0.1};
  for (int k = 0; k < 50; ++k) {
    const State s = on_linear_glide(10.0 * k, 0.3 * std::sin(k), 0.2 * std::cos(k));
    const Input ua = a.compute(s, ref.sample(10.0 * k), 10.0 * k, ctx);
    const Input ub = b.compute(s, ref.sample(10.0 * k), 10.0 * k, ctx);
    EXPECT_EQ(ua.m0, ub.m0);
    EXPECT_EQ(ua.rp1, ub.rp1);
    EXPECT_EQ(ua.delta, ub.delta);
  }
}

TEST(GlidePath, BehindTheReferenceGlidesShallowerAheadSteeper) {
  // Given the scheduling on the linear glide (descending), the model's steady pitch for each
  // glide angle theta = gamma + alpha(gamma)
  const GliderModel model(miniglider_params());
  const LinearGlide ref = linear_glide_reference();
  const ControlContext ctx{Input{0.003, 0.02, 0.0}, 0.1};
  auto offset = [&](double along) {
    BacksteppingController c(model, scheduled(0.5));
    c.compute(on_linear_glide(100.0, along), ref.sample(100.0), 100.0, ctx);
    return c.integrators().pitch_offset;
  };
  // When the robot is behind its reference, then the pitch reference moves towards the
  // horizontal; ahead of it, towards the vertical; on it, not at all
  EXPECT_GT(offset(-0.4), 0.0);
  EXPECT_LT(offset(+0.4), 0.0);
  EXPECT_EQ(offset(0.0), 0.0);
  EXPECT_GT(offset(-0.4), offset(-0.2));
  // And far away the wanted speed ratio saturates: the offset is that of max_ratio
  EXPECT_EQ(offset(-50.0), offset(-5.0));
  // which is the model's steady pitch difference between the two glides
  const ReferenceSample r = ref.sample(100.0);
  const double u = r.P_dot.head<2>().norm(), w = r.P_dot[2];
  const HydroCoefficients& h = model.params().hydro;
  const double g_ref = std::atan2(-w, u), g_fast = std::atan2(-w, 1.3 * u);
  const double want = (g_fast + steady_glide_alpha(h, g_fast, 0.6)) - (g_ref + steady_glide_alpha(h, g_ref, 0.6));
  EXPECT_NEAR(offset(-5.0), want, 1e-15);
}

TEST(GlidePath, IntegratorsStayWithinTheirBounds) {
  // Given every integrator on, and a robot held far behind and beside its reference
  const GliderModel model(miniglider_params());
  BacksteppingConfig k = scheduled(0.5, 0.05, 0.4);
  k.integral.cross_track = 0.1;
  k.integral.cross_max = 0.7;
  k.integral.depth = 0.01;
  k.integral.depth_max = 1.5;
  BacksteppingController c(model, k);
  const LinearGlide ref = linear_glide_reference();
  const ControlContext ctx{Input{0.003, 0.02, 0.0}, 0.1};
  for (int i = 0; i < 20000; ++i) {
    State s = on_linear_glide(100.0, -30.0, 20.0);
    s.x[kZ] -= 3.0;  // and above it
    c.compute(s, ref.sample(100.0), 100.0 + 0.1 * i, ctx);
  }
  // Then each integrator has reached its bound and stays there
  const IntegralState& st = c.integrators();
  EXPECT_DOUBLE_EQ(st.sigma_t, 0.4);  // behind: the wanted speed ratio at +max_ratio
  EXPECT_DOUBLE_EQ(st.sigma_n, -0.7);  // left of the track: aim to its right
  // (the depth integrator holds while the pump is saturated, so it need not reach its bound)
  EXPECT_LE(std::abs(st.sigma_z), 1.5);
  // And reset() clears them
  c.reset();
  EXPECT_EQ(c.integrators().sigma_t, 0.0);
  EXPECT_EQ(c.integrators().sigma_n, 0.0);
  EXPECT_EQ(c.integrators().sigma_z, 0.0);
}

TEST(GlidePath, PresetKeysAreReadAndCheckedAgainstTheInnerLoop) {
  // Given a preset with glide-path scheduling and integral action
  const std::string good = std::string(kPreset) +
                           "    glide_path: {k_t: 0.5, k_i: 0.005, max_ratio: 0.5, fold_margin: 0.3}\n"
                           "    integral: {depth: 0.01, depth_max: 2, cross_track: 0.02, cross_max: 1, v_min: 0.005}\n";
  const BacksteppingConfig c = read(good, {"r"}).front().backstepping;
  EXPECT_EQ(c.glide_path.k_t, 0.5);
  EXPECT_EQ(c.glide_path.k_i, 0.005);
  EXPECT_EQ(c.glide_path.max_ratio, 0.5);
  EXPECT_EQ(c.integral.cross_track, 0.02);
  EXPECT_EQ(c.integral.depth, 0.01);
  // When the depth integral gain is not below k1 * k_z = 0.072, then the reader refuses it at its
  // key and line: the third-order depth error dynamics would not be Hurwitz
  const std::string unstable = std::string(kPreset) +
                               "    integral: {depth: 0.08, depth_max: 2, cross_track: 0, cross_max: 1, v_min: 0.005}\n";
  const std::string what = refusal(unstable);
  EXPECT_NE(what.find("presets.yaml:9"), std::string::npos) << what;
  EXPECT_NE(what.find("controllers.r.integral.depth"), std::string::npos) << what;
  EXPECT_NE(what.find("k1 * k_z"), std::string::npos) << what;
  // And a speed ratio of 1 or more (a wanted horizontal speed of 0) is refused
  const std::string ratio = std::string(kPreset) + "    glide_path: {k_t: 0.5, k_i: 0, max_ratio: 1.0, fold_margin: 0.3}\n";
  EXPECT_THROW(read(ratio, {"r"}), ConfigError);
}

namespace {

// A reference that moves horizontally at u [m/s] along x and sinks at w [m/s].
ReferenceSample level_track(double t, double u, double w) {
  ReferenceSample r;
  r.P << u * t, 0.0, 1.0 + w * t, -0.3;
  r.P_dot << u, 0.0, w, 0.0;
  r.P_ddot.setZero();
  return r;
}

State on_track(const ReferenceSample& r, double along) {
  State s;
  s.x.setZero();
  s.x[kX] = r.P[0] + along;
  s.x[kZ] = r.P[2];
  s.x[kTheta] = r.P[3];
  s.x[kV1] = 0.04;
  return s;
}

BacksteppingConfig governed(double allowance) {
  BacksteppingConfig k = scheduled(0.5);
  k.glide_path.depth_allowance = allowance;
  k.glide_path.depth_return = 30.0;
  return k;
}

}  // namespace

TEST(SinkRateGovernor, SinksFasterWhereTheReferenceIsFlatterThanTheShallowestGlide) {
  // Given a reference that moves at 3 cm/s and sinks at 2 mm/s, far flatter than the model's
  // shallowest glide (32.9 degrees), and a robot on it
  const GliderModel model(miniglider_params());
  const ControlContext ctx{Input{0.003, 0.0, 0.0}, 0.1};
  BacksteppingController c(model, governed(0.1));
  for (int i = 0; i < 3000; ++i) {
    const ReferenceSample r = level_track(0.1 * i, 0.03, 0.002);
    c.compute(on_track(r, 0.0), r, 0.1 * i, ctx);
  }
  // Then the depth reference has moved down, towards the depth at which the offset's rate
  // u tan(gamma_min) - w balances its return, and within the allowance
  const double gamma_min = shallowest_glide_angle(model.params().hydro, 0.6);
  const double balance = 30.0 * (0.03 * std::tan(gamma_min) - 0.002);
  EXPECT_GT(c.integrators().depth_offset, 0.0);
  EXPECT_NEAR(c.integrators().depth_offset, std::min(balance, 0.1), 1e-9);
  // And on a climbing reference it moves up
  BacksteppingController up(model, governed(0.1));
  for (int i = 0; i < 20; ++i) {
    const ReferenceSample r = level_track(0.1 * i, 0.03, -0.002);
    up.compute(on_track(r, 0.0), r, 0.1 * i, ctx);
  }
  EXPECT_LT(up.integrators().depth_offset, 0.0);
  EXPECT_LT(up.integrators().depth_offset_rate, 0.0);
}

TEST(SinkRateGovernor, LeavesAFlyableReferenceAndAZeroAllowanceAlone) {
  // Given a reference steeper than the shallowest glide (3 cm/s along, 4 cm/s down: 53 degrees)
  const GliderModel model(miniglider_params());
  const ControlContext ctx{Input{0.003, 0.0, 0.0}, 0.1};
  BacksteppingController steep(model, governed(0.1)), none(model, governed(0.0)), plain(model, scheduled(0.5));
  for (int i = 0; i < 500; ++i) {
    const ReferenceSample r = level_track(0.1 * i, 0.03, 0.04);
    steep.compute(on_track(r, 0.0), r, 0.1 * i, ctx);
  }
  // Then, on the track, the governor does not move the depth reference
  EXPECT_EQ(steep.integrators().depth_offset, 0.0);
  // And with depth_allowance 0 the law is the one without the governor, command for command
  for (int i = 0; i < 500; ++i) {
    const ReferenceSample r = level_track(0.1 * i, 0.03, 0.002);
    const State s = on_track(r, 0.2 * std::sin(0.01 * i));
    const Input a = none.compute(s, r, 0.1 * i, ctx), b = plain.compute(s, r, 0.1 * i, ctx);
    EXPECT_EQ(a.m0, b.m0);
    EXPECT_EQ(a.rp1, b.rp1);
    EXPECT_EQ(a.delta, b.delta);
  }
  EXPECT_EQ(none.integrators().depth_offset, 0.0);
}

TEST(SinkRateGovernor, StaysWithinTheAllowanceAndResets) {
  // Given a robot held far behind a nearly level reference for a long time
  const GliderModel model(miniglider_params());
  const ControlContext ctx{Input{0.003, 0.0, 0.0}, 0.1};
  BacksteppingConfig k = governed(0.25);
  k.glide_path.depth_return = 1e5;  // almost no return
  BacksteppingController c(model, k);
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const ReferenceSample r = level_track(0.1 * i, 0.05, 0.001);
    c.compute(on_track(r, -20.0), r, 0.1 * i, ctx);
    worst = std::max(worst, std::abs(c.integrators().depth_offset));
  }
  // Then the moved depth reaches the allowance and never passes it
  EXPECT_DOUBLE_EQ(worst, 0.25);
  EXPECT_DOUBLE_EQ(c.integrators().depth_offset, 0.25);
  c.reset();
  EXPECT_EQ(c.integrators().depth_offset, 0.0);
}

TEST(SinkRateGovernor, KeepsTheMovedDepthBelowTheSurfaceClearance) {
  // Given a nearly level climbing reference that reaches the surface, and a governor with a
  // 0.3 m allowance and a surface clearance of 0.15 m
  const GliderModel model(miniglider_params());
  const ControlContext ctx{Input{-0.003, 0.0, 0.0}, 0.1};
  BacksteppingConfig k = governed(0.3);
  k.glide_path.min_depth = 0.15;
  BacksteppingController c(model, k);
  for (int i = 0; i < 8000; ++i) {
    const double t = 0.1 * i;
    ReferenceSample r = level_track(t, 0.03, -0.002);
    r.P[2] = std::max(0.4 - 0.002 * t, 0.0);
    c.compute(on_track(r, 0.0), r, t, ctx);
    // Then the moved reference z_d + dz is never shallower than 0.15 m, unless z_d itself is,
    // and then it is not moved up at all
    EXPECT_GE(r.P[2] + c.integrators().depth_offset, std::min(r.P[2], 0.15) - 1e-12) << t;
  }
  // And where the reference is deeper than the clearance plus the allowance, the full
  // allowance is used
  BacksteppingController deep(model, k);
  for (int i = 0; i < 3000; ++i) {
    ReferenceSample r = level_track(0.1 * i, 0.03, -0.002);
    r.P[2] = 2.0;
    deep.compute(on_track(r, 0.0), r, 0.1 * i, ctx);
  }
  EXPECT_LT(deep.integrators().depth_offset, -0.2);
}

TEST(CurrentObserver, ConvergesToASteadyCurrentAndBoundsItsEstimate) {
  // Given a robot gliding at 4 cm/s through the water, heading 30 degrees, carried by a
  // current of (3, -5) mm/s
  const GliderModel model(miniglider_params());
  BacksteppingConfig k = scheduled(0.5);
  k.current_observer.time_constant = 20.0;
  BacksteppingController c(model, k);
  const ControlContext ctx{Input{0.003, 0.0, 0.0}, 0.1};
  const Eigen::Vector2d current(0.003, -0.005);
  State s;
  s.x.setZero();
  s.x[kPsi] = kPi / 6.0;
  s.x[kV1] = 0.04;
  const Eigen::Vector2d ground = 0.04 * Eigen::Vector2d(std::cos(kPi / 6.0), std::sin(kPi / 6.0)) + current;
  for (int i = 0; i < 2000; ++i) {
    s.x.head<2>() = ground * 0.1 * i;
    const ReferenceSample r = level_track(0.1 * i, 0.04, 0.03);
    c.compute(s, r, 0.1 * i, ctx);
  }
  // Then after ten time constants the observed current is the true one
  EXPECT_NEAR((c.integrators().current - current).norm(), 0.0, 1e-6);
  // And a position jump (a tag fix after dead reckoning) moves it by at most max_speed
  s.x[kX] += 100.0;
  c.compute(s, level_track(200.0, 0.04, 0.03), 200.0, ctx);
  EXPECT_LE(c.integrators().current.norm(), k.current_observer.max_speed + 1e-15);
}

TEST(CurrentObserver, HeadsUpstreamOfACrossCurrent) {
  // Given a robot heading along a track that runs along +x, carried off it towards -y by a
  // current of 1 cm/s, seen by two controllers that differ by the current observer only
  const GliderModel model(miniglider_params());
  BacksteppingConfig k = scheduled(0.5);
  k.turn_rate.tail_filter = 0.0;
  BacksteppingConfig with = k;
  with.current_observer.time_constant = 1.0;
  BacksteppingController a(model, k), b(model, with);
  const ControlContext ctx{Input{0.003, 0.0, 0.0}, 0.1};
  Input ua, ub;
  for (int i = 0; i < 200; ++i) {
    const ReferenceSample r = level_track(0.1 * i, 0.04, 0.03);
    State s = on_track(r, 0.0);
    s.x[kY] = -0.01 * 0.1 * i;
    ua = a.compute(s, r, 0.1 * i, ctx);
    ub = b.compute(s, r, 0.1 * i, ctx);
  }
  // Then both steer back towards the track (delta < 0 turns to +psi, control.Pid.SignsFollowTheModel),
  // and the one that knows the current turns its nose further into it: the crab angle
  EXPECT_LT(ua.delta, 0.0);
  EXPECT_NEAR(b.integrators().current.y(), -0.01, 1e-6);
  EXPECT_LT(ub.delta, ua.delta);
}

TEST(SinkRateGovernor, PresetKeysAreReadAndChecked) {
  // Given a preset with the governor and the current observer
  const std::string good = std::string(kPreset) +
                           "    glide_path: {k_t: 0.5, k_i: 0, max_ratio: 0.5, fold_margin: 0.3, depth_allowance: 0.2, "
                           "depth_return: 45, min_depth: 0.2}\n"
                           "    current_observer: {time_constant: 25, max_speed: 0.05}\n";
  const BacksteppingConfig c = read(good, {"r"}).front().backstepping;
  EXPECT_EQ(c.glide_path.depth_allowance, 0.2);
  EXPECT_EQ(c.glide_path.depth_return, 45.0);
  EXPECT_EQ(c.glide_path.min_depth, 0.2);
  EXPECT_EQ(c.current_observer.time_constant, 25.0);
  EXPECT_EQ(c.current_observer.max_speed, 0.05);
  // When the allowance is negative, then the reader names the key and its line
  const std::string negative = std::string(kPreset) +
                               "    glide_path: {k_t: 0.5, k_i: 0, max_ratio: 0.5, fold_margin: 0.3, "
                               "depth_allowance: -0.1}\n";
  const std::string what = refusal(negative);
  EXPECT_NE(what.find("presets.yaml:9"), std::string::npos) << what;
  EXPECT_NE(what.find("controllers.r.glide_path.depth_allowance"), std::string::npos) << what;
  // And the observer is refused on a yaw channel it does not steer
  const std::string sideslip = std::string(kPreset).replace(std::string(kPreset).find("yaw: turn_rate"), 14,
                                                             "yaw: sideslip") +
                               "    current_observer: {time_constant: 25}\n";
  EXPECT_THROW(read(sideslip, {"r"}), ConfigError);
}
