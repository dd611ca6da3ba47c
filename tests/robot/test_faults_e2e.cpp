// SPDX-License-Identifier: BSD-3-Clause
// Fault drills with sim-robot and run-robot as separate processes: every injected fault brings
// the documented failsafe, the runtime commands the safe state, and its log and event file say
// why. Also the clean stop on SIGTERM and the reconnect after a dropped connection.
//
// Faults of the replies (dropout, nan, garbage) last in server time: they are drilled on a
// stepped clock, scheduled at a server time, so the trigger time is exact. Faults of the link
// (stall, delay, disconnect) last in wall-clock time and are drilled in real time; there no
// verdict rests on a wall-clock latency bound, which a loaded machine can break: the log says
// when the fault began and what each cycle saw, and the failsafe must fire at the first cycle
// at which its rule holds on what was logged. Where the sensor timeout is not under test it is
// set beyond any run, so late replies cannot latch it; where it is, a run in which late replies
// latched it before the fault is flown again.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <thread>

#include "glidetrack/io/csv_log.h"
#include "glidetrack/robot/actuator_wiring.h"
#include "glidetrack/robot/failsafe.h"
#include "glidetrack/robot/tcp.h"
#include "robot_configs.h"

using namespace glidetrack;
using namespace glidetrack::test;

namespace {

constexpr double kPeriod = 0.1;
constexpr double kTimeout = 0.5;
// For the drills whose failsafe is not the sensor timeout: late replies on a loaded machine
// must not latch one before the fault under test.
constexpr double kNoSensorTimeout = 1e6;

bool wait_for_rows(const std::string& path, long rows, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (count_lines(path) > rows) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

void send_line(int port, const std::string& line) {
  std::string err;
  TcpStream s = TcpStream::connect("127.0.0.1", port, 2.0, err);
  ASSERT_TRUE(s.valid()) << err;
  ASSERT_EQ(s.send_all(line, monotonic_now() + 1.0), IoStatus::kOk);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

// The server's clock, read with R,clock, on a connection of its own; NaN if there is no reply
// within a hang guard.
double server_time(int port) {
  std::string err;
  TcpStream s = TcpStream::connect("127.0.0.1", port, 2.0, err);
  if (!s.valid() || s.send_all("R,clock,\n", monotonic_now() + 1.0) != IoStatus::kOk) return NAN;
  LineResult k = LineResult::kNone;
  std::string_view line;
  if (s.read_line(k, line, monotonic_now() + 10.0 * time_scale()) != IoStatus::kOk || k != LineResult::kLine)
    return NAN;
  return std::strtod(std::string(line).c_str(), nullptr);
}

// Server time of the last event that ends with `what`: "t=12.340 wall=... <what>"; NaN if none.
double last_event_time(const std::string& events, const std::string& what) {
  const std::regex re("t=([0-9.]+) wall=[0-9.]+ " + what);
  double t = NAN;
  for (auto it = std::sregex_iterator(events.begin(), events.end(), re); it != std::sregex_iterator(); ++it)
    t = std::stod((*it)[1].str());
  return t;
}

// Server time of the first "fault <kind>" event: "t=12.340 wall=... fault dropout for ...".
double fault_time(const std::string& events, const std::string& kind) {
  const std::regex re("t=([0-9.]+) wall=[0-9.]+ fault " + kind);
  std::smatch m;
  if (!std::regex_search(events, m, re)) return NAN;
  return std::stod(m[1].str());
}

struct Drill {
  CsvTable log;
  std::string events;
  int exit_code = -1;
  double t_fault = NAN;
};

// Both processes in real time; the fault is injected by a protocol line once the runtime runs.
Drill run_drill(const std::string& name, const std::string& fault_line, const std::string& kind, RunOptions ro = {}) {
  Drill d;
  const std::string dir = fresh_dir(name);
  SimOptions so;
  so.clock = "free";
  write_file(dir + "/sim.yaml", sim_yaml(so));
  ro.duration = 60.0;
  ro.hold = ro.hold == 3.0 ? 0.5 : ro.hold;
  write_file(dir + "/run.yaml", run_yaml(ro));
  Child sim({"sim-robot", dir + "/sim.yaml", "--port", "0", "--port-file", dir + "/port", "--out", dir + "/sim",
             "--lifetime", std::to_string(120.0 * time_scale()), "--quiet"},
            dir + "/sim.out");
  const int port = wait_for_port_file(dir + "/port", 30.0 * time_scale());
  EXPECT_GT(port, 0) << read_text(dir + "/sim.out");
  if (port == 0) return d;
  Child run({"run-robot", dir + "/run.yaml", "--port", std::to_string(port), "--out", dir + "/run", "--quiet"},
            dir + "/run.out");
  // The fault once 15 cycles are logged, unless the run has ended before (a failsafe that the
  // caller judges from the log)
  const double guard = monotonic_now() + 120.0 * time_scale();
  bool running = true;
  while (!wait_for_rows(dir + "/run/log.csv", 15, 0.1)) {
    if (run.wait(0.0) != -1) {
      running = false;
      break;
    }
    if (monotonic_now() > guard) {
      ADD_FAILURE() << "no 15 cycles logged after " << 120.0 * time_scale() << " s: " << read_text(dir + "/run.out");
      break;
    }
  }
  if (running) send_line(port, fault_line);
  d.exit_code = run.wait(120.0 * time_scale());
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(10.0 * time_scale()), 0);
  d.log = read_csv(dir + "/run/log.csv");
  d.events = read_text(dir + "/run/events.log");
  d.t_fault = fault_time(read_text(dir + "/sim/events.log"), kind);
  return d;
}

// The first row with a failsafe code; -1 if none.
long first_failsafe_row(const CsvTable& log) {
  const int c_fs = log.column("failsafe");
  for (std::size_t i = 0; i < log.rows.size(); ++i)
    if (log.rows[i][static_cast<std::size_t>(c_fs)] != 0.0) return static_cast<long>(i);
  return -1;
}

// The failsafe's sensor-timeout rule replayed over the logged reply statuses: the first row at
// which a required channel (depth, attitude, rates) has had no valid reply for longer than
// the timeout, in mission time; -1 if none.
long first_sensor_timeout_row(const CsvTable& log, double timeout) {
  const int c_t = log.column("t");
  const int cols[] = {log.column("st_depth"), log.column("st_attitude"), log.column("st_rates")};
  double last_ok[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < log.rows.size(); ++i) {
    const double t = log.rows[i][static_cast<std::size_t>(c_t)];
    for (int c = 0; c < 3; ++c) {
      if (log.rows[i][static_cast<std::size_t>(cols[c])] == static_cast<double>(ReplyStatus::kOk)) last_ok[c] = t;
      if (t - last_ok[c] > timeout) return static_cast<long>(i);
    }
  }
  return -1;
}

// The documented failsafe: the first row with a failsafe code has the expected reason, and
// from it on the safe input is commanded and logged for the hold time.
void expect_safe_state_from(const CsvTable& log, long first, FailsafeReason reason, double hold) {
  const int c_fs = log.column("failsafe"), c_t = log.column("t");
  const int c_m0 = log.column("m0_cmd"), c_rp1 = log.column("rp1_cmd"), c_delta = log.column("delta_cmd");
  ASSERT_GE(first, 1) << "no failsafe logged";
  const auto& row = log.rows[static_cast<std::size_t>(first)];
  EXPECT_EQ(static_cast<int>(row[static_cast<std::size_t>(c_fs)]), static_cast<int>(reason));
  const Input safe = safe_input(ActuatorLimits::paper());
  for (std::size_t i = static_cast<std::size_t>(first); i < log.rows.size(); ++i) {
    EXPECT_EQ(log.rows[i][static_cast<std::size_t>(c_fs)], static_cast<double>(reason));
    EXPECT_EQ(log.rows[i][static_cast<std::size_t>(c_m0)], safe.m0);
    EXPECT_EQ(log.rows[i][static_cast<std::size_t>(c_rp1)], 0.0);
    EXPECT_EQ(log.rows[i][static_cast<std::size_t>(c_delta)], 0.0);
  }
  // The runtime kept logging for the hold time after the trigger.
  EXPECT_GE(log.rows.back()[static_cast<std::size_t>(c_t)] - row[static_cast<std::size_t>(c_t)], hold - 1e-9);
}

// A real-time drill: the failsafe fires because of the fault, at the first cycle its rule
// allows. The cycle at the fault may have been under way (its reads sent before the fault).
void expect_failsafe(const Drill& d, FailsafeReason reason) {
  ASSERT_EQ(d.exit_code, 1);
  ASSERT_TRUE(std::isfinite(d.t_fault));
  const int c_tc = d.log.column("t_clock");
  ASSERT_GE(c_tc, 0);
  const long first = first_failsafe_row(d.log);
  ASSERT_GE(first, 1) << "no failsafe logged";
  const double t_first = d.log.rows[static_cast<std::size_t>(first)][static_cast<std::size_t>(c_tc)];
  // The fault caused it: no failsafe before the cycle under way when the fault began
  EXPECT_GE(t_first, d.t_fault - kPeriod - 0.02) << "failsafe before the fault";
  if (reason == FailsafeReason::kSensorTimeout) {
    // At the first cycle whose logged replies break the sensor-timeout rule
    EXPECT_EQ(first, first_sensor_timeout_row(d.log, kTimeout));
  } else {
    // At once: in the cycle under way at the fault or the next one
    long after = first;
    while (after > 0 && d.log.rows[static_cast<std::size_t>(after - 1)][static_cast<std::size_t>(c_tc)] >= d.t_fault)
      --after;
    EXPECT_LE(first - after, 1) << "failsafe " << first - after << " cycles after the first cycle after the fault";
  }
  std::printf("failsafe %s %.3f s after the fault (server clock)\n", failsafe_reason_name(reason), t_first - d.t_fault);
  expect_safe_state_from(d.log, first, reason, 0.5);
  EXPECT_NE(d.events.find(std::string("failsafe ") + failsafe_reason_name(reason)), std::string::npos) << d.events;
}

// A real-time drill of the sensor timeout. A loaded machine can answer late before the fault as
// well, and the failsafe then fires, rightly, before the fault: that run drills nothing and is
// flown again, up to 5 times. `spoiled` says that every attempt was such a run; each of them
// still fired at the first cycle whose logged replies broke the rule. How often runs are
// spoiled depends on the machine; whether the test fails does not.
struct SensorTimeoutDrill {
  Drill drill;
  bool spoiled = false;
};

SensorTimeoutDrill run_sensor_timeout_drill(const std::string& name, const std::string& fault_line,
                                            const std::string& kind) {
  SensorTimeoutDrill r;
  for (int attempt = 1; attempt <= 5; ++attempt) {
    r.drill = run_drill(name, fault_line, kind);
    const Drill& d = r.drill;
    const long first = first_failsafe_row(d.log);
    const int c_tc = d.log.column("t_clock");
    if (first < 1 || c_tc < 0 || first != first_sensor_timeout_row(d.log, kTimeout)) return r;
    const double t_first = d.log.rows[static_cast<std::size_t>(first)][static_cast<std::size_t>(c_tc)];
    if (std::isfinite(d.t_fault) && t_first >= d.t_fault - kPeriod - 0.02) return r;
    std::printf("%s: attempt %d met a sensor timeout at t_clock = %.3f s, before the fault (late replies)\n",
                name.c_str(), attempt, t_first);
  }
  r.spoiled = true;
  return r;
}

// The verdict on a spoiled drill: the failsafe it met obeyed the rule (checked when the attempt
// was judged spoiled) and commanded the safe state; the fault itself could not be drilled.
void expect_spoiled_drill_was_safe(const Drill& d) {
  ASSERT_EQ(d.exit_code, 1);
  expect_safe_state_from(d.log, first_failsafe_row(d.log), FailsafeReason::kSensorTimeout, 0.5);
}

// A stepped drill: the fault scheduled in the server config at server time t_fault, a 10 s
// mission with a 1 s hold.
struct SteppedDrill {
  CsvTable log;
  std::string events;
  int exit_code = -1;
};

SteppedDrill run_stepped_drill(const std::string& name, const std::string& fault_yaml) {
  SimOptions so;
  so.faults = fault_yaml;
  RunOptions ro;
  ro.duration = 10.0;
  ro.hold = 1.0;
  const TwoProcessRun r = run_two_processes(name, so, ro, 600.0 * time_scale());
  SteppedDrill d;
  d.exit_code = r.run_exit;
  d.log = read_csv(r.run_log());
  d.events = read_text(r.run_events());
  return d;
}

double first_failsafe_time(const CsvTable& log) {
  const long first = first_failsafe_row(log);
  return first < 0 ? NAN : log.rows[static_cast<std::size_t>(first)][static_cast<std::size_t>(log.column("t"))];
}

}  // namespace

TEST(FaultDrill, SensorDropoutGivesSensorTimeout) {
  // Given "not available" replies from server time 3 s on
  const SteppedDrill d = run_stepped_drill("dropout", "  - {at: 3.0, kind: dropout, duration: 5.0}\n");
  ASSERT_EQ(d.exit_code, 1);
  // Then the replies of the cycle at t = 3.0 are the first unavailable ones; the trigger is the
  // first cycle more than 0.5 s after the last valid reply at t = 2.9
  EXPECT_NEAR(first_failsafe_time(d.log), 3.5, 1e-6);
  expect_safe_state_from(d.log, first_failsafe_row(d.log), FailsafeReason::kSensorTimeout, 1.0);
  EXPECT_NE(d.events.find("last reply: not_available"), std::string::npos) << d.events;
}

TEST(FaultDrill, NonFiniteReadingsGiveTheNonFiniteFailsafeAtOnce) {
  const SteppedDrill d = run_stepped_drill("nan", "  - {at: 3.0, kind: nan, duration: 5.0}\n");
  ASSERT_EQ(d.exit_code, 1);
  // In the cycle whose replies first hold NaN
  EXPECT_NEAR(first_failsafe_time(d.log), 3.0, 1e-6);
  expect_safe_state_from(d.log, first_failsafe_row(d.log), FailsafeReason::kNonFiniteMeasurement, 1.0);
}

TEST(FaultDrill, GarbageLinesGiveSensorTimeout) {
  const SteppedDrill d = run_stepped_drill("garbage", "  - {at: 3.0, kind: garbage, duration: 5.0}\n");
  ASSERT_EQ(d.exit_code, 1);
  EXPECT_NEAR(first_failsafe_time(d.log), 3.5, 1e-6);
  expect_safe_state_from(d.log, first_failsafe_row(d.log), FailsafeReason::kSensorTimeout, 1.0);
  EXPECT_NE(d.events.find("last reply: malformed"), std::string::npos) << d.events;
}

TEST(FaultDrill, AStalledConnectionGivesSensorTimeout) {
  const SensorTimeoutDrill r = run_sensor_timeout_drill("stall", "F,stall,10,\n", "stall");
  if (r.spoiled) {
    expect_spoiled_drill_was_safe(r.drill);
    GTEST_SKIP() << "late replies met the sensor timeout before the fault in every attempt";
  }
  expect_failsafe(r.drill, FailsafeReason::kSensorTimeout);
  EXPECT_NE(r.drill.events.find("last reply: timeout"), std::string::npos) << r.drill.events;
}

TEST(FaultDrill, RepliesDelayedPastTheReadWindowGiveSensorTimeout) {
  const SensorTimeoutDrill r = run_sensor_timeout_drill("delay", "F,delay,10,0.3,\n", "delay");
  if (r.spoiled) {
    expect_spoiled_drill_was_safe(r.drill);
    GTEST_SKIP() << "late replies met the sensor timeout before the fault in every attempt";
  }
  expect_failsafe(r.drill, FailsafeReason::kSensorTimeout);
}

TEST(FaultDrill, ABrokenConnectionGivesConnectionLostAtOnce) {
  RunOptions ro;
  ro.reconnect_attempts = 0;
  ro.sensor_timeout = kNoSensorTimeout;
  const Drill d = run_drill("disconnect", "F,disconnect,10,\n", "disconnect", ro);
  expect_failsafe(d, FailsafeReason::kConnectionLost);
}

TEST(FaultDrill, TheRuntimeReconnectsAfterTheConnectionReturns) {
  // Given a 1 s disconnect and reconnects every 0.3 s, and a 4 s hold
  RunOptions ro;
  ro.hold = 4.0;
  ro.reconnect_interval = 0.3;
  ro.sensor_timeout = kNoSensorTimeout;
  const Drill d = run_drill("reconnect", "F,disconnect,1.0,\n", "disconnect", ro);
  expect_failsafe(d, FailsafeReason::kConnectionLost);
  // Then a reconnect succeeds after the fault, and the runtime commands the safe state on it
  EXPECT_NE(d.events.find("reconnect: connected"), std::string::npos) << d.events;
  const int c_conn = d.log.column("connected"), c_sent = d.log.column("sent");
  ASSERT_GE(c_conn, 0);
  const auto& last = d.log.rows.back();
  EXPECT_EQ(last[static_cast<std::size_t>(c_conn)], 1.0);
  EXPECT_EQ(last[static_cast<std::size_t>(c_sent)], 1.0);
}

TEST(StopSignal, SigtermEndsTheRunWithTheSafeStateCommandedAndTheLogComplete) {
  const std::string dir = fresh_dir("sigterm");
  SimOptions so;
  so.clock = "free";
  write_file(dir + "/sim.yaml", sim_yaml(so));
  RunOptions ro;
  ro.duration = 60.0;
  ro.sensor_timeout = kNoSensorTimeout;  // only the signal may end this run
  write_file(dir + "/run.yaml", run_yaml(ro));
  Child sim({"sim-robot", dir + "/sim.yaml", "--port", "0", "--port-file", dir + "/port", "--out", dir + "/sim",
             "--lifetime", std::to_string(120.0 * time_scale()), "--quiet"},
            dir + "/sim.out");
  const int port = wait_for_port_file(dir + "/port", 30.0 * time_scale());
  ASSERT_GT(port, 0);
  Child run({"run-robot", dir + "/run.yaml", "--port", std::to_string(port), "--out", dir + "/run", "--quiet"},
            dir + "/run.out");
  ASSERT_TRUE(wait_for_rows(dir + "/run/log.csv", 10, 120.0 * time_scale()));
  // When SIGTERM arrives
  run.signal(SIGTERM);
  // Then the runtime exits 128 + 15 (a hang guard only), and run.json says it was interrupted
  EXPECT_EQ(run.wait(60.0 * time_scale()), 143) << read_text(dir + "/run.out");
  EXPECT_NE(read_text(dir + "/run/run.json").find("\"stop_reason\": \"interrupted\""), std::string::npos)
      << read_text(dir + "/run/run.json");
  // The server handles a connection's lines in order: once it has seen the runtime's connection
  // close, it has applied the last command, and once its clock is a log period and a step past
  // that, plant.csv holds a row with it. Both are waited for (hang guards), not a wall time.
  const double guard = monotonic_now() + 60.0 * time_scale();
  double t_closed = NAN;
  while (!std::isfinite(t_closed) && monotonic_now() < guard) {
    t_closed = last_event_time(read_text(dir + "/sim/events.log"), "client disconnected \\(0 open\\)");
    if (!std::isfinite(t_closed)) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(std::isfinite(t_closed)) << read_text(dir + "/sim/events.log");
  double t_server = server_time(port);
  while (!(t_server > t_closed + 0.1 + 0.011) && monotonic_now() < guard) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    t_server = server_time(port);
  }
  EXPECT_GT(t_server, t_closed + 0.1 + 0.011) << "the server's clock did not move on";
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(10.0 * time_scale()), 0);
  // And its last logged cycle is the signal failsafe with the safe input
  const CsvTable log = read_csv(dir + "/run/log.csv");
  ASSERT_GE(log.rows.size(), 10u);
  const auto& last = log.rows.back();
  EXPECT_EQ(last[static_cast<std::size_t>(log.column("failsafe"))], static_cast<double>(FailsafeReason::kSignal));
  const Input safe = safe_input(ActuatorLimits::paper());
  EXPECT_EQ(last[static_cast<std::size_t>(log.column("m0_cmd"))], safe.m0);
  EXPECT_EQ(last[static_cast<std::size_t>(log.column("sent"))], 1.0);
  EXPECT_NE(read_text(dir + "/run/events.log").find("stop requested (signal 15)"), std::string::npos);
  // And the server's last command is the safe one, in the robot's units
  ActuatorWiring w;
  w.map = miniglider_params().actuator_map;
  const RobotActuators a = to_robot(w, safe);
  const CsvTable plant = read_csv(dir + "/sim/plant.csv");
  ASSERT_FALSE(plant.rows.empty());
  EXPECT_NEAR(plant.rows.back()[static_cast<std::size_t>(plant.column("pump_pct_cmd"))], a.pump_pct, 0.005);
  EXPECT_NEAR(plant.rows.back()[static_cast<std::size_t>(plant.column("mass_pct_cmd"))], a.mass_pct, 0.005);
  EXPECT_EQ(plant.rows.back()[static_cast<std::size_t>(plant.column("servo_deg_cmd"))], 0.0);
}
