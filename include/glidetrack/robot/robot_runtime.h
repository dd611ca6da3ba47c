// SPDX-License-Identifier: BSD-3-Clause
// The robot runtime: the 10 Hz loop of Sec. 5.3 on the robot's computer.
//
// Each cycle, on an absolute deadline grid (loop_timing.h):
//   read sensors (one write of all reads, one read window) -> RobotCycle (estimate, control,
//   failsafe) -> send the actuator command -> log one row -> wait for the next deadline.
//
// Clock (docs/robot.md, "Shared clock"):
//   local   the runtime's own monotonic clock; for the real robot server.
//   server  the simulated server's clock, read with R,clock, at connection. Free-running
//           servers: runtime time = server time, paced in wall-clock time scaled by the
//           server's speed. Stepped servers: the runtime advances the server by one period
//           (S,step) instead of sleeping, so a run goes as fast as both sides compute, and the
//           link is in lock step (robot_link.h): every read waits for its replies, so the run
//           is the same however slowly either side is scheduled.
//
// Failsafe (failsafe.h): latched at the first trigger; from then on the safe input is sent,
// the loop keeps reading and logging, a lost connection is retried (reconnect.attempts
// times, reconnect.interval apart), and the run ends `hold` seconds later. A stop request
// (SIGINT/SIGTERM in the CLI) ends the run at once with the safe input sent and the log
// complete.
//
// The clock is checked: a server clock reply must be plausible (check_server_clock), and mission
// time must advance every cycle, by at most a minute of wall-clock time, within
// max_runtime_cycles() cycles. An implausible clock latches failsafe `clock`; like a stop
// request it ends the run at once with the safe state commanded. So does a failed log write
// (failsafe `log_write`).
//
// Log (docs/robot.md, "Durable logs"): every cycle's row goes to the kernel in one write(2) as
// the cycle ends, before the next step or wait, so a killed runtime loses at most the cycle it
// was in; with fsync_every = N the log is synced to storage every N rows, which bounds what a
// power cut loses. Event lines are written (and, with fsync_every, synced) as they happen.
// Absolute time: the runtime anchors its monotonic clock to the system clock as the run starts
// (util/wall_clock.h); the `t_unix` column is the Unix time of each cycle's start on that anchor.
#pragma once

#include <atomic>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>

#include "glidetrack/io/csv_log.h"
#include "glidetrack/robot/robot_cycle.h"
#include "glidetrack/loop/loop_timing.h"
#include "glidetrack/robot/robot_link.h"
#include "glidetrack/robot/runtime_observer.h"
#include "glidetrack/util/wall_clock.h"

namespace glidetrack {

enum class ClockSource { kLocal, kServer };

struct RuntimeSettings {
  double rate = 10.0;              ///< control rate [Hz], > 0
  double duration = 60.0;          ///< mission length [s], > 0
  ClockSource clock = ClockSource::kLocal;
  int reconnect_attempts = 5;      ///< connection attempts after a loss (and at start), >= 0
  double reconnect_interval = 0.5; ///< between attempts [s], >= 0
  ChannelMask channels = kAllChannels;  ///< channels read every cycle
  ErrorSettings metric_errors;     ///< errors logged (c = pi/9, as the paper reports them)
  /// Stepped server clock only: at most this many mission seconds per wall-clock second, so a
  /// stepped run can be watched live; 0 runs as fast as both sides compute. >= 0.
  double pace = 0.0;
  /// fdatasync the log (and the event file) every this many rows; 0: never. The rows reach the
  /// kernel every cycle either way. In [0, kMaxSyncEvery] (io/csv_log.h).
  long fsync_every = 0;
};

/// Highest control rate [Hz].
inline constexpr double kMaxControlRate = 1000.0;
/// Lowest control rate [Hz]: a period of at most 1000 s (1e-320 Hz would make it infinite).
inline constexpr double kMinControlRate = 1e-3;
/// A server clock is plausible with |t| <= kMaxServerClockTime [s] and a speed (server seconds
/// per wall-clock second) in [kMinClockSpeed, kMaxClockSpeed].
inline constexpr double kMaxServerClockTime = 1e9;
inline constexpr double kMinClockSpeed = 1e-3;
inline constexpr double kMaxClockSpeed = 1e3;
/// Mission time may advance between two cycles by at most this much wall-clock time (times the
/// clock's speed) plus one period [s]: more is a suspended process or a broken clock.
inline constexpr double kMaxClockJumpWall = 60.0;

/// Throws std::invalid_argument on a bad value.
void validate(const RuntimeSettings& s);

/// Empty if the server's clock reply is plausible, else why not.
std::string check_server_clock(const ServerClock& c);

/// Most cycles of a run: one per deadline of the mission and the failsafe hold, plus two.
/// Bounds the log (rows) and the timing statistics before the run starts.
long max_runtime_cycles(const RuntimeSettings& s, double hold);

/// Slack of the failsafe hold's wall-clock bound [s]: one connection attempt's default wait.
inline constexpr double kHoldWallSlack = 1.0;
/// Longest wait for the safe command that ends every run [s, wall].
inline constexpr double kFinalSendWall = 1.0;

/// Longest wall-clock time [s] a failsafe hold of `hold` mission seconds may last (docs/robot.md,
/// "Failsafe"): hold / pace + kHoldWallSlack on a stepped clock paced at pace > 0, hold +
/// kHoldWallSlack on an unpaced stepped clock, hold / speed + kHoldWallSlack on a free clock.
double hold_wall_bound(double hold, bool stepped, double speed, double pace);

struct RuntimeResult {
  bool completed = false;          ///< the mission ran its full duration without a failsafe
  FailsafeReason failsafe = FailsafeReason::kNone;
  double failsafe_time = 0.0;      ///< mission time of the trigger [s]
  std::string message;             ///< why the run ended early, or empty
  long cycles = 0;
  double t_end = 0.0;              ///< mission time of the last cycle [s]
  /// The run's anchor of the monotonic clock to the system clock, read as run() starts: the
  /// origin of the log's t_wall is anchor.monotonic_s, and t_unix = anchor.unix_of(cycle start).
  WallClockAnchor anchor;
  bool stepped = false;            ///< the server's clock was stepped: t is simulated time
  /// Unix time of the first cycle's start, at mission time t = 0 [s]; NaN if no cycle ran.
  double t0_unix = std::numeric_limits<double>::quiet_NaN();
  TimingSummary timing;
  LinkStats link;
};

/// Column names of the runtime log: the tracking-log columns, then the runtime's own
/// (docs/robot.md, "Log").
std::vector<std::string> runtime_log_columns();

struct RuntimeLog;  // the log's columns (robot_runtime.cpp)

class RobotRuntime {
 public:
  /// Keeps references to link and cycle, which must outlive the runtime.
  RobotRuntime(RobotLink& link, RobotCycle& cycle, RuntimeSettings settings);
  ~RobotRuntime();

  /// The log: one row per cycle, written to the file as the cycle ends and synced every
  /// settings.fsync_every rows (LogPolicy, io/csv_log.h).
  void open_log(const std::string& path);
  /// Event lines (connection, failsafe, end) go to this file as they happen, and to stderr if
  /// echo.
  void open_events(const std::string& path, bool echo);
  /// Hands every row of the log and every event to o as well (live telemetry, an MCAP
  /// recording); o must outlive the runtime. Rows go to observers whether or not a log is open.
  /// An observer that throws from row() or event() ends the run as a failed log write.
  void add_observer(RowObserver& o) { observers_.push_back(&o); }

  /// Runs the mission from the launch state x0 and actuator positions u0. `stop` is polled
  /// every cycle and during waits (set it from a signal handler: it is lock-free); its value,
  /// if non-zero, is the signal number reported.
  RuntimeResult run(const State& x0, const Input& u0, const std::atomic<int>& stop);

 private:
  enum class ConnectResult { kOk, kRetry, kFatal };
  void event(double t, const std::string& text);
  bool try_connect(double t, const char* why);
  // Connects and, with the server clock, reads it: kRetry if the connection failed or was
  // closed before the reply, kFatal if the server has no usable clock (clock_error_ says why).
  ConnectResult connect_with_clock(double t, const char* why, ServerClock& clock);
  void write_row(double t_mission, double t_clock, double start_wall, const SensorFrame& frame,
                 const RobotCycleResult& r, bool sent, double late, double compute, bool overrun, long skipped);
  struct Clock;
  // Connects (retrying) and sets the clock; false, with res filled in, if the run cannot start.
  bool start(RuntimeResult& res, Clock& clock);
  // True if mission time t after t_prev is plausible; else latches failsafe `clock`.
  bool check_clock(double t, double t_prev, long cycles, long max_cycles, double max_jump);
  // True if the run ends after the cycle at t_cycle (mission time t as read; res says why).
  bool run_ends(double t_cycle, double t, int sig, double hold, double period, RuntimeResult& res);
  // Commands the safe state, flushes the log and fills in the failsafe and link of res.
  void finish(RuntimeResult& res);
  // Ends every observer; one that fails (a recording) makes the run a failed log write.
  void end_observers(RuntimeResult& res);

  RobotLink& link_;
  RobotCycle& cycle_;
  RuntimeSettings settings_;
  std::unique_ptr<RuntimeLog> layout_;
  std::unique_ptr<CsvLog> log_;
  std::vector<double> row_;
  std::vector<RowObserver*> observers_;
  std::FILE* events_ = nullptr;
  std::string events_path_;
  bool events_failed_ = false;  // a line of the event file could not be written
  bool echo_ = false;
  double wall0_ = 0.0;
  WallClockAnchor anchor_;  // of wall0_
  int attempts_left_ = 0;
  double last_attempt_ = -1e300;
  bool log_failed_ = false;  // a write to the log or the event file failed: failsafe log_write
  std::string log_error_;
  std::string clock_error_;
  const std::atomic<int>* stop_ = nullptr;
  double hold_wall_end_ = 0.0;  // monotonic time at which a failsafe hold ends at the latest
};

}  // namespace glidetrack
