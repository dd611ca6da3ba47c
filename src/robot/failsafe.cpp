// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/robot/failsafe.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace glidetrack {

const char* failsafe_reason_name(FailsafeReason r) {
  switch (r) {
    case FailsafeReason::kNone: return "none";
    case FailsafeReason::kConnectionLost: return "connection_lost";
    case FailsafeReason::kNonFiniteMeasurement: return "non_finite_measurement";
    case FailsafeReason::kSensorTimeout: return "sensor_timeout";
    case FailsafeReason::kOutsideTank: return "outside_tank";
    case FailsafeReason::kNonFiniteCommand: return "non_finite_command";
    case FailsafeReason::kSignal: return "signal";
    case FailsafeReason::kClock: return "clock";
    case FailsafeReason::kLogWrite: return "log_write";
    case FailsafeReason::kActuatorOutOfRange: return "actuator_out_of_range";
  }
  return "unknown";
}

std::vector<std::string> failsafe_reason_names() {
  std::vector<std::string> names;
  for (int code = 0; code <= static_cast<int>(FailsafeReason::kActuatorOutOfRange); ++code)
    names.emplace_back(failsafe_reason_name(static_cast<FailsafeReason>(code)));
  return names;
}

void validate(const FailsafeSettings& s) {
  if (!(std::isfinite(s.sensor_timeout) && s.sensor_timeout > 0.0))
    throw std::invalid_argument("failsafe: sensor_timeout must be > 0");
  if (!(std::isfinite(s.tank_margin) && s.tank_margin >= 0.0))
    throw std::invalid_argument("failsafe: tank_margin must be >= 0");
  if (!(std::isfinite(s.hold) && s.hold >= 0.0)) throw std::invalid_argument("failsafe: hold must be >= 0");
  const TankGeometry& g = s.tank;
  if (!(g.length > 0.0 && g.width > 0.0 && g.depth > 0.0 && std::isfinite(g.length) && std::isfinite(g.width) &&
        std::isfinite(g.depth)))
    throw std::invalid_argument("failsafe: tank sizes must be finite and > 0");
}

std::string actuator_reply_fault(const Input& u, const ActuatorLimits& limits) {
  struct Channel {
    const char* name;
    double value;
    const ChannelLimits& range;
    const char* unit;
  };
  const Channel channels[] = {{"m0", u.m0, limits.m0, "kg"}, {"rp1", u.rp1, limits.rp1, "m"},
                              {"delta", u.delta, limits.delta, "rad"}};
  for (const Channel& c : channels) {
    const double slack = kActuatorReplyTolerance * (c.range.max - c.range.min);
    if (c.value >= c.range.min - slack && c.value <= c.range.max + slack) continue;
    char buf[200];
    std::snprintf(buf, sizeof(buf), "actuator reply outside its physical range: %s = %.6g %s (range [%.6g, %.6g] %s)",
                  c.name, c.value, c.unit, c.range.min, c.range.max, c.unit);
    return buf;
  }
  return {};
}

bool estimate_in_tank(const Vector12& x, const TankGeometry& tank, double margin) {
  const double px = x[kX], py = x[kY], pz = x[kZ];
  if (!(std::isfinite(px) && std::isfinite(py) && std::isfinite(pz))) return false;
  return std::abs(px) <= 0.5 * tank.length + margin && std::abs(py) <= 0.5 * tank.width + margin &&
         pz >= -margin && pz <= tank.depth + margin;
}

FailsafeMonitor::FailsafeMonitor(FailsafeSettings settings) : settings_(settings) { validate(settings_); }

void FailsafeMonitor::start(double t) {
  last_ok_.fill(t);
  reason_ = FailsafeReason::kNone;
  t_trigger_ = 0.0;
  message_.clear();
}

FailsafeReason FailsafeMonitor::check_sensors(double t, const SensorFrame& frame) {
  for (int i = 0; i < kNumSensorChannels; ++i) {
    const auto c = static_cast<SensorChannel>(i);
    if (frame.at(c) == ReplyStatus::kOk) last_ok_[static_cast<std::size_t>(i)] = t;
  }
  for (int i = 0; i < kNumSensorChannels; ++i) {
    const auto c = static_cast<SensorChannel>(i);
    if (frame.at(c) == ReplyStatus::kNonFinite) {
      culprit_ = c;
      return FailsafeReason::kNonFiniteMeasurement;
    }
  }
  for (int i = 0; i < kNumSensorChannels; ++i) {
    const auto c = static_cast<SensorChannel>(i);
    if (!(settings_.required & channel_bit(c))) continue;
    // A relative tolerance keeps a gap of exactly the timeout on a 0.1 s grid from firing
    // on rounding (3.4 - 2.9 need not be 0.5 in binary).
    if (t - last_ok_[static_cast<std::size_t>(i)] > settings_.sensor_timeout * (1.0 + 1e-9)) {
      culprit_ = c;
      return FailsafeReason::kSensorTimeout;
    }
  }
  return FailsafeReason::kNone;
}

FailsafeReason FailsafeMonitor::check_estimate(const Vector12& x_hat) const {
  for (int i = 0; i < 12; ++i)
    if (!std::isfinite(x_hat[i])) return FailsafeReason::kOutsideTank;
  return estimate_in_tank(x_hat, settings_.tank, settings_.tank_margin) ? FailsafeReason::kNone
                                                                         : FailsafeReason::kOutsideTank;
}

FailsafeReason FailsafeMonitor::check_command(const Input& u) {
  return std::isfinite(u.m0) && std::isfinite(u.rp1) && std::isfinite(u.delta) ? FailsafeReason::kNone
                                                                                 : FailsafeReason::kNonFiniteCommand;
}

void FailsafeMonitor::trigger(FailsafeReason r, double t, const std::string& message) {
  if (active() || r == FailsafeReason::kNone) return;
  reason_ = r;
  t_trigger_ = t;
  message_ = message;
}

std::string describe_sensor_failsafe(FailsafeReason r, const FailsafeMonitor& m, double t, const SensorFrame& frame) {
  const SensorChannel c = m.culprit();
  char buf[200];
  if (r == FailsafeReason::kNonFiniteMeasurement) {
    std::snprintf(buf, sizeof(buf), "non-finite %s measurement", channel_name(c));
  } else if (r == FailsafeReason::kSensorTimeout) {
    std::snprintf(buf, sizeof(buf), "no valid %s reply for %.3f s (timeout %.3f s; last reply: %s)", channel_name(c),
                  t - m.last_ok(c), m.settings().sensor_timeout, reply_status_name(frame.at(c)));
  } else {
    std::snprintf(buf, sizeof(buf), "%s", failsafe_reason_name(r));
  }
  return buf;
}

}  // namespace glidetrack
