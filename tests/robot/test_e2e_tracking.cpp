// SPDX-License-Identifier: BSD-3-Clause
// End to end: sim-robot and run-robot as two processes on a stepped (accelerated) clock fly
// Eq. (21) with the proposed controller, the estimator and noisy sensors; the plant's path must
// be that of the same pipeline run in one process, to 1e-9, however the two processes are
// scheduled (scripts/e2e_under_load.sh runs these tests with CPU-bound competitors on the same
// cores, natively and under qemu).
//
// The in-process run is built from the same two config files with the library pieces, and
// differs from the two-process run by the sockets only: the server's plant (run_simulation:
// actuators, RK4 of the plant at the server's step), its sensors (SensorSuite, the server's
// seed) and its replies (sensors sampled once per cycle, the newest IMU and depth sample held,
// each camera frame reported once, numbers printed with the server's reply digits), parsed by
// the runtime's protocol into the runtime's RobotCycle, and each command formatted and
// applied as the server applies it.
#include <gtest/gtest.h>

#include <cmath>

#include "glidetrack/control/tracking_errors.h"
#include "glidetrack/estimation/sensor_suite.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/robot/robot_config.h"
#include "glidetrack/loop/run_loop.h"
#include "robot_configs.h"
#include "robot_pipeline.h"

using namespace glidetrack;
using namespace glidetrack::test;

namespace {

constexpr double kDuration = 90.0;  // [s]: more than one 75 s depth period of Eq. (21)
// Wall-clock bound of a two-process run: a guard against a hang, not a timing requirement; the
// 90 s flights take seconds natively and about a minute under qemu on a loaded machine.
const double kHangGuard = 600.0 * time_scale();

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

// The two-process pipeline in one process, from the config files the two processes load.
Track fly_in_process(const std::string& sim_yaml_path, const std::string& run_yaml_path, double duration) {
  const SimRobotConfig sc = load_sim_robot_config(sim_yaml_path);
  const RunRobotConfig rc = load_run_robot_config(run_yaml_path);
  const GliderModel plant(sc.vehicle), model(rc.vehicle);
  SensorSuite suite(sc.sensor_noise ? sc.sensors : sc.sensors.noise_free(), sc.tank, sc.sensor_seed);
  const std::unique_ptr<Estimator> made = make_estimator(model, rc.estimator);
  Estimator& estimator = *made;
  std::unique_ptr<Controller> controller = make_controller(rc.controller, model);
  FailsafeMonitor failsafe(rc.failsafe);
  const TextProtocol protocol(rc.protocol);
  const double period = 1.0 / rc.runtime.rate;
  RobotCycle cycle(estimator, *controller, *rc.reference, rc.wiring, failsafe, rc.runtime.metric_errors, period);
  State launch;
  launch.x = rc.launch.x;
  cycle.reset(launch, rc.launch.achieved);
  SimulationSettings s;
  s.duration = duration;
  s.dt = sc.server.dt;
  s.control_period = period;
  s.limits = sc.wiring.limits;
  const int digits = sc.server.reply_digits;

  ImuSample imu;
  DepthSample depth;
  CameraFrame camera;
  bool camera_pending = false;
  double t_prev = 0.0;
  bool first = true;
  Track tr;
  auto policy = [&](double t, const Vector12& x, const Input& achieved) {
    // The server at time t: the sensors sampled once, the newest samples held.
    const MeasurementBundle& y = suite.sample(t, x);
    if (y.imu.valid) imu = y.imu;
    if (y.depth.valid) depth = y.depth;
    if (y.camera.valid) {
      camera = y.camera;
      camera_pending = true;
    }
    // Its replies, as text, read by the runtime's protocol.
    SensorFrame frame;
    frame.reset_status();
    char buf[2048];
    auto reply = [&](SensorChannel c, const double* v, int n, bool available) {
      if (!(rc.runtime.channels & channel_bit(c))) return;
      const std::size_t len = available ? format_numbers(v, n, digits, buf, sizeof buf) : 0;
      const std::string_view line = available ? std::string_view(buf, len - 1) : std::string_view("not available");
      frame.at(c) = protocol.parse_reply(c, line, frame);
    };
    reply(SensorChannel::kDepth, &depth.z, 1, depth.valid);
    reply(SensorChannel::kAttitude, imu.euler.data(), 3, imu.valid);
    reply(SensorChannel::kRates, imu.w_B.data(), 3, imu.valid);
    double tags[1 + 6 * kMaxTagFixes] = {0.0};
    int n = 1;
    if (camera_pending && (rc.runtime.channels & channel_bit(SensorChannel::kTags))) {
      tags[0] = static_cast<double>(camera.count);
      for (int i = 0; i < camera.count; ++i) {
        const TagFix& f = camera.fixes[static_cast<std::size_t>(i)];
        for (double v : {static_cast<double>(f.tag_id), f.range, f.p_I[0], f.p_I[1], f.p_I[2], f.psi}) tags[n++] = v;
      }
      camera_pending = false;
    }
    reply(SensorChannel::kTags, tags, n, true);
    const RobotActuators a = to_robot(sc.wiring, achieved);
    const double inputs[3] = {a.mass_pct, a.pump_pct, a.servo_deg};
    reply(SensorChannel::kInputs, inputs, 3, true);
    // The runtime's cycle at mission time t.
    const RobotCycleResult& r = cycle.step(t, first ? 0.0 : t - t_prev, frame, true);
    first = false;
    t_prev = t;
    // Its command on the wire, applied as the server applies it.
    const std::size_t len = protocol.format_command(r.actuators, buf, sizeof buf);
    const ServerRequest req = parse_request(std::string_view(buf, len - 1));
    EXPECT_EQ(req.kind, RequestKind::kSetInputs);
    RobotActuators c = req.actuators;
    c.mass_pct = std::clamp(c.mass_pct, 0.0, 100.0);
    c.pump_pct = std::clamp(c.pump_pct, 0.0, 100.0);
    c.servo_deg = std::clamp(c.servo_deg, sc.wiring.servo.min_deg, sc.wiring.servo.max_deg);
    return from_robot(sc.wiring, c);
  };
  const SimulationResult res = run_simulation(plant, s, sc.initial.x, sc.initial.achieved, policy,
                                              [&](double t, const Vector12& x, const Input&, const Input&) {
                                                tr.t.push_back(t);
                                                tr.x.push_back(x);
                                              });
  EXPECT_EQ(res.reason, StopReason::kCompleted) << res.message;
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

// Largest difference of any state element over the run.
double max_state_gap(const Track& a, const Track& b) {
  double gap = 0.0;
  for (std::size_t i = 0; i < std::min(a.t.size(), b.t.size()); ++i)
    gap = std::max(gap, (a.x[i] - b.x[i]).cwiseAbs().maxCoeff());
  return gap;
}

// Flies the two processes, then the same configs in one process, and checks that the plant's
// path is the same to 1e-9 at every logged instant.
void expect_two_processes_reproduce_the_in_process_run(const std::string& name, const SimOptions& so,
                                                       const RunOptions& ro) {
  const TwoProcessRun r = run_two_processes(name, so, ro, kHangGuard);
  ASSERT_EQ(r.run_exit, 0) << read_text(r.dir + "/run.out");
  ASSERT_EQ(r.sim_exit, 0) << read_text(r.dir + "/sim.out");
  const Track robot = plant_track(r.plant_log());
  const Track ref = fly_in_process(r.dir + "/sim.yaml", r.dir + "/run.yaml", ro.duration);
  expect_same_times(robot, ref);
  const double gap = max_state_gap(robot, ref);
  EXPECT_LT(gap, 1e-9);
  const auto eq21 = make_named_reference("eq21");
  const Rms a = rms(robot, *eq21), b = rms(ref, *eq21);
  EXPECT_NEAR(a.e_rho, b.e_rho, 1e-9);
  EXPECT_NEAR(a.e_z, b.e_z, 1e-9);
  std::printf("%s: max state gap %.3g over %zu samples; RMS e_rho %.9f / %.9f m\n", name.c_str(), gap,
              robot.t.size(), a.e_rho, b.e_rho);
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
  // Then the plant flies the in-process path to 1e-9
  expect_two_processes_reproduce_the_in_process_run("e2e_full", so, ro);
}

TEST(EndToEnd, TwoProcessesAtTheRobotsResolutionReproduceTheInProcessRun) {
  // Given the robot's own resolution: 9-digit replies, 0.01 % of stroke, whole servo degrees
  SimOptions so;
  RunOptions ro;
  ro.duration = kDuration;
  expect_two_processes_reproduce_the_in_process_run("e2e_robot", so, ro);
}

TEST(EndToEnd, DelayedAndStalledRepliesOnASteppedClockChangeNothing) {
  // Given replies delayed by 0.2 s (wall clock) from server time 2 s for 1 s, and a server that
  // stops reading for 1 s at server time 4 s: far beyond the 30 ms read window
  SimOptions so;
  so.reply_digits = 17;
  so.faults = "  - {at: 2.0, kind: delay, duration: 1.0, delay: 0.2}\n  - {at: 4.0, kind: stall, duration: 1.0}\n";
  RunOptions ro;
  ro.duration = 10.0;
  ro.pct_decimals = 6;
  ro.servo_decimals = 6;
  // Then the lock-stepped run is slower, but its path is that of the run without faults
  expect_two_processes_reproduce_the_in_process_run("e2e_lockstep", so, ro);
}

TEST(EndToEnd, TheRobotsCommandResolutionChangesTheErrorsLittle) {
  // Given the in-process pipeline at full precision and at the robot's own resolution
  const std::string dir = fresh_dir("resolution");
  SimOptions full_sim, robot_sim;
  full_sim.reply_digits = 17;
  RunOptions full_run, robot_run;
  full_run.duration = robot_run.duration = kDuration;
  full_run.pct_decimals = 6;
  full_run.servo_decimals = 6;
  write_file(dir + "/full_sim.yaml", sim_yaml(full_sim));
  write_file(dir + "/full_run.yaml", run_yaml(full_run));
  write_file(dir + "/robot_sim.yaml", sim_yaml(robot_sim));
  write_file(dir + "/robot_run.yaml", run_yaml(robot_run));
  const Track full = fly_in_process(dir + "/full_sim.yaml", dir + "/full_run.yaml", kDuration);
  const Track robot = fly_in_process(dir + "/robot_sim.yaml", dir + "/robot_run.yaml", kDuration);
  expect_same_times(robot, full);
  const auto eq21 = make_named_reference("eq21");
  const Rms a = rms(robot, *eq21), b = rms(full, *eq21);
  // Then every RMS error is within the stated tolerance of the full-precision run
  EXPECT_NEAR(a.e_z, b.e_z, 0.005);          // [m]
  EXPECT_NEAR(a.e_rho, b.e_rho, 0.02);       // [m]
  EXPECT_NEAR(a.e_theta, b.e_theta, 0.005);  // [rad]
  EXPECT_NEAR(a.xi, b.xi, 0.005);            // [rad]
  std::printf("RMS robot resolution vs full precision: e_z %.5f/%.5f e_rho %.5f/%.5f e_theta %.5f/%.5f xi %.5f/%.5f; "
              "max gap %.4f m\n",
              a.e_z, b.e_z, a.e_rho, b.e_rho, a.e_theta, b.e_theta, a.xi, b.xi, max_position_gap(robot, full));
}

TEST(EndToEnd, TheRuntimesLogHoldsEveryCycle) {
  SimOptions so;
  RunOptions ro;
  ro.duration = 20.0;
  const TwoProcessRun r = run_two_processes("e2e_log", so, ro, kHangGuard);
  ASSERT_EQ(r.run_exit, 0) << read_text(r.dir + "/run.out");
  const CsvTable log = read_csv(r.run_log());
  EXPECT_EQ(log.rows.size(), static_cast<std::size_t>(ro.duration * 10.0 + 1.0));
  EXPECT_EQ(plant_track(r.plant_log()).t.size(), log.rows.size());
}
