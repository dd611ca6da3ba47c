// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/robot/sim_server.h"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>

#include "glidetrack/loop/log_layout.h"

namespace glidetrack {

const char* fault_name(FaultKind k) {
  switch (k) {
    case FaultKind::kDropout: return "dropout";
    case FaultKind::kNan: return "nan";
    case FaultKind::kGarbage: return "garbage";
    case FaultKind::kStall: return "stall";
    case FaultKind::kDelay: return "delay";
    case FaultKind::kDisconnect: return "disconnect";
    case FaultKind::kClear: return "clear";
  }
  return "unknown";
}

bool parse_fault_kind(std::string_view name, FaultKind& out) {
  for (int i = 0; i <= kNumFaultKinds; ++i) {
    const auto k = static_cast<FaultKind>(i);
    if (name == fault_name(k)) {
      out = k;
      return true;
    }
  }
  return false;
}

PlantSettings SimRobotServer::plant_settings(const SimServerSettings& s, const ActuatorWiring& w) {
  validate(s);
  PlantSettings p;
  p.dt = s.dt;
  p.limits = w.limits;
  return p;
}

void validate(const SimServerSettings& s) {
  auto positive = [](double v, const char* what) {
    if (!(std::isfinite(v) && v > 0.0)) throw std::invalid_argument(std::string("sim server: ") + what + " must be > 0");
  };
  positive(s.speed, "speed");
  positive(s.dt, "dt");
  positive(s.log_period, "log_period");
  if (!(s.speed >= kMinServerSpeed && s.speed <= kMaxServerSpeed))
    throw std::invalid_argument("sim server: speed must be in [0.001, 1000]");
  // Compared as doubles: a subnormal dt makes the ratios infinite, and a step request would
  // then never finish.
  if (!(s.dt >= kMinServerStep && s.dt <= kMaxServerStep))
    throw std::invalid_argument("sim server: dt must be in [1e-4, 1] s");
  const double ratio = s.log_period / s.dt;
  if (!(ratio >= 0.5 && ratio <= 1e6) || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio)
    throw std::invalid_argument("sim server: log_period must be a whole multiple of dt (at most 1e6 steps)");
  if (s.reply_digits < 1 || s.reply_digits > 17) throw std::invalid_argument("sim server: reply_digits must be in 1..17");
  if (s.max_clients < 1) throw std::invalid_argument("sim server: max_clients must be >= 1");
  for (const FaultSpec& f : s.faults) {
    if (!(std::isfinite(f.at) && f.at >= 0.0)) throw std::invalid_argument("sim server: fault time must be >= 0");
    if (!(f.duration >= 0.0 && f.duration <= kMaxFaultDuration))
      throw std::invalid_argument("sim server: fault duration must be in [0, 60] s");
    if (!(std::isfinite(f.value) && f.value >= 0.0 && f.value <= 60.0))
      throw std::invalid_argument("sim server: fault value must be in [0, 60]");
  }
}

SimRobotServer::SimRobotServer(const GliderModel& model, const ActuatorWiring& wiring, const SensorConfig& sensors,
                               const Tank& tank, std::uint64_t sensor_seed, const Vector12& x0, const Input& u0,
                               SimServerSettings settings, int port)
    : model_(model),
      wiring_(wiring),
      sensors_(sensors, tank, sensor_seed),
      settings_(std::move(settings)),
      plant_(model_, plant_settings(settings_, wiring_)),
      garbage_rng_(Rng::stream(settings_.seed, 0x6761726261676500ULL)) {
  validate(wiring_);
  plant_.reset(x0, u0);
  if (settings_.sampling == SensorSampling::kEveryStep) hold(sensors_.sample(t_, plant_.state()));
  listener_ = TcpListener::loopback(port);
  command_raw_ = to_robot(wiring_, u0);
  std::fill(std::begin(fault_end_), std::end(fault_end_), -1.0);
  schedule_ = settings_.faults;
  std::stable_sort(schedule_.begin(), schedule_.end(), [](const FaultSpec& a, const FaultSpec& b) { return a.at < b.at; });
  wall0_ = monotonic_now();
}

SimRobotServer::~SimRobotServer() {
  try {
    if (log_) log_->flush();
  } catch (const LogWriteError&) {
    // The plant log stays valid to its last complete row; run() has reported the error.
  }
  if (events_) std::fclose(events_);
}

int SimRobotServer::clients() const { return static_cast<int>(clients_.size()); }

std::size_t SimRobotServer::pending_replies() const {
  std::size_t n = 0;
  for (const auto& c : clients_) n += c->pending.size();
  return n;
}

// The plant log: the base columns, the command in the robot's units, the active faults (bit k
// for FaultKind k) and the number of clients.
struct SimRobotServer::PlantLog {
  LogLayout layout;
  BaseColumns base = BaseColumns::add(layout);
  std::size_t mass = layout.add("mass_pct_cmd"), pump = layout.add("pump_pct_cmd"), servo = layout.add("servo_deg_cmd");
  std::size_t faults = layout.add("faults"), clients = layout.add("clients");
  LogRow row{layout};
};

void SimRobotServer::open_log(const std::string& path) {
  if (!plant_log_) plant_log_ = std::make_unique<PlantLog>();
  // Each row goes to the kernel as it is logged: after a crash of either process the plant
  // log holds the true state up to its last logged instant, to set against the runtime's log.
  log_ = std::make_unique<CsvLog>(path, plant_log_->layout.names(), LogPolicy{true, 0});
  log_index_ = 0;
  maybe_log();
}

void SimRobotServer::add_observer(RowObserver& o) {
  if (!plant_log_) plant_log_ = std::make_unique<PlantLog>();
  o.begin(plant_log_->layout.names());
  observers_.push_back(&o);
  if (!log_) {
    log_index_ = 0;
    maybe_log();
  }
}

void SimRobotServer::open_events(const std::string& path, bool echo) {
  if (!path.empty()) {
    events_ = open_output_stream(path);
  }
  echo_events_ = echo;
}

void SimRobotServer::event(const std::string& text) {
  char head[96];
  std::snprintf(head, sizeof(head), "t=%.3f wall=%.3f ", t_, monotonic_now() - wall0_);
  if (events_) {
    std::fprintf(events_, "%s%s\n", head, text.c_str());
    std::fflush(events_);
  }
  if (echo_events_) std::cerr << "sim-robot: " << head << text << "\n";
  for (RowObserver* o : observers_) o->event(t_, text);
}

void SimRobotServer::maybe_log() {
  if (!log_ && observers_.empty()) return;
  while (t_ >= static_cast<double>(log_index_) * settings_.log_period - 1e-9 * settings_.dt) {
    const PlantLog& c = *plant_log_;
    double* row = plant_log_->row.data();
    c.base.fill(row, t_, plant_.state(), plant_.achieved(), plant_.command());
    double mask = 0.0;
    for (int k = 0; k < kNumFaultKinds; ++k)
      if (active(static_cast<FaultKind>(k))) mask += static_cast<double>(1 << k);
    row[c.mass] = command_raw_.mass_pct;
    row[c.pump] = command_raw_.pump_pct;
    row[c.servo] = command_raw_.servo_deg;
    row[c.faults] = mask;
    row[c.clients] = static_cast<double>(clients_.size());
    for (RowObserver* o : observers_) o->row(row, plant_log_->row.size());
    if (log_) log_->write_row(row, plant_log_->row.size());
    ++log_index_;
  }
}

void SimRobotServer::plant_step(double h) {
  plant_.step(t_, h);
  t_ += h;
  if (settings_.sampling == SensorSampling::kEveryStep) hold(sensors_.sample(t_, plant_.state()));
  while (next_scheduled_ < schedule_.size() && schedule_[next_scheduled_].at <= t_ + 1e-9 * settings_.dt) {
    start_fault(schedule_[next_scheduled_++]);
  }
  maybe_log();
}

void SimRobotServer::advance_to(double t_target) {
  const double h = settings_.dt;
  while (t_target - t_ > 1e-9 * h) {
    const double remaining = t_target - t_;
    const double before = t_;
    // The last step of a stepped advance may be partial; snap to the target to avoid drift.
    if (remaining <= h * (1.0 + 1e-9)) {
      plant_step(remaining);
      t_ = t_target;
      break;
    }
    plant_step(h);
    if (!(t_ > before)) {  // t_ too large for h to move it: stop rather than spin
      t_ = t_target;
      break;
    }
  }
}

bool SimRobotServer::active(FaultKind k) const {
  const int i = static_cast<int>(k);
  if (i < 0 || i >= kNumFaultKinds || fault_end_[i] < 0.0) return false;
  return is_link_fault(k) ? monotonic_now() < fault_end_[i] : t_ < fault_end_[i];
}

void SimRobotServer::start_fault(const FaultSpec& f) {
  if (f.kind == FaultKind::kClear) {
    std::fill(std::begin(fault_end_), std::end(fault_end_), -1.0);
    event("faults cleared");
    return;
  }
  const int i = static_cast<int>(f.kind);
  fault_end_[i] = (is_link_fault(f.kind) ? monotonic_now() : t_) + f.duration;
  if (f.kind == FaultKind::kDelay) delay_ = f.value;
  ++stats_.faults;
  char buf[160];
  if (f.kind == FaultKind::kDelay)
    std::snprintf(buf, sizeof(buf), "fault delay of %.3f s for %.3f s (wall clock)", f.value, f.duration);
  else
    std::snprintf(buf, sizeof(buf), "fault %s for %.3f s (%s)", fault_name(f.kind), f.duration,
                  is_link_fault(f.kind) ? "wall clock" : "server time");
  event(buf);
  if (f.kind == FaultKind::kDisconnect) {
    for (auto& c : clients_) c->stream.close();
  }
}

void SimRobotServer::inject(FaultKind kind, double duration, double value) {
  FaultSpec f;
  f.kind = kind;
  f.at = t_;
  f.duration = duration;
  f.value = value;
  start_fault(f);
}

void SimRobotServer::expire_faults() {
  for (int i = 0; i < kNumFaultKinds; ++i) {
    if (fault_end_[i] < 0.0) continue;
    const auto k = static_cast<FaultKind>(i);
    if (!active(k)) {
      fault_end_[i] = -1.0;
      event(std::string("fault ") + fault_name(k) + " ended");
    }
  }
}

void SimRobotServer::hold(const MeasurementBundle& y) {
  if (y.imu.valid) imu_ = y.imu;
  if (y.depth.valid) depth_ = y.depth;
  if (!y.camera.valid) return;
  if (settings_.sampling == SensorSampling::kOnRead || !camera_pending_) {
    camera_ = y.camera;
  } else {
    camera_.t = y.camera.t;
    for (int i = 0; i < y.camera.count && camera_.count < kMaxTagFixes; ++i)
      camera_.fixes[static_cast<std::size_t>(camera_.count++)] = y.camera.fixes[static_cast<std::size_t>(i)];
  }
  camera_pending_ = true;
}

void SimRobotServer::sample_sensors() {
  if (settings_.sampling == SensorSampling::kEveryStep) return;  // sampled at every plant step
  if (sampled_ && t_ == t_sampled_) return;
  hold(sensors_.sample(t_, plant_.state()));
  sampled_ = true;
  t_sampled_ = t_;
}

std::size_t SimRobotServer::format_channel(SensorChannel ch, char* buf, std::size_t cap) {
  static constexpr char kNotAvailable[] = "not available\n";
  auto not_available = [&]() -> std::size_t {
    const std::size_t n = sizeof(kNotAvailable) - 1;
    if (cap < n) return 0;
    std::memcpy(buf, kNotAvailable, n);
    return n;
  };
  const int digits = settings_.reply_digits;
  const bool nan = active(FaultKind::kNan);
  const double q = std::nan("");
  sample_sensors();
  switch (ch) {
    case SensorChannel::kDepth: {
      if (!depth_.valid && !nan) return not_available();
      const double v = nan ? q : depth_.z;
      return format_numbers(&v, 1, digits, buf, cap);
    }
    case SensorChannel::kAttitude: {
      if (!imu_.valid && !nan) return not_available();
      const double v[3] = {nan ? q : imu_.euler[0], nan ? q : imu_.euler[1], nan ? q : imu_.euler[2]};
      return format_numbers(v, 3, digits, buf, cap);
    }
    case SensorChannel::kRates: {
      if (!imu_.valid && !nan) return not_available();
      const double v[3] = {nan ? q : imu_.w_B[0], nan ? q : imu_.w_B[1], nan ? q : imu_.w_B[2]};
      return format_numbers(v, 3, digits, buf, cap);
    }
    case SensorChannel::kTags: {
      double v[1 + 6 * kMaxTagFixes];
      int n = 1;
      if (nan) {
        const double bad[7] = {1.0, 0.0, q, q, q, q, q};
        return format_numbers(bad, 7, digits, buf, cap);
      }
      v[0] = 0.0;
      if (camera_pending_) {
        v[0] = static_cast<double>(camera_.count);
        for (int i = 0; i < camera_.count; ++i) {
          const TagFix& f = camera_.fixes[static_cast<std::size_t>(i)];
          v[n++] = static_cast<double>(f.tag_id);
          v[n++] = f.range;
          v[n++] = f.p_I[0];
          v[n++] = f.p_I[1];
          v[n++] = f.p_I[2];
          v[n++] = f.psi;
        }
        camera_pending_ = false;
      }
      return format_numbers(v, n, digits, buf, cap);
    }
    case SensorChannel::kInputs: {
      const RobotActuators a = to_robot(wiring_, plant_.achieved());
      const double v[3] = {nan ? q : a.mass_pct, nan ? q : a.pump_pct, nan ? q : a.servo_deg};
      return format_numbers(v, 3, digits, buf, cap);
    }
  }
  return not_available();
}

std::size_t SimRobotServer::garbage_line(char* buf, std::size_t cap) {
  // The first byte can start no number and no "not available", so a garbage line never
  // parses as a reply; the rest is any byte but '\n'.
  static constexpr char kLead[] = "#!?@~%&*";
  const std::size_t len = 1 + static_cast<std::size_t>(garbage_rng_.uniform() * 200.0);
  const std::size_t n = std::min(len, cap - 1);
  buf[0] = kLead[static_cast<std::size_t>(garbage_rng_.uniform() * 8.0) % 8];
  for (std::size_t i = 1; i < n; ++i) {
    char c = static_cast<char>(1 + static_cast<int>(garbage_rng_.uniform() * 255.0) % 255);
    if (c == '\n') c = ',';
    buf[i] = c;
  }
  buf[n] = '\n';
  return n + 1;
}

void SimRobotServer::reply(Client& c, std::string_view bytes) {
  const double now = monotonic_now();
  if (active(FaultKind::kDelay) || !c.pending.empty()) {
    // poll_once() stops reading a client whose queue is full, so the queue stays bounded.
    c.pending.push_back({now + (active(FaultKind::kDelay) ? delay_ : 0.0), std::string(bytes)});
    return;
  }
  if (c.stream.send_all(bytes, now + 0.5) != IoStatus::kOk) c.stream.close();
}

void SimRobotServer::flush_pending(double now) {
  for (auto& c : clients_) {
    while (c->stream.valid() && !c->pending.empty() && c->pending.front().release <= now) {
      if (c->stream.send_all(c->pending.front().bytes, now + 0.5) != IoStatus::kOk) c->stream.close();
      c->pending.pop_front();
    }
  }
}

void SimRobotServer::handle_line(Client& c, std::string_view line) {
  ++stats_.lines;
  const ServerRequest req = parse_request(line);
  char buf[2048];
  switch (req.kind) {
    case RequestKind::kRead: {
      ++stats_.reads;
      std::size_t n = 0;
      if (req.target == ReadTarget::kClock) {
        const double v[3] = {t_, settings_.speed, settings_.stepped ? 1.0 : 0.0};
        n = format_numbers(v, 3, 17, buf, sizeof(buf));
      } else if (active(FaultKind::kGarbage)) {
        n = garbage_line(buf, sizeof(buf));
      } else if (req.target == ReadTarget::kUnknown || active(FaultKind::kDropout)) {
        n = 14;
        std::memcpy(buf, "not available\n", n);
      } else {
        n = format_channel(req.channel, buf, sizeof(buf));
      }
      reply(c, std::string_view(buf, n));
      return;
    }
    case RequestKind::kSetInputs: {
      if (!req.finite) {
        if (stats_.commands_rejected++ == 0) event("rejected a command with a non-finite value");
        return;
      }
      RobotActuators a = req.actuators;
      a.mass_pct = std::clamp(a.mass_pct, 0.0, 100.0);
      a.pump_pct = std::clamp(a.pump_pct, 0.0, 100.0);
      a.servo_deg = std::clamp(a.servo_deg, wiring_.servo.min_deg, wiring_.servo.max_deg);
      command_raw_ = a;
      plant_.set_command(from_robot(wiring_, a));
      ++stats_.commands;
      return;
    }
    case RequestKind::kStep: {
      if (!settings_.stepped || !req.finite || !(req.dt > 0.0) || req.dt > 10.0) {
        ++stats_.invalid_lines;
        return;
      }
      advance_to(t_ + req.dt);
      ++stats_.steps;
      return;
    }
    case RequestKind::kFault: {
      FaultKind k;
      const bool ok = parse_fault_kind(req.fault, k) && req.finite && req.duration >= 0.0 &&
                      req.duration <= kMaxFaultDuration &&
                      (k != FaultKind::kDelay || (req.has_value && req.value >= 0.0 && req.value <= 60.0));
      if (!ok) {
        ++stats_.invalid_lines;
        event("ignored an invalid fault line");
        return;
      }
      inject(k, req.duration, req.value);
      return;
    }
    case RequestKind::kInvalid:
      ++stats_.invalid_lines;
      return;
  }
}

void SimRobotServer::poll_once(double max_wait) {
  double now = monotonic_now();
  catch_up(now);
  expire_faults();
  const bool stalled = active(FaultKind::kStall);

  // Wait for I/O, but no longer than the next plant step, pending reply or fault end.
  double wait = max_wait;
  if (!settings_.stepped) wait = std::min(wait, (t_ + settings_.dt - settings_.speed * (now - wall0_)) / settings_.speed);
  for (const auto& c : clients_)
    if (!c->pending.empty()) wait = std::min(wait, c->pending.front().release - now);
  for (int i = 0; i < kNumFaultKinds; ++i)
    if (fault_end_[i] >= 0.0 && is_link_fault(static_cast<FaultKind>(i))) wait = std::min(wait, fault_end_[i] - now);
  wait = std::max(wait, 0.0);

  std::vector<pollfd> fds;
  fds.reserve(clients_.size() + 1);
  if (!stalled) {
    fds.push_back({listener_.fd(), POLLIN, 0});
    for (const auto& c : clients_)
      // A client with a full queue of held-back replies is not read (see below): not waited on either.
      if (c->stream.valid() && c->pending.size() < kMaxPendingReplies) fds.push_back({c->stream.fd(), POLLIN, 0});
  }
  ::poll(fds.data(), static_cast<nfds_t>(fds.size()), static_cast<int>(std::ceil(wait * 1e3)));

  now = monotonic_now();
  catch_up(now);
  expire_faults();
  if (active(FaultKind::kStall)) return;

  for (TcpStream s = listener_.accept(); s.valid(); s = listener_.accept()) {
    if (active(FaultKind::kDisconnect)) {
      event("refused a connection (disconnect fault)");
      continue;  // s closes here
    }
    if (static_cast<int>(clients_.size()) >= settings_.max_clients) {
      // Full: make room by closing the client that has been silent longest, if it has been
      // silent for kIdleEvictionTime; idle connections cannot lock a runtime out.
      const double t_now = monotonic_now();
      Client* idlest = nullptr;
      for (auto& c : clients_)
        if (c->stream.valid() && (!idlest || c->last_line < idlest->last_line)) idlest = c.get();
      if (!idlest || t_now - idlest->last_line < kIdleEvictionTime) {
        event("refused a connection (too many)");
        continue;
      }
      idlest->stream.close();
      idlest->pending.clear();
      event("closed a client idle for " + std::to_string(t_now - idlest->last_line) + " s to admit a new one");
      clients_.erase(std::remove_if(clients_.begin(), clients_.end(), [](const auto& c) { return !c->stream.valid(); }),
                     clients_.end());
    }
    auto c = std::make_unique<Client>();
    c->stream = std::move(s);
    c->last_line = monotonic_now();
    clients_.push_back(std::move(c));
    ++stats_.connections;
    event("client connected (" + std::to_string(clients_.size()) + " open)");
  }

  for (auto& c : clients_) {
    if (!c->stream.valid()) continue;
    // A client whose held-back replies fill the queue is not read until they go out: the
    // queue is bounded, and TCP flow control slows the client down.
    if (c->pending.size() >= kMaxPendingReplies) continue;
    const IoStatus s = c->stream.pump();
    std::string_view line;
    for (LineResult k = c->stream.buffered_line(line); k != LineResult::kNone; k = c->stream.buffered_line(line)) {
      c->last_line = monotonic_now();
      if (k == LineResult::kLine) handle_line(*c, line);
      else ++stats_.invalid_lines;
      if (!c->stream.valid() || active(FaultKind::kStall) || c->pending.size() >= kMaxPendingReplies) break;
    }
    if (s == IoStatus::kClosed || s == IoStatus::kError) c->stream.close();
    if (active(FaultKind::kStall)) break;
  }
  if (!active(FaultKind::kStall)) flush_pending(monotonic_now());

  const std::size_t before = clients_.size();
  clients_.erase(std::remove_if(clients_.begin(), clients_.end(), [](const auto& c) { return !c->stream.valid(); }),
                 clients_.end());
  if (clients_.size() != before) event("client disconnected (" + std::to_string(clients_.size()) + " open)");
}

void SimRobotServer::catch_up(double now) {
  if (settings_.stepped) return;
  const double target = settings_.speed * (now - wall0_);
  double steps = std::floor((target - t_) / settings_.dt + 1e-9);
  // At most kMaxCatchUpSteps per call: after a long suspension the server catches up over
  // several polls and stays responsive to stop requests and clients.
  steps = std::min(steps, kMaxCatchUpSteps);
  if (steps >= 1.0) advance_to(t_ + steps * settings_.dt);
}

void SimRobotServer::run(const std::atomic<bool>& stop, double max_wall) {
  static const std::atomic<int> no_signal{0};
  run(stop, no_signal, max_wall);
}

void SimRobotServer::run(const std::atomic<bool>& stop, const std::atomic<int>& stop_signal, double max_wall) {
  const double end = monotonic_now() + max_wall;
  while (!stop.load() && stop_signal.load() == 0 && monotonic_now() < end)
    poll_once(std::min(0.05, std::max(0.0, end - monotonic_now())));
  if (log_) log_->flush();
}

}  // namespace glidetrack
