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

using namespace glidetrack;

namespace {

constexpr double kPi = 3.14159265358979323846;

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
  try {
    read(unstable, {"r"});
    FAIL() << "an unstable depth integral was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("presets.yaml:9"), std::string::npos) << what;
    EXPECT_NE(what.find("controllers.r.integral.depth"), std::string::npos) << what;
    EXPECT_NE(what.find("k1 * k_z"), std::string::npos) << what;
  }
  // And a speed ratio of 1 or more (a wanted horizontal speed of 0) is refused
  const std::string ratio = std::string(kPreset) + "    glide_path: {k_t: 0.5, k_i: 0, max_ratio: 1.0, fold_margin: 0.3}\n";
  EXPECT_THROW(read(ratio, {"r"}), ConfigError);
}
