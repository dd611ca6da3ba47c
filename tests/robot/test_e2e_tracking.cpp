// End to end: sim-robot and run-robot as two processes on a stepped (accelerated) clock fly
// Eq. (21) with the proposed controller, the estimator and noisy sensors; the true tracking
// errors of the plant must match the same pipeline run in one process.
//
// The in-process run here is the pipeline of Sec. 5.3 written out with the library pieces:
// run_simulation (plant, actuators, RK4) -> SensorSuite -> Estimator -> controller, one
// control update per 0.1 s. The two-process run differs only by the protocol: numbers
// printed in text, and the robot's command resolution.
#include <gtest/gtest.h>

#include <cmath>

#include "glidetrack/control/tracking_errors.h"
#include "glidetrack/estimation/sensor_suite.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/simulation/simulation.h"
#include "robot_configs.h"
#include "robot_pipeline.h"

using namespace glidetrack;
using namespace glidetrack::test;

namespace {

constexpr double kDuration = 90.0;  // [s]: more than one 75 s depth period of Eq. (21)

struct Track {
  std::vector<double> t;
  std::vector<Vector12> x;
};

struct Rms {
  double e_z = 0, e_rho = 0, e_theta = 0, xi = 0;
};

Rms rms(const Track& tr, const Reference& ref) {
  Rms r;
  const ErrorSettings metric;  // c = pi/9
  for (std::size_t i = 0; i < tr.t.size(); ++i) {
    const Eigen::Vector4d P = ref.sample(tr.t[i]).P;
    const Vector12& x = tr.x[i];
    const TrackingErrors e = tracking_errors(x[kX], x[kY], x[kZ], x[kTheta], x[kPsi], P[0], P[1], P[2], P[3], metric);
    r.e_z += e.e_z * e.e_z;
    r.e_rho += e.e_rho * e.e_rho;
    r.e_theta += e.e_theta * e.e_theta;
    r.xi += e.xi * e.xi;
  }
  const double n = static_cast<double>(tr.t.size());
  r.e_z = std::sqrt(r.e_z / n);
  r.e_rho = std::sqrt(r.e_rho / n);
  r.e_theta = std::sqrt(r.e_theta / n);
  r.xi = std::sqrt(r.xi / n);
  return r;
}

// The same pipeline in one process.
Track fly_in_process(bool noise) {
  Pipeline p;
  SensorConfig sensors = load_sensor_config(source_path("config/sensors/default.yaml"));
  if (!noise) sensors = sensors.noise_free();
  SensorSuite suite(sensors, paper_tank(), 7);  // the seed of robot_configs.h
  SimulationSettings s;
  s.duration = kDuration;
  s.dt = 0.01;
  s.control_period = 0.1;
  State x0;
  x0.x = eq21_launch();
  p.estimator.reset(x0, 0.0);
  p.controller->reset();
  Track tr;
  double t_prev = 0.0;
  bool first = true;
  run_simulation(
      p.model, s, eq21_launch(), Input{},
      [&](double t, const Vector12& x, const Input& achieved) {
        const MeasurementBundle& y = suite.sample(t, x);
        const Estimate& e = p.estimator.update(y, achieved, first ? 0.0 : t - t_prev);
        first = false;
        t_prev = t;
        const Input u = p.controller->compute(e.x, p.reference->sample(t), t, ControlContext{achieved, 0.1});
        return clamp_to_range(s.limits, u);
      },
      [&](double t, const Vector12& x, const Input&, const Input&) {
        tr.t.push_back(t);
        tr.x.push_back(x);
      });
  return tr;
}

// The plant's true state from sim-robot's plant.csv.
Track plant_track(const std::string& path) {
  const CsvTable log = read_csv(path);
  Track tr;
  const int c_t = log.column("t"), c_x = log.column("x");
  for (const auto& row : log.rows) {
    tr.t.push_back(row[static_cast<std::size_t>(c_t)]);
    Vector12 x;
    for (int i = 0; i < 12; ++i) x[i] = row[static_cast<std::size_t>(c_x + i)];
    tr.x.push_back(x);
  }
  return tr;
}

double max_position_gap(const Track& a, const Track& b) {
  double gap = 0.0;
  for (std::size_t i = 0; i < std::min(a.t.size(), b.t.size()); ++i)
    gap = std::max(gap, (a.x[i].head<3>() - b.x[i].head<3>()).norm());
  return gap;
}

void expect_same_times(const Track& a, const Track& b) {
  ASSERT_EQ(a.t.size(), b.t.size());
  for (std::size_t i = 0; i < a.t.size(); ++i) ASSERT_NEAR(a.t[i], b.t[i], 1e-9) << i;
}

}  // namespace

TEST(EndToEnd, TwoProcessesAtFullPrecisionReproduceTheInProcessRun) {
  // Given the protocol at full precision (17-digit replies, 6-decimal commands)
  SimOptions so;
  so.reply_digits = 17;
  RunOptions ro;
  ro.duration = kDuration;
  ro.pct_decimals = 6;
  ro.servo_decimals = 6;
  const TwoProcessRun r = run_two_processes("e2e_full", so, ro, 120.0 * time_scale());
  ASSERT_EQ(r.run_exit, 0) << read_text(r.dir + "/run.out");
  ASSERT_EQ(r.sim_exit, 0) << read_text(r.dir + "/sim.out");
  const Track robot = plant_track(r.plant_log());
  const Track ref = fly_in_process(true);
  expect_same_times(robot, ref);
  // Then the plant flies the in-process path to within the commands' resolution
  // (1e-6 % of stroke, 1e-6 deg) amplified over 90 s
  const double gap = max_position_gap(robot, ref);
  EXPECT_LT(gap, 1e-4);
  const Rms a = rms(robot, *make_named_reference("eq21")), b = rms(ref, *make_named_reference("eq21"));
  EXPECT_NEAR(a.e_z, b.e_z, 1e-5);
  EXPECT_NEAR(a.e_rho, b.e_rho, 1e-5);
  EXPECT_NEAR(a.e_theta, b.e_theta, 1e-5);
  EXPECT_NEAR(a.xi, b.xi, 1e-5);
  std::printf("full precision: max position gap %.3g m; RMS e_rho %.6f / %.6f m\n", gap, a.e_rho, b.e_rho);
}

TEST(EndToEnd, TheRobotsCommandResolutionChangesTheErrorsLittle) {
  // Given the robot's own resolution: whole servo degrees, 0.01 % of stroke, 9-digit replies
  SimOptions so;
  RunOptions ro;
  ro.duration = kDuration;
  const TwoProcessRun r = run_two_processes("e2e_robot", so, ro, 120.0 * time_scale());
  ASSERT_EQ(r.run_exit, 0) << read_text(r.dir + "/run.out");
  const Track robot = plant_track(r.plant_log());
  const Track ref = fly_in_process(true);
  expect_same_times(robot, ref);
  const auto eq21 = make_named_reference("eq21");
  const Rms a = rms(robot, *eq21), b = rms(ref, *eq21);
  // Then every RMS error is within the stated tolerance of the in-process run
  EXPECT_NEAR(a.e_z, b.e_z, 0.005);        // [m]
  EXPECT_NEAR(a.e_rho, b.e_rho, 0.02);     // [m]
  EXPECT_NEAR(a.e_theta, b.e_theta, 0.005);  // [rad]
  EXPECT_NEAR(a.xi, b.xi, 0.005);          // [rad]
  std::printf("RMS two-process vs in-process: e_z %.5f/%.5f e_rho %.5f/%.5f e_theta %.5f/%.5f xi %.5f/%.5f; max gap %.4f m\n",
              a.e_z, b.e_z, a.e_rho, b.e_rho, a.e_theta, b.e_theta, a.xi, b.xi, max_position_gap(robot, ref));
  // And the runtime's own log holds every cycle
  const CsvTable log = read_csv(r.run_log());
  EXPECT_EQ(log.rows.size(), static_cast<std::size_t>(kDuration * 10.0 + 1.0));
}
