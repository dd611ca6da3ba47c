// SPDX-License-Identifier: BSD-3-Clause
// The config files of run-robot and sim-robot (robot_config.h): the shipped files load, and bad
// keys are rejected with file, line and key.
#include <gtest/gtest.h>

#include "glidetrack/robot/robot_config.h"
#include "robot_configs.h"

using namespace glidetrack;
using namespace glidetrack::test;

TEST(RobotConfig, ShippedRuntimeConfigLoads) {
  const RunRobotConfig c = load_run_robot_config(source_path("config/robot/run_eq21.yaml"));
  EXPECT_EQ(c.controller.name, "proposed");
  EXPECT_EQ(c.runtime.rate, 10.0);
  EXPECT_EQ(c.runtime.clock, ClockSource::kServer);
  EXPECT_EQ(c.link.port, 5005);
  EXPECT_EQ(c.protocol.servo_decimals, 0);
  EXPECT_EQ(c.failsafe.sensor_timeout, 0.5);
  EXPECT_EQ(c.failsafe.tank.length, 4.6);
  EXPECT_EQ(c.wiring.map.m0_c, 0.446);
  EXPECT_EQ(c.launch.x[kX], -1.0);
  // The reference at t = 0 is the start of Eq. (21)
  EXPECT_NEAR(c.reference->sample(0.0).P[2], 0.15, 1e-12);
}

TEST(RobotConfig, ShippedServerConfigsLoad) {
  const SimRobotConfig a = load_sim_robot_config(source_path("config/robot/sim_tank.yaml"));
  EXPECT_TRUE(a.server.stepped);
  EXPECT_TRUE(a.sensor_noise);
  const SimRobotConfig b = load_sim_robot_config(source_path("config/robot/sim_realtime.yaml"));
  EXPECT_FALSE(b.server.stepped);
  EXPECT_EQ(b.server.speed, 1.0);
}

TEST(RobotConfig, FaultScheduleIsRead) {
  SimOptions so;
  so.faults = "  - {at: 1.0, kind: dropout, duration: 2.0}\n  - {at: 4.0, kind: delay, duration: 1.0, delay: 0.3}\n";
  const SimRobotConfig c = read_sim_robot_config(ConfigNode::parse(sim_yaml(so), "sim.yaml"));
  ASSERT_EQ(c.server.faults.size(), 2u);
  EXPECT_EQ(c.server.faults[0].kind, FaultKind::kDropout);
  EXPECT_EQ(c.server.faults[1].kind, FaultKind::kDelay);
  EXPECT_EQ(c.server.faults[1].value, 0.3);
}

TEST(RobotConfig, BadValuesAreRejectedWithTheirKey) {
  auto error_of = [](const std::string& text) -> std::string {
    try {
      read_run_robot_config(ConfigNode::parse(text, "run.yaml"));
    } catch (const ConfigError& e) {
      return e.key_path();
    }
    return "";
  };
  RunOptions ro;
  const std::string good = run_yaml(ro);
  EXPECT_EQ(error_of(good), "");
  EXPECT_EQ(error_of(good + "bogus: 1\n"), "bogus");
  RunOptions slow = ro;
  slow.io_timeout = 0.2;  // longer than the 0.1 s period
  EXPECT_EQ(error_of(run_yaml(slow)), "robot.io_timeout");
  std::string bad_clock = good;
  bad_clock.replace(bad_clock.find("clock: server"), 13, "clock: gps");
  EXPECT_EQ(error_of(bad_clock), "robot.clock");
  SimOptions so;
  so.faults = "  - {at: 1.0, kind: meteor, duration: 2.0}\n";
  try {
    read_sim_robot_config(ConfigNode::parse(sim_yaml(so), "sim.yaml"));
    ADD_FAILURE() << "unknown fault accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "faults[0].kind");
  }
}

TEST(RobotConfig, TheLogSyncIntervalIsOptionalAndRangeChecked) {
  // Given a runtime config without a log key, then the log is not synced (its rows still reach
  // the kernel every cycle); with log.fsync_every it is synced every that many rows.
  RunOptions ro;
  const std::string good = run_yaml(ro);
  EXPECT_EQ(read_run_robot_config(ConfigNode::parse(good, "run.yaml")).runtime.fsync_every, 0);
  EXPECT_EQ(read_run_robot_config(ConfigNode::parse(good + "log: {fsync_every: 10}\n", "run.yaml")).runtime.fsync_every,
            10);
  // And a value out of [0, 10^6], a fraction or an unknown key is an error at its key
  for (const char* bad : {"log: {fsync_every: -1}\n", "log: {fsync_every: 4294967297}\n", "log: {fsync_every: 2.5}\n"}) {
    try {
      read_run_robot_config(ConfigNode::parse(good + bad, "run.yaml"));
      ADD_FAILURE() << bad << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key_path(), "log.fsync_every") << bad;
    }
  }
  try {
    read_run_robot_config(ConfigNode::parse(good + "log: {fsync: 1}\n", "run.yaml"));
    ADD_FAILURE() << "unknown key accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "log.fsync");
  }
}
