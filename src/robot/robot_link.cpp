// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/robot/robot_link.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace glidetrack {

void validate(const LinkSettings& s) {
  if (s.host.empty()) throw std::invalid_argument("link: host must not be empty");
  if (s.port < 1 || s.port > 65535) throw std::invalid_argument("link: port must be in 1..65535");
  for (double v : {s.connect_timeout, s.io_timeout, s.send_timeout, s.lock_step_timeout})
    if (!(std::isfinite(v) && v > 0.0)) throw std::invalid_argument("link: timeouts must be > 0");
  if (s.max_owed < 1) throw std::invalid_argument("link: max_owed must be >= 1");
}

RobotLink::RobotLink(const RobotProtocol& protocol, LinkSettings settings)
    : protocol_(protocol), settings_(std::move(settings)) {
  validate(settings_);
}

bool RobotLink::connect(double timeout_s, std::string& error) {
  stream_ = TcpStream::connect(settings_.host, settings_.port,
                               std::max(0.0, std::min(timeout_s, wall_deadline_ - monotonic_now())), error);
  owed_ = 0;
  if (!stream_.valid()) {
    last_error_ = error;
    return false;
  }
  ++stats_.connects;
  return true;
}

void RobotLink::disconnect(const std::string& why) {
  if (stream_.valid()) {
    ++stats_.disconnects;
    last_error_ = why;
  }
  stream_.close();
  owed_ = 0;
}

IoStatus RobotLink::send(std::string_view bytes) {
  if (!stream_.valid()) return IoStatus::kClosed;
  const IoStatus s = stream_.send_all(
      bytes, std::min(wall_deadline_,
                      monotonic_now() + (lock_step_ ? settings_.lock_step_timeout : settings_.send_timeout)));
  if (s != IoStatus::kOk) {
    // A write cut short leaves half a line on the stream: the connection is unusable.
    disconnect(s == IoStatus::kTimeout ? "send timed out (server not reading)" : "send failed: connection closed");
    return s == IoStatus::kTimeout ? IoStatus::kError : s;
  }
  return IoStatus::kOk;
}

IoStatus RobotLink::next_line(LineResult& kind, std::string_view& line, double deadline) {
  const IoStatus s = stream_.read_line(kind, line, deadline);
  if (s == IoStatus::kClosed || s == IoStatus::kError) {
    disconnect(s == IoStatus::kClosed ? "connection closed by the server" : "socket error while reading");
  }
  return s;
}

IoStatus RobotLink::read_sensors(ChannelMask channels, SensorFrame& frame) {
  frame.reset_status();
  if (!stream_.valid()) return IoStatus::kClosed;

  // 1. Whatever arrived since the last cycle answers older reads (or nothing): drop it.
  if (const IoStatus p = stream_.pump(); p == IoStatus::kError) {
    disconnect("socket error while reading");
    return IoStatus::kError;
  }
  std::string_view line;
  for (LineResult k = stream_.buffered_line(line); k != LineResult::kNone; k = stream_.buffered_line(line)) {
    ++stats_.lines;
    if (k == LineResult::kOverlong) ++stats_.overlong;
    if (owed_ > 0) {
      --owed_;
      ++stats_.late_dropped;
    } else {
      ++stats_.unsolicited;
    }
  }

  // 2. All reads in one write.
  SensorChannel order[kNumSensorChannels];
  int n_req = 0;
  std::size_t len = 0;
  for (int i = 0; i < kNumSensorChannels; ++i) {
    const auto c = static_cast<SensorChannel>(i);
    if (!(channels & channel_bit(c))) continue;
    const std::string_view req = protocol_.read_request(c);
    if (len + req.size() > tx_.size()) break;
    std::memcpy(tx_.data() + len, req.data(), req.size());
    len += req.size();
    order[n_req++] = c;
    frame.at(c) = ReplyStatus::kTimeout;
  }
  if (n_req == 0) return IoStatus::kOk;
  long skip = owed_;
  if (const IoStatus s = send(std::string_view(tx_.data(), len)); s != IoStatus::kOk) return s;
  owed_ += n_req;
  if (owed_ > settings_.max_owed) {
    disconnect("server owes " + std::to_string(owed_) + " replies (stalled or not answering reads)");
    return IoStatus::kClosed;
  }

  // 3. Replies in order until this cycle's are in or the window closes.
  const double window = monotonic_now() + (lock_step_ ? settings_.lock_step_timeout : settings_.io_timeout);
  const double deadline = std::min(window, wall_deadline_);
  int got = 0;
  while (got < n_req) {
    LineResult kind = LineResult::kNone;
    const IoStatus s = next_line(kind, line, deadline);
    if (s == IoStatus::kTimeout && lock_step_ && deadline == window) {
      disconnect("the stepped server sent no reply for " + std::to_string(settings_.lock_step_timeout) +
                 " s (lock step lost)");
      return IoStatus::kError;
    }
    if (s == IoStatus::kTimeout) break;
    if (s != IoStatus::kOk) return s;
    ++stats_.lines;
    --owed_;
    if (kind == LineResult::kOverlong) ++stats_.overlong;
    if (skip > 0) {
      --skip;
      ++stats_.late_dropped;
      continue;
    }
    const SensorChannel c = order[got++];
    frame.at(c) = kind == LineResult::kLine ? protocol_.parse_reply(c, line, frame) : ReplyStatus::kMalformed;
  }
  stats_.read_timeouts += n_req - got;
  return IoStatus::kOk;
}

IoStatus RobotLink::send_command(const RobotActuators& a) {
  const std::size_t n = protocol_.format_command(a, tx_.data(), tx_.size());
  if (n == 0) {
    ++stats_.commands_refused;
    return IoStatus::kError;
  }
  const IoStatus s = send(std::string_view(tx_.data(), n));
  if (s == IoStatus::kOk) ++stats_.commands_sent;
  return s;
}

IoStatus RobotLink::send_step(double dt) {
  const std::size_t n = protocol_.format_step(dt, tx_.data(), tx_.size());
  if (n == 0) return IoStatus::kError;
  return send(std::string_view(tx_.data(), n));
}

IoStatus RobotLink::query_clock(ServerClock& out, double timeout_s) {
  if (!stream_.valid()) return IoStatus::kClosed;
  const std::string_view req = protocol_.clock_request();
  long skip = owed_;
  if (const IoStatus s = send(req); s != IoStatus::kOk) return s;
  ++owed_;
  const double deadline = monotonic_now() + timeout_s;
  for (;;) {
    LineResult kind = LineResult::kNone;
    std::string_view line;
    const IoStatus s = next_line(kind, line, deadline);
    if (s != IoStatus::kOk) return s;
    ++stats_.lines;
    --owed_;
    if (skip > 0) {
      --skip;
      ++stats_.late_dropped;
      continue;
    }
    return kind == LineResult::kLine && protocol_.parse_clock_reply(line, out) ? IoStatus::kOk : IoStatus::kError;
  }
}

}  // namespace glidetrack
