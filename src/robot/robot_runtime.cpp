// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/robot/robot_runtime.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <stdexcept>

#include "glidetrack/loop/log_layout.h"
#include "glidetrack/util/format.h"

namespace glidetrack {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

namespace runtime_log {

// The replies of a cycle (meas_*: NaN where the channel's reply was not valid; meas_tags is the
// number of fixes, the first fix's pose after it) and each channel's reply status (st_*).
struct ReplyColumns {
  std::size_t depth = 0, tags = 0;
  std::array<std::size_t, 3> rpy{}, w_B{};
  std::array<std::size_t, 4> tag{};
  std::array<std::size_t, kNumSensorChannels> status{};
  static ReplyColumns add(LogLayout& l) {
    ReplyColumns c;
    c.depth = l.add("meas_depth");
    c.rpy = {l.add("meas_phi"), l.add("meas_theta"), l.add("meas_psi")};
    c.w_B = {l.add("meas_w1"), l.add("meas_w2"), l.add("meas_w3")};
    c.tags = l.add("meas_tags");
    c.tag = {l.add("meas_tag_x"), l.add("meas_tag_y"), l.add("meas_tag_z"), l.add("meas_tag_psi")};
    for (int i = 0; i < kNumSensorChannels; ++i)
      c.status[static_cast<std::size_t>(i)] = l.add(std::string("st_") + channel_name(static_cast<SensorChannel>(i)));
    return c;
  }
  void fill(double* row, const SensorFrame& f) const {
    auto meas = [&](SensorChannel c, double v) { return f.ok(c) ? v : kNaN; };
    row[depth] = meas(SensorChannel::kDepth, f.depth);
    for (std::size_t i = 0; i < 3; ++i) row[rpy[i]] = meas(SensorChannel::kAttitude, f.rpy[static_cast<Eigen::Index>(i)]);
    for (std::size_t i = 0; i < 3; ++i) row[w_B[i]] = meas(SensorChannel::kRates, f.w_B[static_cast<Eigen::Index>(i)]);
    const bool tag_seen = f.ok(SensorChannel::kTags) && f.n_tags > 0;
    row[tags] = f.ok(SensorChannel::kTags) ? static_cast<double>(f.n_tags) : kNaN;
    for (std::size_t i = 0; i < 3; ++i) row[tag[i]] = tag_seen ? f.tags[0].p_I[static_cast<Eigen::Index>(i)] : kNaN;
    row[tag[3]] = tag_seen ? f.tags[0].psi : kNaN;
    for (std::size_t i = 0; i < status.size(); ++i) row[status[i]] = static_cast<double>(f.status[i]);
  }
};

// The command in the robot's units.
struct RobotActuatorColumns {
  std::size_t mass = 0, pump = 0, servo = 0;
  static RobotActuatorColumns add(LogLayout& l, const std::string& suffix) {
    return {l.add("mass_pct" + suffix), l.add("pump_pct" + suffix), l.add("servo_deg" + suffix)};
  }
  void fill(double* row, const RobotActuators& a) const {
    row[mass] = a.mass_pct;
    row[pump] = a.pump_pct;
    row[servo] = a.servo_deg;
  }
};

}  // namespace runtime_log

// The runtime's log (docs/robot.md, "Log"): the tracking columns, of the estimate, then the
// clocks, the replies, the controller's own output (NaN where it did not run), the command in
// the robot's units, the link and failsafe, the filter's standard deviations and mode, and the
// cycle's timing.
struct RuntimeLog {
  using ReplyColumns = runtime_log::ReplyColumns;
  using RobotActuatorColumns = runtime_log::RobotActuatorColumns;
  LogLayout layout;
  BaseColumns base = BaseColumns::add(layout);
  TrackingColumns tracking = TrackingColumns::add(layout);
  std::size_t t_clock = layout.add("t_clock"), t_wall = layout.add("t_wall"), t_unix = layout.add("t_unix");
  ReplyColumns replies = ReplyColumns::add(layout);
  InputColumns controller = InputColumns::add(layout, "ctrl_", "");
  RobotActuatorColumns actuators = RobotActuatorColumns::add(layout, "");
  std::size_t sent = layout.add("sent"), failsafe = layout.add("failsafe"), connected = layout.add("connected"),
              owed = layout.add("owed");
  std::array<std::size_t, 4> sigma = {layout.add("sigma_x"), layout.add("sigma_y"), layout.add("sigma_z"),
                                      layout.add("sigma_psi")};
  std::size_t dead_reckoning = layout.add("dead_reckoning");
  std::size_t late = layout.add("late"), compute = layout.add("compute"), overrun = layout.add("overrun"),
              skipped = layout.add("skipped");
};

void validate(const RuntimeSettings& s) {
  if (!(std::isfinite(s.rate) && s.rate >= kMinControlRate && s.rate <= kMaxControlRate))
    throw std::invalid_argument("runtime: rate must be in [0.001, 1000] Hz");
  if (!(std::isfinite(s.duration) && s.duration > 0.0)) throw std::invalid_argument("runtime: duration must be > 0");
  if (s.reconnect_attempts < 0) throw std::invalid_argument("runtime: reconnect attempts must be >= 0");
  if (!(std::isfinite(s.pace) && s.pace >= 0.0)) throw std::invalid_argument("runtime: pace must be >= 0");
  if (!(std::isfinite(s.reconnect_interval) && s.reconnect_interval >= 0.0))
    throw std::invalid_argument("runtime: reconnect interval must be >= 0");
  if (s.fsync_every < 0 || s.fsync_every > kMaxSyncEvery)
    throw std::invalid_argument("runtime: fsync_every must be in [0, " + std::to_string(kMaxSyncEvery) + "]");
}

std::vector<std::string> runtime_log_columns() { return RuntimeLog().layout.names(); }

RobotRuntime::RobotRuntime(RobotLink& link, RobotCycle& cycle, RuntimeSettings settings)
    : link_(link), cycle_(cycle), settings_(settings), layout_(std::make_unique<RuntimeLog>()) {
  validate(settings_);
  row_.assign(layout_->layout.size(), 0.0);
}

RobotRuntime::~RobotRuntime() {
  if (events_) std::fclose(events_);
}

void RobotRuntime::open_log(const std::string& path) {
  // Each row reaches the kernel as its cycle ends: a killed runtime loses at most the cycle it
  // was in, and `tail -f` shows the mission as it flies.
  log_ = std::make_unique<CsvLog>(path, layout_->layout.names(), LogPolicy{true, settings_.fsync_every});
}

void RobotRuntime::open_events(const std::string& path, bool echo) {
  if (!path.empty()) {
    events_ = open_output_stream(path);
    events_path_ = path;
  }
  echo_ = echo;
}

void RobotRuntime::event(double t, const std::string& text) {
  char head[64];
  std::snprintf(head, sizeof(head), "t=%.3f wall=%.3f ", t, monotonic_now() - wall0_);
  if (events_ && !events_failed_) {
    // Each line goes to the kernel at once (and to storage with fsync_every). A line that cannot
    // be written ends the run as a log row would (failsafe log_write): nothing would record why.
    bool ok = std::fprintf(events_, "%s%s\n", head, text.c_str()) >= 0 && std::fflush(events_) == 0;
    if (ok && settings_.fsync_every > 0) ok = ::fdatasync(::fileno(events_)) == 0 || errno == EINVAL;
    if (!ok) {
      events_failed_ = true;
      if (!log_failed_) {
        log_failed_ = true;
        log_error_ = "cannot write " + events_path_ + ": " + std::strerror(errno);
      }
    }
  }
  if (echo_) std::cerr << "run-robot: " << head << text << "\n";
  for (RowObserver* o : observers_) {
    try {
      o->event(t, text);
    } catch (const std::exception& e) {
      if (!log_failed_) log_error_ = e.what();
      log_failed_ = true;
    }
  }
}

bool RobotRuntime::try_connect(double t, const char* why) {
  const LinkSettings& ls = link_.settings();
  std::string error;
  last_attempt_ = t;
  const bool ok = link_.connect(ls.connect_timeout, error);
  event(t, std::string(why) + ": " + (ok ? "connected to " : "cannot connect to ") + ls.host + ":" +
               std::to_string(ls.port) + (ok ? "" : " (" + error + ")"));
  return ok;
}

void RobotRuntime::write_row(double t_mission, double t_clock, double start_wall, const SensorFrame& f,
                             const RobotCycleResult& r, bool sent, double late, double compute, bool overrun,
                             long skipped) {
  if (!log_ && observers_.empty()) return;
  const Estimate& est = cycle_.estimate();
  const RuntimeLog& c = *layout_;
  double* row = row_.data();
  c.base.fill(row, t_mission, est.x.x, r.achieved, r.command);
  c.tracking.fill(row, r.reference, r.errors, euler_domain_left(est.x.x[kTheta]));
  row[c.t_clock] = t_clock;
  row[c.t_wall] = monotonic_now() - wall0_;
  row[c.t_unix] = anchor_.unix_of(start_wall);
  c.replies.fill(row, f);
  c.controller.fill(row, r.controller_ran ? r.controller_output : Input{kNaN, kNaN, kNaN});
  c.actuators.fill(row, r.actuators);
  row[c.sent] = sent ? 1.0 : 0.0;
  row[c.failsafe] = static_cast<double>(cycle_.failsafe().reason());
  row[c.connected] = link_.connected() ? 1.0 : 0.0;
  row[c.owed] = static_cast<double>(link_.owed());
  for (std::size_t i = 0; i < 4; ++i) row[c.sigma[i]] = est.sigma[static_cast<Eigen::Index>(i)];
  row[c.dead_reckoning] = est.health.dead_reckoning ? 1.0 : 0.0;
  row[c.late] = late;
  row[c.compute] = compute;
  row[c.overrun] = overrun ? 1.0 : 0.0;
  row[c.skipped] = static_cast<double>(skipped);
  for (RowObserver* o : observers_) {
    try {
      o->row(row, row_.size());
    } catch (const std::exception& e) {
      // A recording observer that cannot write ends the run as a failed log write does.
      if (!log_failed_) log_error_ = e.what();
      log_failed_ = true;
    }
  }
  if (!log_ || log_failed_) return;
  try {
    log_->write_row(row, row_.size());
  } catch (const std::exception& e) {
    // The run must still end with the safe state commanded: record why, and stop logging.
    log_failed_ = true;
    log_error_ = e.what();
  }
}

std::string check_server_clock(const ServerClock& c) {
  char buf[200];
  if (!(std::abs(c.t) <= kMaxServerClockTime)) {
    std::snprintf(buf, sizeof(buf), "implausible server clock: t = %g s (expected |t| <= %g s)", c.t,
                  kMaxServerClockTime);
    return buf;
  }
  if (!(c.speed >= kMinClockSpeed && c.speed <= kMaxClockSpeed)) {
    std::snprintf(buf, sizeof(buf), "implausible server clock: speed %g (expected %g to %g server seconds per second)",
                  c.speed, kMinClockSpeed, kMaxClockSpeed);
    return buf;
  }
  return {};
}

RobotRuntime::ConnectResult RobotRuntime::connect_with_clock(double t, const char* why, ServerClock& clock) {
  if (!try_connect(t, why)) return ConnectResult::kRetry;
  if (settings_.clock != ClockSource::kServer) return ConnectResult::kOk;
  const IoStatus s = link_.query_clock(clock, link_.settings().connect_timeout);
  if (s == IoStatus::kOk) return ConnectResult::kOk;
  if (!link_.connected()) {
    // A server that is full accepts and closes at once: that is worth another attempt.
    event(t, "the server closed the connection before answering R,clock, (" + link_.last_error() + ")");
    return ConnectResult::kRetry;
  }
  clock_error_ = s == IoStatus::kTimeout
                     ? "the robot server did not answer R,clock, within robot.connect_timeout"
                     : "the robot server reports no clock (R,clock,): use robot.clock: local for a real robot";
  return ConnectResult::kFatal;
}

// The runtime's clock: t = t_ref + speed * (wall - wall_ref), or stepped (t moves by one period
// per cycle, on the server's step).
struct RobotRuntime::Clock {
  bool stepped = false;
  double speed = 1.0, t_ref = 0.0, wall_ref = 0.0, t_virtual = 0.0;
  double now() const { return stepped ? t_virtual : t_ref + speed * (monotonic_now() - wall_ref); }
  double wall_of(double t) const { return wall_ref + (t - t_ref) / speed; }
};

bool RobotRuntime::start(RuntimeResult& res, Clock& clock) {
  // Connect, retrying within the limits. With the server clock a connection counts once the
  // server has answered R,clock,.
  ServerClock sc;
  clock_error_.clear();
  ConnectResult cr = connect_with_clock(0.0, "start", sc);
  while (cr == ConnectResult::kRetry && attempts_left_ > 0 && stop_->load() == 0) {
    --attempts_left_;
    link_.disconnect("retry");
    sleep_until_monotonic(monotonic_now() + settings_.reconnect_interval);
    cr = connect_with_clock(monotonic_now() - wall0_, "start, retry", sc);
  }
  if (cr == ConnectResult::kOk && settings_.clock == ClockSource::kServer) clock_error_ = check_server_clock(sc);
  if (cr != ConnectResult::kOk || !clock_error_.empty()) {
    if (!clock_error_.empty()) {
      res.message = clock_error_;
      res.failsafe = FailsafeReason::kClock;
      event(0.0, res.message);
      if (link_.connected()) {
        link_.send_command(cycle_.safe_actuators());
        event(0.0, "run ended; safe state commanded");
      }
      link_.disconnect("no usable clock");
    } else {
      res.message = "cannot connect to the robot server: " + link_.last_error();
    }
    res.link = link_.stats();
    return false;
  }
  attempts_left_ = settings_.reconnect_attempts;
  clock.wall_ref = monotonic_now();
  if (settings_.clock == ClockSource::kServer) {
    clock.stepped = sc.stepped;
    clock.speed = sc.speed;
    // On a stepped clock no wall-clock window may decide what the runtime sees.
    link_.set_lock_step(clock.stepped);
    clock.t_ref = sc.t;
    clock.wall_ref = monotonic_now();
    char buf[160];
    std::snprintf(buf, sizeof(buf), "server clock: t = %.6f s, %s", sc.t,
                  clock.stepped ? "stepped" : ("free-running at speed " + std::to_string(clock.speed)).c_str());
    event(0.0, buf);
  }
  clock.t_virtual = clock.t_ref;
  return true;
}

bool RobotRuntime::check_clock(double t, double t_prev, long cycles, long max_cycles, double max_jump) {
  char buf[200];
  buf[0] = '\0';
  if (!std::isfinite(t))
    std::snprintf(buf, sizeof(buf), "implausible clock: mission time %g s", t);
  else if (!(t > t_prev))
    std::snprintf(buf, sizeof(buf), "implausible clock: mission time did not advance (%.9g s after %.9g s)", t, t_prev);
  else if (t - t_prev > max_jump)
    std::snprintf(buf, sizeof(buf), "implausible clock: mission time jumped %g s in one cycle (at most %g s)",
                  t - t_prev, max_jump);
  else if (cycles >= max_cycles)
    std::snprintf(buf, sizeof(buf), "implausible clock: %ld cycles and the mission has not ended", cycles);
  if (buf[0] == '\0') return true;
  cycle_.trigger(FailsafeReason::kClock, t_prev, buf);
  return false;
}

bool RobotRuntime::run_ends(double t_cycle, double t, int sig, double hold, double period, RuntimeResult& res) {
  if (log_failed_) {
    cycle_.trigger(FailsafeReason::kLogWrite, t_cycle, log_error_);
    event(t_cycle, "failsafe log_write: " + log_error_);
    res.message = std::string("failsafe log_write: ") + log_error_;
    return true;
  }
  if (sig != 0) {
    res.message = cycle_.failsafe().message();
    return true;
  }
  const FailsafeMonitor& f = cycle_.failsafe();
  if (f.reason() == FailsafeReason::kClock) {
    res.message = std::string("failsafe clock: ") + f.message();
    return true;
  }
  if (f.active() && t - f.trigger_time() >= hold - 1e-9 * period) {
    res.message = std::string("failsafe ") + failsafe_reason_name(f.reason()) + ": " + f.message();
    return true;
  }
  if (f.active() && monotonic_now() >= hold_wall_end_) {
    res.message = std::string("failsafe ") + failsafe_reason_name(f.reason()) + ": " + f.message();
    event(t_cycle, "failsafe hold cut short at its wall-clock bound (the server's clock advanced too slowly)");
    return true;
  }
  if (!f.active() && t >= settings_.duration - 1e-6 * period) {
    res.completed = true;
    return true;
  }
  return false;
}

void RobotRuntime::finish(RuntimeResult& res) {
  // Every run ends with the safe state commanded, within a bounded wait.
  link_.set_wall_deadline(monotonic_now() + kFinalSendWall);
  if (link_.connected()) {
    link_.send_command(cycle_.safe_actuators());
    event(res.t_end, res.completed ? "mission complete; safe state commanded" : "run ended; safe state commanded");
  } else {
    event(res.t_end, "run ended without a connection; the safe state could not be commanded");
  }
  if (log_ && !log_failed_) {
    try {
      log_->flush();
    } catch (const std::exception& e) {
      log_failed_ = true;
      log_error_ = e.what();
      event(res.t_end, "failsafe log_write: " + log_error_);
      if (res.completed || res.message.empty()) res.message = std::string("failsafe log_write: ") + log_error_;
      res.completed = false;
      cycle_.trigger(FailsafeReason::kLogWrite, res.t_end, log_error_);
    }
  }
  res.failsafe = cycle_.failsafe().reason();
  res.failsafe_time = cycle_.failsafe().trigger_time();
  res.link = link_.stats();
}

RuntimeResult RobotRuntime::run(const State& x0, const Input& u0, const std::atomic<int>& stop) {
  RuntimeResult res;
  const double period = 1.0 / settings_.rate;
  anchor_ = anchor_wall_clock();
  wall0_ = anchor_.monotonic_s;
  res.anchor = anchor_;
  log_failed_ = false;
  const std::vector<std::string> columns = layout_->layout.names();
  for (RowObserver* o : observers_) o->begin(columns);
  event(0.0, "run started at " + utc_iso8601(anchor_.unix_s) + " (Unix time " + shortest_decimal(anchor_.unix_s) +
                 " s at wall=0)");
  attempts_left_ = settings_.reconnect_attempts;
  stop_ = &stop;
  hold_wall_end_ = std::numeric_limits<double>::infinity();
  link_.set_wall_deadline(hold_wall_end_);
  Clock clock;
  if (!start(res, clock)) {
    end_observers(res);
    return res;
  }
  res.stepped = clock.stepped;

  const double t0 = clock.now();
  DeadlineGrid grid(t0, period);
  const double hold = cycle_.failsafe().settings().hold;
  // Every cycle consumes at least one deadline of the grid, and the run ends `hold` after the
  // mission at the latest: more cycles than that mean the clock has stopped advancing.
  const long max_cycles = max_runtime_cycles(settings_, hold);
  // Largest plausible advance of the mission clock between two cycles: a minute of wall-clock
  // time at the clock's speed (a suspended process, not a late cycle).
  const double max_jump = kMaxClockJumpWall * clock.speed + period;
  LoopTimingStats timing(period / clock.speed, static_cast<std::size_t>(max_cycles), !clock.stepped);
  cycle_.reset(x0, u0);
  SensorFrame frame;
  frame.reset_status();
  double t_prev = 0.0;
  FailsafeReason announced = FailsafeReason::kNone;

  for (bool first = true;; first = false) {
    const double deadline = grid.deadline();
    const double start_wall = monotonic_now();
    const double t_clock = clock.stepped ? deadline : clock.now();
    const double t = t_clock - t0;

    // A stop request latches the failsafe before this cycle, so this cycle sends the safe state.
    // So does an implausible clock: mission time that stands still, runs backward, jumps, or
    // more cycles than the mission can hold; an implausible reading is not used as mission time.
    const int sig = stop.load();
    if (sig != 0) cycle_.trigger(FailsafeReason::kSignal, t, "stop requested (signal " + std::to_string(sig) + ")");
    const bool clock_ok = (first && std::isfinite(t)) || check_clock(t, t_prev, res.cycles, max_cycles, max_jump);
    const double t_cycle = clock_ok ? t : t_prev;

    bool connected = link_.connected();
    if (connected) {
      if (link_.read_sensors(settings_.channels, frame) != IoStatus::kOk || !link_.connected()) {
        event(t_cycle, "connection lost: " + link_.last_error());
        connected = false;
      }
    } else {
      frame.reset_status();
    }
    const RobotCycleResult& r = cycle_.step(t_cycle, first ? 0.0 : t_cycle - t_prev, frame, connected);
    if (cycle_.failsafe().active() && announced == FailsafeReason::kNone) {
      announced = cycle_.failsafe().reason();
      // The hold is timed in mission time, which a stepped server that stalls can slow down
      // without bound: it also ends hold_wall seconds of wall-clock time after the trigger, and
      // no read, send or reconnection waits past that.
      hold_wall_end_ = monotonic_now() + hold_wall_bound(hold, clock.stepped, clock.speed, settings_.pace);
      link_.set_wall_deadline(hold_wall_end_);
      event(t_cycle, std::string("failsafe ") + failsafe_reason_name(announced) + ": " + cycle_.failsafe().message() +
                         "; commanding the safe state (m0 min, rp1 and delta centred)");
    }
    bool sent = false;
    if (link_.connected()) {
      sent = link_.send_command(r.actuators) == IoStatus::kOk;
      if (!link_.connected()) event(t_cycle, "connection lost: " + link_.last_error());
    }

    const double end_wall = monotonic_now();
    const bool overrun = !clock.stepped && end_wall > clock.wall_of(deadline + period);
    const long skipped = grid.advance(clock.now());
    const double deadline_wall = clock.stepped ? start_wall : clock.wall_of(deadline);
    timing.record(deadline_wall, start_wall, end_wall, skipped);
    write_row(t_cycle, t_clock, start_wall, frame, r, sent, start_wall - deadline_wall, end_wall - start_wall, overrun,
              skipped);
    if (first) res.t0_unix = anchor_.unix_of(start_wall);
    ++res.cycles;
    res.t_end = t_cycle;
    t_prev = t_cycle;
    if (run_ends(t_cycle, t, sig, hold, period, res)) break;

    // Reconnect within the limits.
    if (!link_.connected() && attempts_left_ > 0 && t - last_attempt_ >= settings_.reconnect_interval) {
      --attempts_left_;
      try_connect(t, "reconnect");
    }

    // Wait for the next deadline.
    if (clock.stepped) {
      if (link_.connected()) {
        link_.send_step(period);
        if (settings_.pace > 0.0) sleep_until_monotonic(start_wall + period / settings_.pace);
      } else {
        sleep_until_monotonic(start_wall + period);  // no server clock to follow: real time
      }
      clock.t_virtual = grid.deadline();
    } else {
      sleep_until_monotonic(clock.wall_of(grid.deadline()));
    }
  }
  finish(res);
  end_observers(res);
  res.timing = timing.summary();
  return res;
}

void RobotRuntime::end_observers(RuntimeResult& res) {
  for (RowObserver* o : observers_) {
    try {
      o->end();
    } catch (const std::exception& e) {
      // A recording that could not be completed is a failed log write, as the CSV's would be.
      if (res.completed || res.message.empty()) res.message = std::string("failsafe log_write: ") + e.what();
      res.completed = false;
      res.failsafe = FailsafeReason::kLogWrite;
    }
  }
}

double hold_wall_bound(double hold, bool stepped, double speed, double pace) {
  // A stepped clock paced at `pace` runs the hold in hold / pace of wall time, and an unpaced
  // one as fast as both sides compute (faster than real time in practice); a free clock at
  // `speed` in hold / speed.
  const double rate = stepped ? (pace > 0.0 ? pace : 1.0) : speed;
  return hold / rate + kHoldWallSlack;
}

long max_runtime_cycles(const RuntimeSettings& s, double hold) {
  const double cycles = std::floor((s.duration + hold) * s.rate + 1e-6) + 2.0;
  return cycles < 9e18 ? static_cast<long>(cycles) : std::numeric_limits<long>::max();
}

}  // namespace glidetrack
