// SPDX-License-Identifier: BSD-3-Clause
// Steering a glider that has no tail by rolling its movable mass (control/lateral_response.h,
// control/pid.h), and the controllers, logs and input files of such a vehicle (Seawing,
// config/controllers/seawing.yaml).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "glidetrack/control/backstepping.h"
#include "glidetrack/control/controller_config.h"
#include "glidetrack/control/lateral_response.h"
#include "glidetrack/control/pid.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/io/scenario_file.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/loop/log_layout.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/model/steady_glide.h"
#include "glidetrack/references/linear_glide.h"
#include "glidetrack/simulation/tracking.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;

namespace {

const std::string kSource = GLIDETRACK_SOURCE_DIR;

VehicleParams seawing() { return load_vehicle_file(kSource + "/config/vehicles/seawing.yaml"); }

std::vector<ControllerSpec> seawing_presets(const std::vector<std::string>& names) {
  const ConfigNode root = ConfigNode::load_file(kSource + "/config/controllers/seawing.yaml");
  return read_controller_presets(root, names, seawing().actuators);
}

// The steady turn with the mass rolled by gamma from the steady glide at glide angle xi.
SteadyTurn turn_from_glide(const GliderModel& model, double xi, double gamma) {
  const SteadyGlideResult g = inverse_steady_glide(model, xi, 0.45);
  EXPECT_TRUE(g) << g.reason;
  Input u = g.glide->input();
  u.gamma = gamma;
  const SteadyTurnResult t = solve_steady_turn(model, u);
  EXPECT_TRUE(t) << t.reason;
  return *t.turn;
}

}  // namespace

TEST(RollingMass, SteadyTurnGainPredictsTheSpiralOfASmallRoll) {
  const GliderModel model(seawing());
  for (const double xi : {-35.0 * kRadPerDeg, 35.0 * kRadPerDeg}) {
    // Given the steady glide at +-35 deg and its lateral response to the rolling mass
    const SteadyGlide g = *inverse_steady_glide(model, xi, 0.45).glide;
    const LateralResponse lat =
        lateral_response(model, g.state(), g.input(), TurnActuator::kRollingMass);
    ASSERT_TRUE(lat.stable);
    // when the mass is rolled by 2 deg and the steady turn is solved
    const double gamma = 2.0 * kRadPerDeg;
    const SteadyTurn t = turn_from_glide(model, xi, gamma);
    // then the linear gain predicts its turn rate to within 3 % (the rest is second order)
    EXPECT_NEAR(lat.psi_rate_gain * gamma, t.turn_rate, 0.03 * std::abs(t.turn_rate)) << xi;
  }
}

TEST(RollingMass, PidTakesTheTurnSenseOfDiveAndClimbFromTheModel) {
  const GliderModel model(seawing());
  const RollTurnSigns s = roll_turn_signs(model);
  // The signs are those of the steady turns the solver finds with the mass rolled 10 deg: Seawing
  // rolled to port turns to starboard diving (the published spiral, docs/vehicles.md).
  const double dive = turn_from_glide(model, -30.0 * kRadPerDeg, 10.0 * kRadPerDeg).turn_rate;
  const double climb = turn_from_glide(model, 30.0 * kRadPerDeg, 10.0 * kRadPerDeg).turn_rate;
  EXPECT_EQ(s.descending, dive > 0.0 ? 1.0 : -1.0);
  EXPECT_EQ(s.climbing, climb > 0.0 ? 1.0 : -1.0);
  EXPECT_GT(dive, 0.0);
}

TEST(RollingMass, EveryControllerStraightensOntoADiveByRollingTheMass) {
  // Given Seawing, a steady 30 deg dive at 0.4 m/s as the reference, and a start 10 m to the side
  // of it heading 40 deg off
  const VehicleParams p = seawing();
  const GliderModel model(p);
  const double xi = -30.0 * kRadPerDeg, V = 0.4;
  LinearGlideParams lg;
  lg.p0 = Eigen::Vector3d(0.0, 0.0, 20.0);
  lg.velocity = Eigen::Vector3d(V * std::cos(xi), 0.0, -V * std::sin(xi));
  lg.theta = inverse_steady_glide(model, xi, V).glide->theta;
  const LinearGlide reference(lg, "dive");
  TrackingRunSettings settings;
  settings.sim.duration = 900.0;
  settings.sim.dt = 0.05;
  settings.sim.control_period = 0.1;
  settings.sim.limits = p.actuators;
  settings.x0[kY] = 10.0;
  settings.x0[kZ] = 20.0;
  settings.x0[kPsi] = 40.0 * kRadPerDeg;
  settings.x0[kV1] = 0.3;
  for (const ControllerSpec& spec : seawing_presets({"proposed", "baseline", "pid", "recommended"})) {
    std::unique_ptr<Controller> c = make_controller(spec, model);
    std::vector<double> rows;
    // when it flies the dive
    const TrackingResult r = run_tracking(model, *c, reference, settings, rows);
    // then it completes, never moves the tail it does not have, turns by rolling the mass onto
    // the reference's course, and ends within 5 m of P_d with the proposed design and the
    // recommended one; the baseline (c = 0) and the PID lag further behind along the track.
    ASSERT_EQ(r.run.reason, StopReason::kCompleted) << spec.name;
    const std::vector<std::string> cols = tracking_log_columns(p.actuators);
    ASSERT_EQ(std::count(cols.begin(), cols.end(), "delta"), 0);
    const std::size_t n = cols.size();
    const std::size_t g = static_cast<std::size_t>(std::find(cols.begin(), cols.end(), "gamma") - cols.begin());
    const std::size_t e_psi = static_cast<std::size_t>(std::find(cols.begin(), cols.end(), "e_psi") - cols.begin());
    double largest_roll = 0.0;
    for (std::size_t k = 0; k < rows.size() / n; ++k) largest_roll = std::max(largest_roll, std::abs(rows[k * n + g]));
    EXPECT_GT(largest_roll, 5.0 * kRadPerDeg) << spec.name;
    EXPECT_LT(r.actuators.delta.travel_per_minute, 1e-15) << spec.name;
    EXPECT_GT(r.actuators.gamma.travel_per_minute, 0.0) << spec.name;
    const bool proposed = spec.name == "proposed" || spec.name == "recommended";
    EXPECT_LT(r.metrics.final_e_rho, proposed ? 5.0 : 20.0) << spec.name;
    const std::size_t psi = static_cast<std::size_t>(std::find(cols.begin(), cols.end(), "psi") - cols.begin());
    std::printf("%s: final e_rho %.2f m, psi %.2f deg, e_psi %.2f deg, largest roll %.1f deg\n", spec.name.c_str(),
                r.metrics.final_e_rho, rows[rows.size() - n + psi] * kDegPerRad, rows[rows.size() - n + e_psi] * kDegPerRad,
                largest_roll * kDegPerRad);
    EXPECT_LT(std::abs(wrap_angle(rows[rows.size() - n + psi])), 10.0 * kRadPerDeg) << spec.name;
  }
}

TEST(RollingMass, AVehicleWithoutATailRefusesTheYawChannelsThatSteerWithOne) {
  // Given the Miniglider's presets, which include yaw: sideslip, read for Seawing's actuators
  const ConfigNode root = ConfigNode::load_file(kSource + "/config/controllers/experiment.yaml");
  try {
    read_controller_presets(root, {"proposed"}, seawing().actuators);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    // then the first preset that steers with a tail is refused at its yaw key, with its line
    const std::string what = e.what();
    EXPECT_NE(what.find("controllers.proposed_sideslip.yaw"), std::string::npos) << what;
    EXPECT_NE(what.find("experiment.yaml:"), std::string::npos) << what;
    EXPECT_NE(what.find("no tail"), std::string::npos) << what;
  }
  // and the law itself refuses it too
  BacksteppingConfig c;
  c.limits = seawing().actuators;
  c.yaw = YawChannel::kSideslip;
  EXPECT_THROW(validate(c), std::invalid_argument);
}

TEST(RollingMass, InputsOfAnActuatorTheVehicleLacksAreRefusedAtTheirKey) {
  const ActuatorLimits a = seawing().actuators;
  // A row with a tail angle for a vehicle without a tail
  const ConfigNode rows = ConfigNode::parse("inputs:\n  - {t: 0, m0: 0.3, rp1: 0.02, delta: 0.1}\n", "rows.yaml").at("inputs");
  try {
    read_input_schedule(rows, a);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("rows.yaml:2"), std::string::npos) << what;
    EXPECT_NE(what.find("[0].delta"), std::string::npos) << what;
    EXPECT_NE(what.find("no tail"), std::string::npos) << what;
  }
  // and a row without the roll it needs
  EXPECT_THROW(read_input_schedule(ConfigNode::parse("inputs:\n  - {t: 0, m0: 0.3, rp1: 0.02}\n", "r.yaml").at("inputs"), a),
               ConfigError);
  // while a row with the roll is read
  const std::vector<ScheduleRow> ok =
      read_input_schedule(ConfigNode::parse("inputs:\n  - {t: 0, m0: 0.3, rp1: 0.02, gamma: 0.5}\n", "r.yaml").at("inputs"), a);
  ASSERT_EQ(ok.size(), 1u);
  EXPECT_EQ(ok[0].u.gamma, 0.5);
  EXPECT_EQ(ok[0].u.delta, 0.0);
}

TEST(RollingMass, LogColumnsFollowTheVehiclesActuators) {
  const std::vector<std::string> fish = tracking_log_columns(ActuatorLimits::paper());
  const std::vector<std::string> glider = tracking_log_columns(seawing().actuators);
  auto has = [](const std::vector<std::string>& c, const char* n) { return std::find(c.begin(), c.end(), n) != c.end(); };
  EXPECT_TRUE(has(fish, "delta") && has(fish, "delta_cmd"));
  EXPECT_FALSE(has(fish, "gamma"));
  EXPECT_TRUE(has(glider, "gamma") && has(glider, "gamma_cmd"));
  EXPECT_FALSE(has(glider, "delta"));
  EXPECT_EQ(fish.size(), glider.size());
}

TEST(RollingMass, ASteeplyRolledDiveReversesTheIncrementalGainButNotTheTurn) {
  // Given Seawing's steady dive at -53 deg and 0.26 m/s, and its steady turn with the mass rolled
  // 54 deg to starboard (gamma < 0), as the proposed law flew train-000096 of its benchmark
  const GliderModel model(seawing());
  const SteadyGlide g = *inverse_steady_glide(model, -53.0 * kRadPerDeg, 0.26).glide;
  Input u = g.input();
  u.gamma = -0.94;
  const SteadyTurnResult t = solve_steady_turn(model, u);
  ASSERT_TRUE(t) << t.reason;
  // when the lateral response is taken at the rolled turn and at the glide wings level
  const Vector12 x = t.turn->state();
  const double rolled = lateral_response(model, x, u, TurnActuator::kRollingMass).psi_rate_gain;
  const double level = lateral_response(model, g.state(), g.input(), TurnActuator::kRollingMass).psi_rate_gain;
  std::printf("dive at -53 deg: turn rate %.5f rad/s with gamma -0.94; gain %.5f rad/s per rad rolled, %.5f level\n",
              t.turn->turn_rate, rolled, level);
  // then the roll turns the glide the way the wings-level gain says (gamma < 0: to port), while
  // the incremental gain of the rolled state has the other sign: a law dividing by it would
  // roll further into the turn it wants to leave
  EXPECT_GT(level, 0.0);
  EXPECT_LT(t.turn->turn_rate, 0.0);
  EXPECT_LT(rolled, 0.0);
}
