// SPDX-License-Identifier: BSD-3-Clause
// One mission, two drivers of the same loop: an experiment study of one trial (the plant
// simulator and the control cycle in one process) and sim-robot + run-robot on a stepped clock
// (the same plant simulator behind the text protocol, the same control cycle behind the link).
// With the server's sensors sampling at every plant step, as the study's do, with the trial's
// sensor seed, and the protocol at full precision, both send the same command sequence: they
// differ by the round trip of numbers through text and by the server's clock, which adds its
// steps instead of multiplying them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "glidetrack/io/csv_log.h"
#include "glidetrack/references/paper_references.h"
#include "glidetrack/simulation/experiment.h"
#include "robot_configs.h"

using namespace glidetrack;
using namespace glidetrack::test;

namespace {

constexpr double kDuration = 120.0;  // [s]: more than one 75 s depth period of Eq. (21)
constexpr std::uint64_t kStudySeed = 2021;

std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The study's start, P_d(0) of Eq. (21), level, heading along it, as the trial computes it.
std::string launch_yaml() {
  const ReferenceSample r0 = make_named_reference("eq21")->sample(0.0);
  const double psi = std::atan2(r0.P_dot[1], r0.P_dot[0]);
  return "  position: [" + exact(r0.P[0]) + ", " + exact(r0.P[1]) + ", " + exact(r0.P[2]) + "]\n" +
         "  euler: [0.0, 0.0, " + exact(psi) + "]\n  v_body: [0.05, 0.0, 0.0]\n  w_body: [0.0, 0.0, 0.0]\n" +
         "  inputs: {m0: 0.0, rp1: 0.0, delta: 0.0}\n";
}

std::string study_yaml() {
  return "kind: experiment\nname: one trial\n"
         "vehicle: " + source_path("config/vehicles/miniglider.yaml") + "\n" +
         "controller_presets: " + source_path("config/controllers/experiment.yaml") + "\n" +
         "controllers: [proposed]\nduration: " + exact(kDuration) + "\n" +
         "integration: {method: rk4, step: 0.01}\ncontrol_period: 0.1\ninitial_v_body: [0.05, 0.0, 0.0]\n" +
         "tank: " + source_path("config/tanks/paper_tank.yaml") + "\n" +
         "sensors: " + source_path("config/sensors/default.yaml") + "\n" +
         "estimator: " + source_path("config/sensors/estimator_ekf.yaml") + "\n" +
         "current: {type: none}\ntrials: 1\nseed: " + std::to_string(kStudySeed) + "\n" +
         "metrics: {xi_c: 0.3490658503988659}\ntrajectories:\n  eq21: {type: eq21}\n";
}

std::string sim_robot_yaml() {
  return "vehicle: " + source_path("config/vehicles/miniglider.yaml") + "\n" +
         "tank: " + source_path("config/tanks/paper_tank.yaml") + "\n" +
         "sensors: " + source_path("config/sensors/default.yaml") + "\n" +
         "sensor_noise: true\nseed: 1\n"
         "servo: {centre_deg: 0.0, deg_per_rad: 57.29577951308232, min_deg: -115.0, max_deg: 115.0}\n"
         "initial_state:\n" + launch_yaml() +
         "server: {clock: stepped, speed: 1.0, step: 0.01, reply_digits: 17, log_period: 0.1, max_clients: 4, "
         "sampling: every_step}\n";
}

std::string run_robot_yaml() {
  std::string s = run_yaml([] {
    RunOptions o;
    o.duration = kDuration;
    o.pct_decimals = 6;
    o.servo_decimals = 6;
    return o;
  }());
  // The study's estimator and start.
  const std::string paper = source_path("config/sensors/estimator.yaml");
  s.replace(s.find(paper), paper.size(), source_path("config/sensors/estimator_ekf.yaml"));
  const std::size_t a = s.find("launch:\n") + 8, b = s.find("robot:\n");
  s.replace(a, b - a, launch_yaml());
  return s;
}

struct Commands {
  std::vector<double> t;
  std::vector<Input> u;
};

Commands commands(const std::string& log_path) {
  const CsvTable log = read_csv(log_path, {"t", "m0_cmd", "rp1_cmd", "delta_cmd"});
  Commands c;
  for (const auto& row : log.rows) {
    c.t.push_back(row[static_cast<std::size_t>(log.column("t"))]);
    c.u.push_back({row[static_cast<std::size_t>(log.column("m0_cmd"))], row[static_cast<std::size_t>(log.column("rp1_cmd"))],
                   row[static_cast<std::size_t>(log.column("delta_cmd"))]});
  }
  return c;
}

}  // namespace

TEST(StudyAndRobot, OneTrialAndASteppedRobotRunSendTheSameCommands) {
  // Given one mission -- Eq. (21), the proposed controller at 10 Hz on the model EKF, noisy
  // sensors, the Table 1 plant in still water -- as an experiment study of one trial
  const std::string dir = fresh_dir("study_and_robot");
  write_file(dir + "/study.yaml", study_yaml());
  Child study({"study", dir + "/study.yaml", "--out", dir + "/study", "--no-plots", "--quiet"}, dir + "/study.out");
  ASSERT_EQ(study.wait(600.0 * time_scale()), 0) << read_text(dir + "/study.out");
  // and as sim-robot (sensors at every plant step, with the trial's sensor seed, 17-digit
  // replies) and run-robot (6-decimal commands) on a stepped clock
  write_file(dir + "/sim.yaml", sim_robot_yaml());
  write_file(dir + "/run.yaml", run_robot_yaml());
  const std::string seed = std::to_string(trial_seed(kStudySeed, 0, 0));
  Child sim({"sim-robot", dir + "/sim.yaml", "--port", "0", "--port-file", dir + "/port", "--out", dir + "/sim",
             "--seed", seed, "--lifetime", std::to_string(900.0 * time_scale()), "--quiet"},
            dir + "/sim.out");
  ASSERT_TRUE(sim.started());
  const int port = wait_for_port_file(dir + "/port", 30.0 * time_scale());
  ASSERT_GT(port, 0) << read_text(dir + "/sim.out");
  Child run({"run-robot", dir + "/run.yaml", "--port", std::to_string(port), "--out", dir + "/run", "--quiet"},
            dir + "/run.out");
  const int run_exit = run.wait(600.0 * time_scale());
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(30.0 * time_scale()), 0) << read_text(dir + "/sim.out");
  ASSERT_EQ(run_exit, 0) << read_text(dir + "/run.out");

  // Then both send the same command at every one of the 1201 cycles, to round-off
  const Commands a = commands(dir + "/study/eq21/proposed/trial_0/log.csv");
  const Commands b = commands(dir + "/run/log.csv");
  ASSERT_EQ(a.t.size(), 1201u);
  ASSERT_EQ(b.t.size(), a.t.size());
  const ActuatorLimits lim = ActuatorLimits::paper();
  double gap_m0 = 0.0, gap_rp1 = 0.0, gap_delta = 0.0, travel_delta = 0.0;
  for (std::size_t k = 0; k < a.t.size(); ++k) {
    ASSERT_NEAR(a.t[k], b.t[k], 1e-9) << k;
    gap_m0 = std::max(gap_m0, std::abs(a.u[k].m0 - b.u[k].m0) / (lim.m0.max - lim.m0.min));
    gap_rp1 = std::max(gap_rp1, std::abs(a.u[k].rp1 - b.u[k].rp1) / (lim.rp1.max - lim.rp1.min));
    gap_delta = std::max(gap_delta, std::abs(a.u[k].delta - b.u[k].delta) / (lim.delta.max - lim.delta.min));
    if (k > 0) travel_delta += std::abs(a.u[k].delta - a.u[k - 1].delta);
  }
  std::printf("largest command gap over %zu cycles, in shares of each range: m0 %.3g, rp1 %.3g, delta %.3g\n",
              a.t.size(), gap_m0, gap_rp1, gap_delta);
  EXPECT_LT(gap_m0, 1e-6);
  EXPECT_LT(gap_rp1, 1e-6);
  EXPECT_LT(gap_delta, 1e-6);
  // And the mission is not a trivial one: the commands move
  EXPECT_GT(travel_delta, 0.1);
}
