// SPDX-License-Identifier: BSD-3-Clause
// Path following (docs/guidance.md): the projection of the adaptive law, the mission's path and
// switching, and the defining property of each guidance law on a straight leg in a constant
// cross current -- the cross-track error goes to zero, and ALOS's crab-angle estimate converges
// to the true crab angle -- on the Miniglider (tail) and Seawing (rolling mass).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "glidetrack/control/controller_config.h"
#include "glidetrack/guidance/line_of_sight.h"
#include "glidetrack/guidance/mission.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/simulation/mission_file.h"
#include "glidetrack/simulation/mission_run.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;

namespace {

const std::string kSource = GLIDETRACK_SOURCE_DIR;

struct Vehicle {
  std::string name;
  VehicleParams params;
  double length;     // [m]: distances of the mission
  double speed;      // [m/s]
  double glide;      // [rad]
  double band[2];    // [m]
  double current;    // cross current [m/s]
};

Vehicle vehicle(const std::string& name) {
  const bool mini = name == "miniglider";
  Vehicle v;
  v.name = name;
  v.params = load_vehicle_file(kSource + "/config/vehicles/" + name + ".yaml");
  v.length = mini ? 1.0 : 20.0;
  v.speed = mini ? 0.05 : 0.4;
  v.glide = (mini ? 40.0 : 30.0) * kRadPerDeg;
  v.band[0] = mini ? 0.2 : 5.0;
  v.band[1] = mini ? 2.0 : 100.0;
  v.current = mini ? 0.01 : 0.1;
  return v;
}

// The law of the vehicle's shipped guidance file (config/guidance/).
PathFollowerConfig law_config(const Vehicle& v, GuidanceLaw law) {
  const ConfigNode root = ConfigNode::load_file(kSource + "/config/guidance/" + v.name + ".yaml");
  return read_guidance_file(root, {to_string(law)}, v.params.actuators).front();
}

// What the last quarter of a straight-leg run shows.
struct Settled {
  MissionRunResult result;
  double max_cross = 0.0;   // largest |y_e| [m]
  double crab = 0.0;        // mean course minus heading [rad]
  double beta_hat = 0.0;    // mean ALOS estimate [rad]
};

// One leg north of `leg_L` L, yo-yoing through the vehicle's band, with a time limit [s].
Mission straight_leg(const Vehicle& v, double leg_L, double time_limit) {
  Mission m;
  m.waypoints = {{0.0, 0.0, 0.0}, {leg_L * v.length, 0.0, 0.0}};
  m.depth_min = v.band[0];
  m.depth_max = v.band[1];
  m.glide_angle = v.glide;
  m.speed = v.speed;
  m.switch_radius = 2.0 * v.length;
  m.time_limit = time_limit;
  return m;
}

// RK4 at 0.05 s, 10 Hz control, the vehicle's actuators.
SimulationSettings ten_hertz(const Vehicle& v) {
  SimulationSettings sim;
  sim.dt = 0.05;
  sim.control_period = 0.1;
  sim.limits = v.params.actuators;
  return sim;
}

// At the top of the band, level, at half the mission speed, `cross` [m] to port of the leg.
Vector12 start_of(const Vehicle& v, double cross) {
  Vector12 x0 = Vector12::Zero();
  x0[kY] = -cross;
  x0[kZ] = v.band[0];
  x0[kV1] = 0.5 * v.speed;
  return x0;
}

Settled fly_straight_leg(const Vehicle& v, GuidanceLaw law, double current, double duration) {
  const MissionPath path(straight_leg(v, 2000.0, duration), v.band[0]);
  const GliderModel model(v.params);
  const SimulationSettings sim = ten_hertz(v);
  const Vector12 x0 = start_of(v, 5.0 * v.length);  // starts off the track
  const PathFollowerConfig config = law_config(v, law);
  const LogLayout layout = mission_log_layout(v.params.actuators, law);
  const std::size_t t_col = layout.at("t"), cross = layout.at("cross_track"), psi = layout.at("psi");
  const std::size_t x_col = layout.at("x"), y_col = layout.at("y");
  const bool alos = law == GuidanceLaw::kAlos;
  const std::size_t beta = alos ? layout.at("beta_hat") : 0;
  Settled s;
  long n = 0;
  double last_x = 0.0, last_y = 0.0, last_t = -1.0;
  s.result = run_mission(model, model, path, config, sim, CurrentModel::steady({0.0, current, 0.0}), x0, Input{},
                         [&](const LogRow& row) {
                           const double* r = row.data();
                           if (r[t_col] >= 0.75 * duration) {
                             s.max_cross = std::max(s.max_cross, std::abs(r[cross]));
                             if (last_t >= 0.0) {
                               const double course = std::atan2(r[y_col] - last_y, r[x_col] - last_x);
                               s.crab += wrap_angle(course - r[psi]);
                               if (alos) s.beta_hat += r[beta];
                               ++n;
                             }
                             last_t = r[t_col];
                             last_x = r[x_col];
                             last_y = r[y_col];
                           }
                         });
  s.crab /= static_cast<double>(std::max(n, 1L));
  s.beta_hat /= static_cast<double>(std::max(n, 1L));
  return s;
}

// The run stayed finite and in the Euler angles' domain, and ended within 0.1 L of the track.
void expect_on_track(const Settled& s, const Vehicle& v) {
  ASSERT_NE(s.result.reason, StopReason::kNonFinite) << s.result.message;
  EXPECT_EQ(s.result.metrics.euler_limit_samples, 0);
  EXPECT_LT(s.max_cross, 0.1 * v.length) << v.name;
}

}  // namespace

TEST(Projection, FadesTheUpdateBetweenTheBoundAndItsMargin) {
  const double M = 0.3, eps = 0.01;
  // Inside the bound, or pointing inwards, the update passes unchanged.
  EXPECT_EQ(projection(0.1, 2.0, M, eps), 2.0);
  EXPECT_EQ(projection(M, 2.0, M, eps), 2.0);
  EXPECT_EQ(projection(M + 0.5 * eps, -2.0, M, eps), -2.0);
  // Between M and M + eps it is scaled by 1 - (t^2 - M^2) / (M_hat^2 - M^2): half way out in
  // t^2 passes half the update (with MSS's numerator M_hat^2 - M^2 it would pass none).
  const double M_hat = M + eps, t = std::sqrt(0.5 * (M * M + M_hat * M_hat));
  EXPECT_NEAR(projection(t, 2.0, M, eps), 1.0, 1e-12);
  EXPECT_NEAR(projection(-t, -2.0, M, eps), -1.0, 1e-12);
  EXPECT_EQ(projection(M_hat, 2.0, M, eps), 0.0);
  EXPECT_EQ(projection(M_hat + 1.0, 2.0, M, eps), 0.0);
  // An estimate driven outwards for ever stays within M_hat.
  double theta = 0.0;
  for (int i = 0; i < 100000; ++i) theta += 0.001 * projection(theta, 1.0, M, eps);
  EXPECT_GT(theta, M);
  EXPECT_LE(theta, M_hat);
}

TEST(MissionPath, ErrorsSwitchingAndTheYoyoFollowTheirDefinitions) {
  Mission m;
  m.waypoints = {{0, 0, 0}, {100, 0, 0}, {100, 100, 0}};
  m.depth_min = 5.0;
  m.depth_max = 25.0;
  m.glide_angle = std::atan(0.5);
  m.speed = 0.3;
  m.switch_radius = 10.0;
  m.time_limit = 1000.0;
  const MissionPath path(m, 5.0);
  EXPECT_DOUBLE_EQ(path.length(), 200.0);
  // y_e > 0 to starboard: east of a northbound leg.
  const PathErrors e = path.errors({40.0, 3.0, 10.0}, 0, 0, 0.0);
  EXPECT_DOUBLE_EQ(e.along, 40.0);
  EXPECT_DOUBLE_EQ(e.cross, 3.0);
  EXPECT_DOUBLE_EQ(e.pi_h, 0.0);
  // The yo-yo descends at slope 1/2 from 5 m: at 10 m flown it is at 10 m, at 40 m flown at 25
  // m and climbing.
  EXPECT_DOUBLE_EQ(path.depth(10.0), 10.0);
  EXPECT_DOUBLE_EQ(path.depth(40.0), 25.0);
  EXPECT_DOUBLE_EQ(path.depth(50.0), 20.0);
  EXPECT_LT(path.depth_slope(50.0), 0.0);
  EXPECT_GT(path.errors({0, 0, 0}, 0, 0, 50.0).pi_v, 0.0);
  // Switching: within the radius of waypoint 1 the second leg becomes active, and the waypoint
  // counts as reached; a vehicle that misses the circle switches at the normal plane, passed.
  MissionTracker tr(path);
  tr.update(0.0, {50.0, 0.0, 5.0});
  EXPECT_EQ(tr.leg(), 0);
  tr.update(1.0, {95.0, 0.0, 5.0});
  EXPECT_EQ(tr.leg(), 1);
  EXPECT_EQ(tr.reached(), 1);
  tr.update(2.0, {80.0, 50.0, 5.0});
  tr.update(3.0, {130.0, 101.0, 5.0});
  EXPECT_EQ(tr.leg(), 2);
  EXPECT_EQ(tr.passed(), 1);
  EXPECT_TRUE(tr.done());
}

TEST(MissionPath, TheLoiterContinuesTheLastLegsPathDistance) {
  Mission m;
  m.waypoints = {{0, 0, 0}, {100, 0, 0}};
  m.depth_min = 5.0;
  m.depth_max = 25.0;
  m.glide_angle = 0.5;
  m.speed = 0.3;
  m.switch_radius = 10.0;
  m.loiter_radius = 20.0;
  m.loiter_duration = 100.0;
  m.time_limit = 1000.0;
  const MissionPath path(m, 5.0);
  MissionTracker tr(path);
  // The vehicle switches to the loiter 5 m short of the last waypoint, then flies round the
  // circle (centre 20 m to starboard) for more than a lap.
  double s_last = tr.update(0.0, {90.0, 0.0, 5.0}).s;
  tr.update(1.0, {95.0, 0.0, 5.0});
  ASSERT_EQ(tr.leg(), path.legs());
  EXPECT_NEAR(tr.errors().s, 95.0, 0.5);
  s_last = tr.errors().s;
  const Eigen::Vector2d c = path.loiter_centre();
  for (int i = 1; i <= 90; ++i) {
    const double a = -0.5 * kPi + 0.1 * i;  // from the circle's start, turning to starboard
    const PathErrors& e = tr.update(1.0 + i, {c[0] + 20.0 * std::cos(a), c[1] + 20.0 * std::sin(a), 5.0});
    if (i == 1)
      EXPECT_NEAR(e.s, path.length() + 2.0, 1e-9);  // 0.1 rad round the circle from its start
    else
      EXPECT_NEAR(e.s - s_last, 2.0, 1e-9) << i;  // 0.1 rad of a 20 m circle each step
    EXPECT_NEAR(e.cross, 0.0, 1e-9);
    s_last = e.s;
  }
  EXPECT_GT(s_last, path.length() + 2.0 * kPi * 20.0);
  EXPECT_FALSE(tr.done());
  tr.update(101.5, {c[0], c[1] - 20.0, 5.0});
  EXPECT_TRUE(tr.done());
}

TEST(MissionPath, RefusesWhatCannotBeFlown) {
  Mission m;
  m.waypoints = {{0, 0, 0}, {5, 0, 0}};
  m.depth_min = 5.0;
  m.depth_max = 25.0;
  m.glide_angle = 0.5;
  m.speed = 0.3;
  m.switch_radius = 10.0;
  m.time_limit = 1000.0;
  EXPECT_THROW(validate(m), std::invalid_argument);  // a leg shorter than the switch radius
  m.waypoints[1] = {50, 0, 0};
  EXPECT_NO_THROW(validate(m));
  m.depth_max = 4.0;
  EXPECT_THROW(validate(m), std::invalid_argument);
}

class StraightLeg : public ::testing::TestWithParam<std::string> {};

TEST_P(StraightLeg, AlosEstimatesTheCrabAngleAndTheCrossTrackErrorVanishes) {
  const Vehicle v = vehicle(GetParam());
  const double duration = 2500.0 * v.length / (10.0 * v.speed);
  const Settled s = fly_straight_leg(v, GuidanceLaw::kAlos, v.current, duration);
  expect_on_track(s, v);
  // The crab angle the current needs is about asin(c / U): several degrees.
  EXPECT_GT(std::abs(s.crab), 0.5 * std::asin(v.current / (v.speed * std::cos(v.glide))));
  EXPECT_NEAR(s.beta_hat, s.crab, 0.15 * std::abs(s.crab)) << v.name;
}

TEST_P(StraightLeg, IlosBringsTheCrossTrackErrorToZero) {
  const Vehicle v = vehicle(GetParam());
  // The integral state settles more slowly than ALOS's estimate: twice the run.
  const double duration = 5000.0 * v.length / (10.0 * v.speed);
  expect_on_track(fly_straight_leg(v, GuidanceLaw::kIlos, v.current, duration), v);
}

TEST_P(StraightLeg, TheBacksteppingLawBringsTheCrossTrackErrorToZero) {
  const Vehicle v = vehicle(GetParam());
  const double duration = 2500.0 * v.length / (10.0 * v.speed);
  expect_on_track(fly_straight_leg(v, GuidanceLaw::kBackstepping, v.current, duration), v);
}

// On Seawing the path-parameter law does not hold the track (docs/guidance.md, "Status").
TEST(StraightLegMiniglider, ThePathParameterLawBringsTheCrossTrackErrorToZero) {
  const Vehicle v = vehicle("miniglider");
  const double duration = 2500.0 * v.length / (10.0 * v.speed);
  expect_on_track(fly_straight_leg(v, GuidanceLaw::kPathParameter, v.current, duration), v);
}

TEST_P(StraightLeg, ACurrentTheVehicleCannotStemIsReportedInfeasible) {
  const Vehicle v = vehicle(GetParam());
  // Straight against the leg at 1.2 times the glide's horizontal speed.
  const double U = v.speed * std::cos(v.glide);
  Mission m = straight_leg(v, 500.0, 1e5);
  m.progress_window = 50.0 * v.length / v.speed;
  const MissionPath path(m, v.band[0]);
  const GliderModel model(v.params);
  const MissionRunResult r = run_mission(model, model, path, law_config(v, GuidanceLaw::kAlos), ten_hertz(v),
                                         CurrentModel::steady({-1.2 * U, 0.0, 0.0}), start_of(v, 0.0), Input{});
  EXPECT_FALSE(r.metrics.feasible_a_priori);
  EXPECT_EQ(r.reason, StopReason::kInfeasible) << r.message;
  EXPECT_FALSE(r.metrics.feasible);
  // It stopped after a few progress windows, not at the time limit.
  EXPECT_LT(r.metrics.time, 5.0 * m.progress_window);
}

INSTANTIATE_TEST_SUITE_P(Vehicles, StraightLeg, ::testing::Values("miniglider", "seawing"));
