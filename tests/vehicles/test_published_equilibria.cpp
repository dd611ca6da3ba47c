// SPDX-License-Identifier: BSD-3-Clause
// The shipped ocean and laboratory gliders (config/vehicles/rogue.yaml, slocum_like.yaml,
// seawing.yaml) against their published equilibria (docs/vehicles.md): the steady-glide solver,
// its inverse, the steady-turn solver, the Leonard-Graver closed form, and the 6-DOF simulation
// settling from a nearby start.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "glidetrack/actuators/actuators.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/loop/plant_simulator.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/model/steady_glide.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;

namespace {

VehicleParams shipped(const std::string& name) {
  return load_vehicle_file(std::string(GLIDETRACK_SOURCE_DIR) + "/config/vehicles/" + name + ".yaml");
}

double rel(double got, double want) { return std::abs(got - want) / std::abs(want); }

// The Leonard-Graver closed form of the straight glide at glide angle xi and speed V, in the
// dimensional coefficients K = 1/2 rho S C of the vehicle file.
struct ClosedForm {
  double alpha, m0;
};
ClosedForm closed_form(const VehicleParams& p, double xi, double V) {
  const double k = 0.5 * p.rho * p.S;
  const double KD0 = k * p.hydro.C_D0, KD = k * p.hydro.C_D_alpha, KL0 = k * p.hydro.C_L0, KL = k * p.hydro.C_L_alpha;
  const double cot = 1.0 / std::tan(xi);
  const double alpha = 0.5 * (KL / KD) * std::tan(xi) * (-1.0 + std::sqrt(1.0 - 4.0 * (KD / (KL * KL)) * cot * (KD0 * cot + KL0)));
  const double m0 = V * V * (-std::sin(xi) * (KD0 + KD * alpha * alpha) + std::cos(xi) * (KL0 + KL * alpha)) / p.g;
  return {alpha, m0};
}

// A published straight glide (../shared/notes/vehicles.md, from OpenMAUVe's ground truth).
struct Published {
  const char* vehicle;
  double xi_deg, V, alpha_deg, theta_deg, m0;
  double shift;      // movable-mass displacement from rest [m]
  double tolerance;  // relative, on V, alpha, theta, m0
};

const Published kGlides[] = {
    {"rogue", -30.0, 0.30, 6.3, -23.7, 0.36, 0.0041, 0.02},
    {"rogue", -45.0, 0.37, 3.5, -41.5, 0.36, 0.022, 0.02},
    {"slocum_like", -25.0, 0.30, 2.0, -23.0, 0.047, 0.0198, 0.02},
    // Seawing's published glide angle is theta - alpha = -35.641 - 1.267 deg.
    {"seawing", -35.641 - 1.267, 0.49, 1.267, -35.641, 0.3, 0.02, 0.05},
};

// Runs the 6-DOF plant with the inputs held from x0 for `seconds`; returns the final state.
Vector12 settle(const GliderModel& model, const Vector12& x0, const Input& u, double seconds) {
  PlantSettings s;
  s.dt = 0.05;
  s.limits = model.params().actuators;
  PlantSimulator plant(model, s);
  plant.reset(x0, u);
  const int n = static_cast<int>(std::lround(seconds / s.dt));
  plant.advance(0.0, n);
  return plant.state();
}

}  // namespace

TEST(PublishedEquilibria, InverseSolverMatchesTheSourceAndTheClosedForm) {
  for (const Published& pub : kGlides) {
    SCOPED_TRACE(std::string(pub.vehicle) + " at " + std::to_string(pub.xi_deg) + " deg");
    const VehicleParams p = shipped(pub.vehicle);
    const GliderModel model(p);
    const double xi = pub.xi_deg * kRadPerDeg;
    // Given the published glide angle and speed, when the inputs are solved for
    const SteadyGlideResult r = inverse_steady_glide(model, xi, pub.V);
    ASSERT_TRUE(r) << r.reason;
    const SteadyGlide& g = *r.glide;
    EXPECT_LT(g.residual, 1e-12);
    // and stable in the vertical plane (ROGUE and SLOCUM-like have no lateral damping at all)
    EXPECT_TRUE(g.stable_longitudinal) << "largest real eigenvalue " << g.max_real_eigenvalue_longitudinal;
    if (std::string(pub.vehicle) == "seawing") {
      EXPECT_TRUE(g.stable) << g.max_real_eigenvalue;
    }
    // then alpha and m0 equal the Leonard-Graver closed form
    const ClosedForm cf = closed_form(p, xi, pub.V);
    EXPECT_NEAR(g.alpha, cf.alpha, 1e-6);
    EXPECT_NEAR(g.m0, cf.m0, 1e-6);
    // and V, alpha, theta and m0 lie within the tolerance of the published values
    EXPECT_LT(rel(g.V, pub.V), pub.tolerance);
    EXPECT_LT(rel(g.alpha * kDegPerRad, pub.alpha_deg), pub.tolerance);
    EXPECT_LT(rel(g.theta * kDegPerRad, pub.theta_deg), pub.tolerance);
    EXPECT_LT(rel(g.m0, pub.m0), pub.tolerance);
    std::printf("%-12s xi %7.3f  V %.4f (%.4f)  alpha %.4f (%.3f) deg  theta %.4f (%.3f) deg  m0 %.5f (%.4f) kg  "
                "shift %.5f (%.4f) m\n",
                pub.vehicle, pub.xi_deg, g.V, pub.V, g.alpha * kDegPerRad, pub.alpha_deg, g.theta * kDegPerRad,
                pub.theta_deg, g.m0, pub.m0, g.rp1, pub.shift);
  }
}

TEST(PublishedEquilibria, SimulationSettlesIntoTheGlideOfItsInputs) {
  for (const Published& pub : kGlides) {
    SCOPED_TRACE(std::string(pub.vehicle) + " at " + std::to_string(pub.xi_deg) + " deg");
    const VehicleParams p = shipped(pub.vehicle);
    const GliderModel model(p);
    // Given the inputs of the published glide, within the actuators' ranges (SLOCUM-like's glide
    // needs its mass 0.03 mm past the 19.8 mm end of its travel, where the source's value sits)
    const SteadyGlide g = *inverse_steady_glide(model, pub.xi_deg * kRadPerDeg, pub.V).glide;
    const Input u = clamp_to_range(p.actuators, g.input());
    // the forward solver finds their glide
    const SteadyGlideResult f = solve_steady_glide(model, u.m0, u.rp1);
    ASSERT_TRUE(f) << f.reason;
    if (u.rp1 == g.rp1 && u.m0 == g.m0) {
      EXPECT_NEAR(f.glide->V, g.V, 1e-9);
      EXPECT_NEAR(f.glide->alpha, g.alpha, 1e-9);
      EXPECT_NEAR(f.glide->theta, g.theta, 1e-9);
    }
    // and the 6-DOF plant started 20 % slow, 3 deg off in pitch and 2 deg off in alpha settles
    // into it, within the tolerance of the published glide
    const double V0 = 0.8 * g.V, a0 = g.alpha + 2.0 * kRadPerDeg;
    Vector12 x0 = Vector12::Zero();
    x0[kTheta] = g.theta - 3.0 * kRadPerDeg;
    x0[kV1] = V0 * std::cos(a0);
    x0[kV3] = V0 * std::sin(a0);
    const Vector12 x = settle(model, x0, u, 900.0);
    const double V = std::hypot(x[kV1], x[kV3]), alpha = std::atan2(x[kV3], x[kV1]);
    EXPECT_LT(rel(V, f.glide->V), 1e-6);
    EXPECT_NEAR(alpha, f.glide->alpha, 1e-6);
    EXPECT_NEAR(x[kTheta], f.glide->theta, 1e-6);
    EXPECT_LT(std::abs(x[kW2]), 1e-8);
    EXPECT_LT(rel(V, pub.V), pub.tolerance);
    EXPECT_LT(rel(alpha * kDegPerRad, pub.alpha_deg), pub.tolerance);
    EXPECT_LT(rel(x[kTheta] * kDegPerRad, pub.theta_deg), pub.tolerance);
  }
}

TEST(PublishedEquilibria, ClimbIsTheMirrorOfTheDescent) {
  for (const char* name : {"rogue", "slocum_like"}) {
    SCOPED_TRACE(name);
    // Given a vehicle symmetric above and below its axis in its hydrodynamics (K_L0 = K_M0 = 0)
    const GliderModel model(shipped(name));
    const SteadyGlide down = *inverse_steady_glide(model, -30.0 * kRadPerDeg, 0.3).glide;
    // when it climbs at the same angle and speed
    const SteadyGlide up = *inverse_steady_glide(model, 30.0 * kRadPerDeg, 0.3).glide;
    // then the inputs, angle of attack and pitch change sign and nothing else does
    EXPECT_NEAR(up.m0, -down.m0, 1e-9);
    EXPECT_NEAR(up.rp1, -down.rp1, 1e-9);
    EXPECT_NEAR(up.alpha, -down.alpha, 1e-9);
    EXPECT_NEAR(up.theta, -down.theta, 1e-9);
    EXPECT_TRUE(up.stable_longitudinal);
  }
}

TEST(PublishedEquilibria, SeawingSpiralWithTheMassRolled45Degrees) {
  const GliderModel model(shipped("seawing"));
  // Given the published straight-glide inputs (m0 0.3 kg, mass 2 cm forward) and the mass
  // rolled 45 deg (OpenMAUVe's TestSeawing.mo)
  Input u;
  u.m0 = 0.3;
  u.rp1 = 0.02;
  u.gamma = 45.0 * kRadPerDeg;
  // when the steady turn is solved
  const SteadyTurnResult r = solve_steady_turn(model, u);
  ASSERT_TRUE(r) << r.reason;
  const SteadyTurn& t = *r.turn;
  EXPECT_LT(t.residual, 1e-10);
  // then roll, sideslip and turn rate lie within 10 % of the published spiral. The published
  // rate, 0.0039 rad/s, is the turn rate about the vertical, psi_dot: the body-axis rate
  // w3 = psi_dot cos(phi) cos(theta) is 22 % smaller, and the Earth's rotation, which the
  // source's inertial rate includes, adds less than 7e-5 rad/s to it (docs/vehicles.md).
  const double phi_pub = -13.703, beta_pub = -1.283, rate_pub = 0.0039;
  std::printf("Seawing spiral: phi %.3f (%.3f) deg %+.2f %%, beta %.3f (%.3f) deg %+.2f %%, psi_dot %.5f (%.4f) rad/s "
              "%+.2f %% (w3 %.5f), V %.4f, alpha %.3f deg, theta %.3f deg, turn radius %.1f m\n",
              t.phi * kDegPerRad, phi_pub, 100.0 * (t.phi * kDegPerRad / phi_pub - 1.0), t.beta * kDegPerRad, beta_pub,
              100.0 * (t.beta * kDegPerRad / beta_pub - 1.0), t.turn_rate, rate_pub,
              100.0 * (t.turn_rate / rate_pub - 1.0), t.w_B[2], t.V, t.alpha * kDegPerRad, t.theta * kDegPerRad,
              t.radius());
  EXPECT_LT(rel(t.phi * kDegPerRad, phi_pub), 0.10);
  EXPECT_LT(rel(t.beta * kDegPerRad, beta_pub), 0.10);
  EXPECT_LT(rel(t.turn_rate, rate_pub), 0.10);
  EXPECT_NEAR(t.w_B[2], t.turn_rate * std::cos(t.phi) * std::cos(t.theta), 1e-12);
  // and the 6-DOF plant started from the straight glide with the mass rolled settles into it
  const SteadyGlide straight = *solve_steady_glide(model, u.m0, u.rp1).glide;
  const Vector12 x = settle(model, straight.state(), u, 1500.0);
  EXPECT_NEAR(x[kPhi], t.phi, 1e-4);
  EXPECT_NEAR(x[kTheta], t.theta, 1e-4);
  EXPECT_NEAR(std::asin(x[kV2] / Eigen::Vector3d(x[kV1], x[kV2], x[kV3]).norm()), t.beta, 1e-4);
  EXPECT_NEAR(x[kW3], t.w_B[2], 1e-6);
}

TEST(PublishedEquilibria, SeawingsPublishedMassShiftLiesBetweenTheGlidesWithAndWithoutItsMunkMoment) {
  // Given Seawing, and the same vehicle with equal added masses X_udot = Y_vdot = Z_wdot, which
  // removes the added-mass (Munk) moment (Z_wdot - X_udot) u w that pitches a hull nose up
  const VehicleParams p = shipped("seawing");
  VehicleParams no_munk = p;
  no_munk.rigid.added_mass.Y_vdot = no_munk.rigid.added_mass.Z_wdot = no_munk.rigid.added_mass.X_udot;
  const GliderModel with(p), without(no_munk);
  const double xi = -36.908 * kRadPerDeg, V = 0.49, published_shift = 0.02;
  // when the published glide is solved for on each
  const SteadyGlide a = *inverse_steady_glide(with, xi, V).glide;
  const SteadyGlide b = *inverse_steady_glide(without, xi, V).glide;
  // then the net buoyancy is the same (the moment does not enter the force balance) and the
  // published mass shift lies between the two: the source balances less of the Munk moment
  // than the full added-mass matrix gives (docs/vehicles.md)
  EXPECT_NEAR(a.m0, b.m0, 1e-9);
  EXPECT_GT(a.rp1, published_shift);
  EXPECT_LT(b.rp1, published_shift);
  // and so do the glides the published inputs (0.3 kg, 2 cm) give on each
  const SteadyGlide fa = *solve_steady_glide(with, 0.3, published_shift).glide;
  const SteadyGlide fb = *solve_steady_glide(without, 0.3, published_shift).glide;
  const double published_theta = -35.641 * kRadPerDeg;
  EXPECT_GT(fa.theta, published_theta);
  EXPECT_LT(fb.theta, published_theta);
  std::printf("Seawing at xi -36.908 deg, 0.49 m/s: shift %.5f m with the Munk moment, %.5f m without (0.02);\n"
              "  inputs 0.3 kg, 0.02 m: V %.4f theta %.2f alpha %.3f deg with it, V %.4f theta %.2f alpha %.3f deg "
              "without (0.49, -35.64, 1.267)\n",
              a.rp1, b.rp1, fa.V, fa.theta * kDegPerRad, fa.alpha * kDegPerRad, fb.V, fb.theta * kDegPerRad,
              fb.alpha * kDegPerRad);
}
