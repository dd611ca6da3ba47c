// SPDX-License-Identifier: BSD-3-Clause
// Failsafe of the robot runtime (docs/robot.md, "Failsafe").
//
// Triggers, checked every cycle in this order:
//   connection_lost         the server closed the connection, a socket error, or no connection
//   non_finite_measurement  a reply of the expected shape holding NaN or infinity
//   sensor_timeout          no valid reply of a required channel for longer than sensor_timeout
//   outside_tank            the state estimate is non-finite or leaves the tank (plus a margin)
//   non_finite_command      the controller returned NaN or infinity
//   signal                  SIGINT or SIGTERM
//   clock                   the runtime's clock is implausible (stalled, jumping, absurd); the run
//                           ends at once, as for a signal
//   log_write               the log cannot be written (disk full, I/O error); the run ends at once
//   actuator_out_of_range   an actuator position reply outside the actuator's physical range
// The first trigger latches. From then on the runtime commands safe_input() (actuator_wiring.h:
// m0 at its minimum -- positive buoyancy, the robot surfaces -- with rp1 and delta centred),
// keeps reading and logging, tries to reconnect within its limits, and ends after `hold`.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "glidetrack/estimation/tank.h"
#include "glidetrack/model/actuator_limits.h"
#include "glidetrack/model/state.h"
#include "glidetrack/robot/sensor_frame.h"

namespace glidetrack {

enum class FailsafeReason : int {
  kNone = 0,
  kConnectionLost = 1,
  kNonFiniteMeasurement = 2,
  kSensorTimeout = 3,
  kOutsideTank = 4,
  kNonFiniteCommand = 5,
  kSignal = 6,
  kClock = 7,
  kLogWrite = 8,
  kActuatorOutOfRange = 9,
};

/// "none", "connection_lost", "non_finite_measurement", "sensor_timeout", "outside_tank",
/// "non_finite_command", "signal", "clock", "log_write", "actuator_out_of_range".
const char* failsafe_reason_name(FailsafeReason r);
/// The name of every code, in code order (index = code): what a log's failsafe column means.
std::vector<std::string> failsafe_reason_names();

struct FailsafeSettings {
  double sensor_timeout = 0.5;  ///< longest gap between valid replies of a required channel [s], > 0
  ChannelMask required = channel_bit(SensorChannel::kDepth) | channel_bit(SensorChannel::kAttitude) |
                         channel_bit(SensorChannel::kRates);
  TankGeometry tank;            ///< water volume (estimation/tank.h frame)
  double tank_margin = 0.25;    ///< how far the estimate may stray outside the water [m], >= 0
  double hold = 3.0;            ///< safe state kept (and logged) after a trigger before the run ends [s], >= 0
};

/// Throws std::invalid_argument on a non-positive timeout or tank size, negative margin or hold.
void validate(const FailsafeSettings& s);

/// True if the position of x is finite and inside the tank grown by margin on every side
/// (above the surface included: z >= -margin).
bool estimate_in_tank(const Vector12& x, const TankGeometry& tank, double margin);

/// Widest excursion of a reported actuator position outside its physical range, as a fraction
/// of the range: room for the rounding of the reply (a percentage to two decimals, a servo angle
/// to a tenth of a degree), far below any fault (a tail at 12.57 rad).
inline constexpr double kActuatorReplyTolerance = 0.01;

/// Empty if the reported inputs u lie inside limits (each channel widened by
/// kActuatorReplyTolerance of its range, rolling mass ignored), else which channel is outside,
/// its value and its range.
std::string actuator_reply_fault(const Input& u, const ActuatorLimits& limits);

/// Tracks when each channel last replied validly and latches the first trigger.
class FailsafeMonitor {
 public:
  explicit FailsafeMonitor(FailsafeSettings settings);

  /// Starts a run at t [s]: clears the latch, and every channel counts as fresh.
  void start(double t);

  /// Checks one cycle's replies read at time t [s]: non-finite values, then staleness of the
  /// required channels. Returns the reason (kNone if all is well); does not latch.
  FailsafeReason check_sensors(double t, const SensorFrame& frame);
  /// kOutsideTank if the estimate is non-finite or out of the tank.
  FailsafeReason check_estimate(const Vector12& x_hat) const;
  /// kNonFiniteCommand if any channel is non-finite.
  static FailsafeReason check_command(const Input& u);

  /// Latches the reason at time t with a message saying why (only the first call counts).
  void trigger(FailsafeReason r, double t, const std::string& message);

  bool active() const { return reason_ != FailsafeReason::kNone; }
  FailsafeReason reason() const { return reason_; }
  double trigger_time() const { return t_trigger_; }
  const std::string& message() const { return message_; }
  /// Time of the last valid reply of a channel [s].
  double last_ok(SensorChannel c) const { return last_ok_[static_cast<std::size_t>(c)]; }
  /// The channel that made check_sensors() report a problem last.
  SensorChannel culprit() const { return culprit_; }
  const FailsafeSettings& settings() const { return settings_; }

 private:
  FailsafeSettings settings_;
  std::array<double, kNumSensorChannels> last_ok_{};
  FailsafeReason reason_ = FailsafeReason::kNone;
  double t_trigger_ = 0.0;
  std::string message_;
  SensorChannel culprit_ = SensorChannel::kDepth;
};

/// The message of a sensor-side trigger, e.g. "no valid depth reply for 0.52 s (last: timeout)".
std::string describe_sensor_failsafe(FailsafeReason r, const FailsafeMonitor& m, double t, const SensorFrame& frame);

}  // namespace glidetrack
