// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "glidetrack/model/glider_model.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/model/steady_glide.h"
#include "glidetrack/loop/run_loop.h"

using namespace glidetrack;

TEST(GliderModel, BodyAtRestWithNeutralInputsStaysAtRest) {
  // Given m0 = 0, the mass centred and the body at rest and level
  const GliderModel model(miniglider_params());
  State s;
  // When the derivative is evaluated
  const Vector12 d = model.derivative(s, Input{});
  // Then nothing accelerates
  EXPECT_EQ(d.norm(), 0.0);
}

TEST(GliderModel, InputAffineSplitReproducesTheDerivative) {
  const GliderModel model(miniglider_params());
  State s;
  s.x << 1.0, -2.0, 0.5, 0.1, -0.4, 0.7, 0.3, 0.02, 0.05, 0.01, -0.02, 0.03;
  const Input u{0.01, -0.02, 0.6};
  const Vector12 d = model.derivative(s, u);
  const InputAffineAccel a = model.input_affine(s.x);
  const Eigen::Vector4d w(u.m0, u.rp1, u.delta, u.delta * u.delta);
  const Eigen::Matrix<double, 6, 1> acc = a.drift + a.B * w;
  EXPECT_LT((acc - d.tail<6>()).norm(), 1e-13 * (1.0 + d.tail<6>().norm()));
}

// ---------------------------------------------------------------------------------------------
// Physical facts of Eq. (2): planar motion, mirror symmetry, rest, and the V = 0 limit.


namespace {

// Records every logged sample of a run.
struct Trace {
  std::vector<Vector12> x;
  std::vector<Input> achieved;
};

Trace run_constant(const GliderModel& model, const Vector12& x0, const Input& u, double duration) {
  SimulationSettings s;
  s.duration = duration;
  s.dt = 0.01;
  s.control_period = 0.1;
  Trace trace;
  trace.x.reserve(static_cast<std::size_t>(duration / s.control_period) + 2);
  const SimulationResult r = run_simulation(
      model, s, x0, u, [&](double, const Vector12&, const Input&) { return u; },
      [&](double, const Vector12& x, const Input& a, const Input&) {
        trace.x.push_back(x);
        trace.achieved.push_back(a);
      });
  EXPECT_EQ(r.reason, StopReason::kCompleted) << r.message;
  return trace;
}

// A descending glide, pitched and moving, away from equilibrium.
Vector12 planar_start() {
  Vector12 x = Vector12::Zero();
  x[kX] = 1.0;
  x[kZ] = 2.0;
  x[kTheta] = -0.5;
  x[kV1] = 0.08;
  x[kV3] = 0.01;
  x[kW2] = 0.02;
  return x;
}

}  // namespace

TEST(GliderModel, VerticalPlaneMotionStaysExactlyPlanar) {
  // Given delta = 0, phi = psi = 0 and no lateral velocity or rates
  const GliderModel model(miniglider_params());
  const Input u{0.01, 0.03, 0.0};
  // When the glider flies open loop for 600 s
  const Trace trace = run_constant(model, planar_start(), u, 600.0);
  // Then y, phi, psi, v2, w1, w3 stay exactly zero at every sample
  ASSERT_GT(trace.x.size(), 6000u);
  for (const Vector12& x : trace.x) {
    for (int i : {kY, kPhi, kPsi, kV2, kW1, kW3}) ASSERT_EQ(x[i], 0.0) << kStateNames[i];
  }
  // and the glider has really moved: it went down and forward
  EXPECT_GT(trace.x.back()[kZ] - trace.x.front()[kZ], 10.0);
  EXPECT_GT(trace.x.back()[kX] - trace.x.front()[kX], 5.0);
}

TEST(GliderModel, OppositeTailAnglesGiveMirroredMotion) {
  // Given the same planar start and inputs that differ only in the sign of delta
  const GliderModel model(miniglider_params());
  const Input left{0.01, 0.03, 0.4};
  const Input right{0.01, 0.03, -0.4};
  // When both fly open loop for 300 s
  const Trace a = run_constant(model, planar_start(), left, 300.0);
  const Trace b = run_constant(model, planar_start(), right, 300.0);
  // Then the lateral states are mirrored and the longitudinal ones equal, to round-off
  ASSERT_EQ(a.x.size(), b.x.size());
  double lateral_peak = 0.0;
  for (std::size_t k = 0; k < a.x.size(); ++k) {
    for (int i = 0; i < 12; ++i) {
      const bool lateral = i == kY || i == kPhi || i == kPsi || i == kV2 || i == kW1 || i == kW3;
      const double mirrored = lateral ? -b.x[k][i] : b.x[k][i];
      ASSERT_NEAR(a.x[k][i], mirrored, 1e-12 * (1.0 + std::abs(a.x[k][i]))) << kStateNames[i] << " at sample " << k;
      if (lateral) lateral_peak = std::max(lateral_peak, std::abs(a.x[k][i]));
    }
  }
  // and the tail really did move the glider out of the vertical plane
  EXPECT_GT(lateral_peak, 0.1);
}

TEST(GliderModel, NeutralBodyAtRestStaysAtRestOverALongRun) {
  // Given m0 = 0, the movable mass centred and the body at rest, level, at some position
  const GliderModel model(miniglider_params());
  Vector12 x0 = Vector12::Zero();
  x0[kX] = 3.0;
  x0[kZ] = 1.5;
  x0[kPsi] = 0.7;
  // When it is simulated for 600 s
  const Trace trace = run_constant(model, x0, Input{}, 600.0);
  // Then the state never changes
  for (const Vector12& x : trace.x) ASSERT_EQ((x - x0).cwiseAbs().maxCoeff(), 0.0);
}

TEST(GliderModel, HydrodynamicLoadsVanishAtZeroAndTinySpeedWithoutNaN) {
  const GliderModel model(miniglider_params());
  for (const double v : {0.0, 1e-300, -1e-300, 1e-160, 5e-324}) {
    // Given a body velocity of zero or nearly zero magnitude, turning and with the tail deflected
    Vector12 x = Vector12::Zero();
    x[kTheta] = 0.3;
    x[kV1] = v;
    x[kV2] = v;
    x[kV3] = -v;
    x[kW1] = 0.1;
    x[kW2] = -0.2;
    x[kW3] = 0.3;
    // When the loads and the derivative are evaluated
    const HydroLoads h = model.loads(x, 1.0);
    Vector12 d;
    model.derivative(x, Input{0.01, 0.02, 1.0}, d);
    // Then every load is (numerically) zero and nothing is NaN
    for (const double load : {h.D, h.Fs, h.L, h.M1, h.M2, h.M3}) {
      EXPECT_TRUE(std::isfinite(load)) << "v = " << v;
      EXPECT_LE(std::abs(load), 1e-300) << "v = " << v;
    }
    EXPECT_TRUE(d.allFinite()) << "v = " << v;
  }
}

TEST(GliderModel, AtZeroSpeedOnlyGravityAndBuoyancyAct) {
  // Given the body at rest, pitched, with net weight and the mass moved forward
  const GliderModel model(miniglider_params());
  const VehicleParams& p = model.params();
  Vector12 x = Vector12::Zero();
  x[kTheta] = 0.2;
  const Input u{0.01, 0.02, 1.0};
  // When the derivative is evaluated
  Vector12 d;
  model.derivative(x, u, d);
  // Then the accelerations are exactly those of m0 g R^T k and of the two point masses (Eq. 2)
  const double st = std::sin(0.2), ct = std::cos(0.2);
  EXPECT_DOUBLE_EQ(d[kV1], -u.m0 * p.g * st / p.m1);
  EXPECT_DOUBLE_EQ(d[kV3], u.m0 * p.g * ct / p.m3);
  EXPECT_DOUBLE_EQ(d[kW2], (-p.m_w * p.g * p.r_w3 * st - p.m_bar * p.g * u.rp1 * ct) / p.J2);
  EXPECT_EQ(d[kV2], 0.0);
  EXPECT_EQ(d[kW1], 0.0);
  EXPECT_EQ(d[kW3], 0.0);
}

TEST(GliderModel, PositiveTailAngleTurnsTheGliderLeft) {
  // Given the steady glide for m0 = 10 g, rp1 = 30 mm
  const GliderModel model(miniglider_params());
  const SteadyGlide g = *solve_steady_glide(model, 0.01, 0.03).glide;
  Input u = g.input();
  u.delta = 0.5;
  // When the tail is set to delta = +0.5 rad
  Vector12 d;
  model.derivative(g.state(), u, d);
  const HydroLoads h = model.loads(g.state(), u.delta);
  // Then directly the side force (C_Fs^delta < 0) pushes the body left and the yaw moment
  // (C_MY^delta < 0) turns the nose left
  EXPECT_LT(h.Fs, 0.0);
  EXPECT_LT(h.M3, 0.0);
  EXPECT_LT(d[kV2], 0.0);
  EXPECT_LT(d[kW3], 0.0);
  // and after 1200 s the glider flies a steady helix with psi decreasing: a left (port) turn,
  // counter-clockwise seen from above, with the body slipping left (beta < 0), so that
  // C_MY^beta * beta < 0 adds to the direct yaw moment
  const Trace trace = run_constant(model, g.state(), u, 1200.0);
  const Vector12& x = trace.x.back();
  model.derivative(x, u, d);
  const FlowAngles flow = flow_angles(x.segment<3>(kV1));
  EXPECT_LT(d[kPsi], 0.0);
  EXPECT_LT(flow.beta, 0.0);
  EXPECT_LT(model.params().hydro.C_MY_beta * flow.beta, 0.0);
  EXPECT_LT(d.tail<6>().cwiseAbs().maxCoeff(), 1e-12) << "the turn has settled";
  const Eigen::Vector3d v_I = rotation_ib(x[kPhi], x[kTheta], x[kPsi]) * x.segment<3>(kV1);
  const double radius = std::hypot(v_I[0], v_I[1]) / std::abs(d[kPsi]);
  std::printf("steady turn at delta = +0.5 rad: psi_dot = %.4f rad/s, radius = %.3f m, beta = %.4f rad, "
              "phi = %.4f rad, theta = %.4f rad, z_dot = %.4f m/s\n",
              d[kPsi], radius, flow.beta, x[kPhi], x[kTheta], v_I[2]);
}
