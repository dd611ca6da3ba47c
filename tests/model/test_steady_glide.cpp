// SPDX-License-Identifier: BSD-3-Clause
// The steady straight glide of Sec. 2.1 (include/glidetrack/model/steady_glide.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "glidetrack/model/kinematics.h"
#include "glidetrack/model/steady_glide.h"
#include "glidetrack/loop/run_loop.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;

namespace {

// Input pairs inside the Sec. 4.1 ranges for which a straight glide exists (descending with
// the mass forward, ascending with it aft).
const std::vector<Input> kFlyable = {
    {0.0225, 0.0445, 0.0}, {0.0225, 0.03, 0.0},  {0.01, 0.0445, 0.0},   {0.01, 0.02, 0.0},
    {0.003, 0.03, 0.0},    {0.0005, 0.01, 0.0},  {-0.003, -0.03, 0.0},  {-0.01, -0.02, 0.0},
    {-0.0279, -0.0555, 0.0}, {-0.0279, -0.01, 0.0},
};

}  // namespace

TEST(SteadyGlide, SolutionIsAnEquilibriumOfTheModelToRoundOff) {
  const GliderModel model(miniglider_params());
  for (const Input& u : kFlyable) {
    // Given a net buoyancy and a mass position inside the actuator ranges
    // When the steady glide is solved
    const SteadyGlideResult r = solve_steady_glide(model, u.m0, u.rp1);
    ASSERT_TRUE(r) << "m0 = " << u.m0 << ", rp1 = " << u.rp1 << ": " << r.reason;
    const SteadyGlide& g = *r.glide;
    // Then the model's own derivative vanishes there to round-off
    Vector12 d;
    model.derivative(g.state(), g.input(), d);
    EXPECT_LT(d.tail<6>().cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT(g.residual, 1e-15);
    // and the reported angles and speed are consistent with the state
    EXPECT_DOUBLE_EQ(g.glide_angle, g.theta - g.alpha);
    EXPECT_DOUBLE_EQ(g.V, g.v_B.norm());
    EXPECT_EQ(g.v_B[1], 0.0);
    // and the force balance of Eq. (2) holds in the velocity frame: tan(theta - alpha) = -D/L
    const HydroLoads h = model.loads(g.state(), 0.0);
    EXPECT_NEAR(std::tan(g.glide_angle), -h.D / h.L, 1e-12);
    EXPECT_NEAR(std::hypot(h.D, h.L), std::abs(u.m0) * model.params().g, 1e-14);
    EXPECT_EQ(std::signbit(h.L), std::signbit(u.m0));
  }
}

TEST(SteadyGlide, NetWeightSinksAndNetBuoyancyRises) {
  const GliderModel model(miniglider_params());
  for (const Input& u : kFlyable) {
    const SteadyGlide g = *solve_steady_glide(model, u.m0, u.rp1).glide;
    // z is depth: z_dot = -V sin(theta - alpha) for a straight glide
    const double z_dot = g.velocity_I()[2];
    EXPECT_NEAR(z_dot, -g.V * std::sin(g.glide_angle), 1e-15);
    if (u.m0 > 0.0) {
      EXPECT_GT(z_dot, 0.0) << "m0 > 0 must sink";
      EXPECT_LT(g.theta, 0.0) << "a descending glide is nose down";
    } else {
      EXPECT_LT(z_dot, 0.0) << "m0 < 0 must rise";
      EXPECT_GT(g.theta, 0.0) << "an ascending glide is nose up";
    }
    EXPECT_GT(g.velocity_I()[0], 0.0) << "the glider moves forward";
  }
}

TEST(SteadyGlide, MovingTheMassForwardSteepensTheDive) {
  // Given a fixed net weight
  const GliderModel model(miniglider_params());
  double previous_theta = 0.0;
  bool first = true;
  // When the movable mass is moved forward step by step
  for (double rp1 = 0.01; rp1 <= 0.0445; rp1 += 0.0025) {
    const SteadyGlideResult r = solve_steady_glide(model, 0.01, rp1);
    ASSERT_TRUE(r) << r.reason;
    // Then the steady pitch falls (nose down): rp1 > 0 pitches nose down
    if (!first) {
      EXPECT_LT(r.glide->theta, previous_theta) << "rp1 = " << rp1;
    }
    previous_theta = r.glide->theta;
    first = false;
  }
}

TEST(SteadyGlide, LongOpenLoopGlideSettlesOnTheSolution) {
  // Given the solver's glide for m0 = 10 g, rp1 = 30 mm, and a start far from it: pitched up,
  // slow, rolled and yawing
  const GliderModel model(miniglider_params());
  const SteadyGlideResult r = solve_steady_glide(model, 0.01, 0.03);
  ASSERT_TRUE(r) << r.reason;
  const SteadyGlide& g = *r.glide;
  ASSERT_TRUE(g.stable);
  Vector12 x0 = g.state();
  x0[kTheta] += 0.2;
  x0[kV1] *= 0.6;
  x0[kPhi] = 0.1;
  x0[kW3] = 0.05;
  // When it flies open loop at the constant inputs for 900 s (RK4, dt = 0.01 s)
  SimulationSettings s;
  s.duration = 900.0;
  s.control_period = 1.0;
  Vector12 x_end = x0;
  const SimulationResult run = run_simulation(
      model, s, x0, g.input(), [&](double, const Vector12&, const Input&) { return g.input(); },
      [&](double, const Vector12& x, const Input&, const Input&) { x_end = x; });
  ASSERT_EQ(run.reason, StopReason::kCompleted) << run.message;
  // Then attitude, velocity and rates equal the solver's to 1e-6 (yaw and position drift freely)
  const Vector12 x_ss = g.state(Eigen::Vector3d::Zero(), x_end[kPsi]);
  for (int i : {kPhi, kTheta, kV1, kV2, kV3, kW1, kW2, kW3})
    EXPECT_NEAR(x_end[i], x_ss[i], 1e-6) << kStateNames[i];
  // and the simulated path descends at the solver's glide angle
  const Eigen::Vector3d v_I = rotation_ib(x_end[kPhi], x_end[kTheta], x_end[kPsi]) * x_end.segment<3>(kV1);
  EXPECT_NEAR(std::atan2(-v_I[2], std::hypot(v_I[0], v_I[1])), g.glide_angle, 1e-6);
}

TEST(SteadyGlide, InverseRoundTrips) {
  const GliderModel model(miniglider_params());
  // Given glide angles and speeds, descending and ascending
  for (const double gamma : {-1.0, -0.8, -0.6, 0.7, 1.0}) {
    for (const double V : {0.02, 0.05, 0.1}) {
      // When the inputs are solved for, and the glide is solved back from those inputs
      const SteadyGlideResult inv = inverse_steady_glide(model, gamma, V);
      ASSERT_TRUE(inv) << "gamma = " << gamma << ", V = " << V << ": " << inv.reason;
      EXPECT_LT(inv.glide->residual, 1e-15);
      const SteadyGlideResult fwd = solve_steady_glide(model, inv.glide->m0, inv.glide->rp1);
      ASSERT_TRUE(fwd) << fwd.reason;
      // Then the same glide comes back
      EXPECT_NEAR(fwd.glide->glide_angle, gamma, 1e-12);
      EXPECT_NEAR(fwd.glide->V, V, 1e-12 * V);
      EXPECT_NEAR(fwd.glide->theta, inv.glide->theta, 1e-12);
      // and the forward solution maps back to the same inputs
      const SteadyGlideResult back = inverse_steady_glide(model, fwd.glide->glide_angle, fwd.glide->V);
      ASSERT_TRUE(back) << back.reason;
      EXPECT_NEAR(back.glide->m0, inv.glide->m0, 1e-12 * std::abs(inv.glide->m0));
      EXPECT_NEAR(back.glide->rp1, inv.glide->rp1, 1e-12);
    }
  }
}

TEST(SteadyGlide, PaperLinearGlideIsFlyableWithinTheActuatorLimits) {
  // Given the Sec. 4.2 linear glide [3 + 0.02t, 1.5 + 0.02t, 0.03t]: 0.0283 m/s horizontally,
  // 0.03 m/s down
  const GliderModel model(miniglider_params());
  const double horizontal = std::hypot(0.02, 0.02);
  const double gamma = -std::atan2(0.03, horizontal);
  const double V = std::hypot(horizontal, 0.03);
  // When the inputs that hold it are solved for
  const SteadyGlideResult r = inverse_steady_glide(model, gamma, V);
  ASSERT_TRUE(r) << r.reason;
  const SteadyGlide& g = *r.glide;
  // Then they lie inside the Sec. 4.1 ranges, and the glide is open-loop stable
  EXPECT_EQ(check_within_limits(g, ActuatorLimits::paper()), "");
  EXPECT_TRUE(g.stable);
  EXPECT_GT(g.m0, 0.0);
  EXPECT_GT(g.rp1, 0.0);
  // and its pitch is within 0.05 rad of the reference's theta_d = -pi/4
  EXPECT_NEAR(g.theta, -kPi / 4.0, 0.05);
  std::printf("Sec. 4.2 linear glide: glide angle = %.4f rad, V = %.5f m/s -> alpha = %.4f rad, theta = %.4f rad, "
              "m0 = %.3f g, rp1 = %.2f mm, max Re(eig) = %.4f 1/s\n",
              g.glide_angle, g.V, g.alpha, g.theta, 1e3 * g.m0, 1e3 * g.rp1, g.max_real_eigenvalue);
}

TEST(SteadyGlide, ReportsWhyNoGlideExists) {
  const GliderModel model(miniglider_params());
  // Zero net weight: only rest is an equilibrium
  const SteadyGlideResult neutral = solve_steady_glide(model, 0.0, 0.01);
  EXPECT_FALSE(neutral);
  EXPECT_NE(neutral.reason.find("m0 = 0"), std::string::npos) << neutral.reason;
  // Sinking with the mass centred: C_M0 and the bottom-heavy m_w hold the nose up, so no
  // straight descent balances the pitch moment
  const SteadyGlideResult centred = solve_steady_glide(model, 0.01, 0.0);
  EXPECT_FALSE(centred);
  EXPECT_NE(centred.reason.find("no root"), std::string::npos) << centred.reason;
  // Bad inputs
  EXPECT_FALSE(solve_steady_glide(model, std::nan(""), 0.01));
  SteadyGlideBounds bad;
  bad.alpha_max = 2.0;
  EXPECT_FALSE(solve_steady_glide(model, 0.01, 0.03, bad));
  // A level glide needs zero drag; a vertical or backwards one is out of range
  EXPECT_FALSE(inverse_steady_glide(model, 0.0, 0.05));
  EXPECT_FALSE(inverse_steady_glide(model, kPi / 2.0, 0.05));
  EXPECT_FALSE(inverse_steady_glide(model, -0.8, 0.0));
  EXPECT_FALSE(inverse_steady_glide(model, -0.8, std::nan("")));
  // Shallower than the best glide ratio of the hydrodynamics: tan(gamma) = -D/L has no root
  const SteadyGlideResult shallow = inverse_steady_glide(model, -0.1, 0.05);
  EXPECT_FALSE(shallow);
  EXPECT_FALSE(shallow.reason.empty());
}

TEST(SteadyGlide, LimitCheckNamesTheInputOutOfRange) {
  const GliderModel model(miniglider_params());
  // A steep fast dive needs more net weight than the pump gives
  const SteadyGlideResult r = inverse_steady_glide(model, -0.9, 0.3);
  ASSERT_TRUE(r) << r.reason;
  const std::string msg = check_within_limits(*r.glide, ActuatorLimits::paper());
  EXPECT_NE(msg.find("m0"), std::string::npos) << msg;
}

TEST(SteadyGlide, Table1GlidesAreUniqueAndOpenLoopStable) {
  // Given a 41 x 41 grid of (m0, rp1) over the Sec. 4.1 ranges
  const GliderModel model(miniglider_params());
  const ActuatorLimits lim = ActuatorLimits::paper();
  int glides = 0;
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 40; ++j) {
      const double m0 = lim.m0.min + (lim.m0.max - lim.m0.min) * i / 40.0;
      const double rp1 = lim.rp1.min + (lim.rp1.max - lim.rp1.min) * j / 40.0;
      // When the steady glide is solved
      const SteadyGlideResult r = solve_steady_glide(model, m0, rp1);
      if (!r) continue;
      ++glides;
      // Then it is the only one in |alpha| <= 0.6 rad, and every mode decays
      EXPECT_EQ(r.glide->n_equilibria, 1) << "m0 = " << m0 << ", rp1 = " << rp1;
      EXPECT_TRUE(r.glide->stable) << "m0 = " << m0 << ", rp1 = " << rp1;
      EXPECT_LT(r.glide->residual, 1e-15);
    }
  }
  // and a good part of the input box can glide straight
  EXPECT_GT(glides, 400);
}

TEST(SteadyGlide, OfTwoEquilibriaTheStableOneIsReturned) {
  // Given a vehicle altered so that the pitch balance has a fold: no offset mass moment,
  // a light hull axis and a strong alpha-moment (not the Table 1 vehicle)
  VehicleParams p = miniglider_params();
  p.r_w3 = 0.0;
  p.m1 = 6.0;
  p.hydro.C_MP_alpha = 2.0;
  const GliderModel model(p);
  // When its rising glide for m0 = -16.56 g, rp1 = -3 mm is solved
  const SteadyGlideResult both = solve_steady_glide(model, -0.01656, -0.003);
  ASSERT_TRUE(both) << both.reason;
  // Then two equilibria are found and the stable one is returned, although its |alpha| is larger
  EXPECT_EQ(both.glide->n_equilibria, 2);
  EXPECT_TRUE(both.glide->stable);
  // and with the search limited to |alpha| <= 0.45 rad only the other, unstable one is found
  SteadyGlideBounds narrow;
  narrow.alpha_max = 0.45;
  const SteadyGlideResult one = solve_steady_glide(model, -0.01656, -0.003, narrow);
  ASSERT_TRUE(one) << one.reason;
  EXPECT_EQ(one.glide->n_equilibria, 1);
  EXPECT_FALSE(one.glide->stable);
  EXPECT_GT(one.glide->max_real_eigenvalue, 0.0);
  EXPECT_LT(std::abs(one.glide->alpha), std::abs(both.glide->alpha));
  EXPECT_LT(one.glide->residual, 1e-15);
}

TEST(SteadyGlide, TopHeavyGlidesAreFlaggedUnstable) {
  // Given the Table 1 vehicle with its offset mass moved above the centre (r_w3 < 0)
  VehicleParams p = miniglider_params();
  p.r_w3 = -p.r_w3;
  const GliderModel model(p);
  // When a rising glide is solved
  const SteadyGlideResult r = solve_steady_glide(model, -0.0279, 0.012);
  ASSERT_TRUE(r) << r.reason;
  // Then it is still an equilibrium, but flagged unstable
  EXPECT_LT(r.glide->residual, 1e-15);
  EXPECT_FALSE(r.glide->stable);
}

TEST(SteadyGlide, GlideAlphaBalancesDragAndLift) {
  const HydroCoefficients c = miniglider_params().hydro;
  for (double gamma : {-1.3, -1.0, -0.8, -0.65, 0.7, 1.0}) {
    // Given a glide angle steeper than the shallowest
    // When the angle of attack of its steady glide is solved
    const double a = steady_glide_alpha(c, gamma, 0.6);
    ASSERT_TRUE(std::isfinite(a)) << gamma;
    // Then drag and lift of Eq. (4) (delta = 0, per unit dynamic pressure) balance along gamma
    const double D = c.C_D0 + c.C_D_alpha * a * a, L = c.C_L0 + c.C_L_alpha * a;
    EXPECT_NEAR(D * std::cos(gamma) + L * std::sin(gamma), 0.0, 1e-14) << gamma;
    // and away from the vertical, where C_L0 alone nearly holds the glide, a descending glide
    // flies nose-up of its path and an ascending one nose-down
    if (std::abs(gamma) <= 1.0) {
      EXPECT_GT(a * -gamma, 0.0) << gamma;
    }
  }
  // And steeper glides need less incidence
  EXPECT_LT(steady_glide_alpha(c, -1.2, 0.6), steady_glide_alpha(c, -0.8, 0.6));
}

TEST(SteadyGlide, ShallowestGlideIsTheBestLiftToDragRatio) {
  // Given the model's polar, the best lift-to-drag ratio by a fine scan of alpha in range
  const HydroCoefficients c = miniglider_params().hydro;
  double best = 0.0;
  for (int i = 1; i <= 600000; ++i) {
    const double a = 0.6 * i / 600000.0;
    best = std::max(best, (c.C_L0 + c.C_L_alpha * a) / (c.C_D0 + c.C_D_alpha * a * a));
  }
  // When the shallowest glide is solved
  const double g = shallowest_glide_angle(c, 0.6);
  // Then tan|gamma_min| = D/L at the best ratio, and no shallower glide exists
  EXPECT_NEAR(std::tan(g), 1.0 / best, 1e-6);
  EXPECT_TRUE(std::isfinite(steady_glide_alpha(c, -(g + 1e-6), 0.6)));
  EXPECT_FALSE(std::isfinite(steady_glide_alpha(c, -(g - 1e-6), 0.6)));
}
