// SPDX-License-Identifier: BSD-3-Clause
// The channels of live telemetry (docs/robot.md, "Live view"): a log's columns grouped into
// messages, each with a topic, a schema name and a JSON Schema, and a row encoded as one JSON
// message per channel. A channel is there when the log has all its columns, so the runtime's
// log (the estimate, the reference, the command, ...) and the simulated robot's plant log (the
// truth, under a topic prefix) both map onto it.
//
//   <prefix>/pose        foxglove.PoseInFrame: position (NED, frame "ned") and attitude as a
//                        quaternion from the ZYX Euler angles (phi, theta, psi)
//   <prefix>/state       glidetrack.State: t and the 12 states [m, rad, m/s, rad/s] (+ the
//                        filter's sigma_* and dead_reckoning when logged)
//   /reference           glidetrack.Reference: x_d, y_d, z_d, theta_d and the tracking errors
//   /command             glidetrack.Command: m0_cmd, rp1_cmd, delta_cmd [kg, m, rad], the
//                        controller's own output and whether it was sent
//   <prefix>/actuators   glidetrack.Actuators: achieved m0, rp1, delta, the robot's units, and
//                        the actuator limits
//   /measurements        glidetrack.Measurements: the sensor replies and their status
//   /failsafe            glidetrack.Failsafe: the failsafe code and its name
//   /link                glidetrack.Link: connected and replies owed
//   /timing              glidetrack.Timing: t_wall, lateness, compute time, overrun, skipped
// Events go on /events as foxglove.Log.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "glidetrack/model/actuator_limits.h"

namespace glidetrack {

struct TelemetryChannel {
  std::string topic;
  std::string schema_name;
  std::string schema;                 ///< JSON Schema (draft 2020-12) of the message
  std::vector<std::size_t> columns;   ///< row indices of the message's fields
  std::vector<std::string> fields;    ///< their names in the message
  enum class Kind { kFields, kPose, kFailsafe } kind = Kind::kFields;
};

class TelemetryChannels {
 public:
  /// The channels the columns hold. prefix goes before the state, pose and actuator topics
  /// ("" for the runtime's estimate, "/truth" for the simulated plant). limits are written
  /// into every actuators message.
  TelemetryChannels(const std::vector<std::string>& columns, const std::string& prefix,
                    const ActuatorLimits& limits);

  const std::vector<TelemetryChannel>& channels() const { return channels_; }
  /// The events channel's index in channels() (a foxglove.Log, not from columns).
  std::size_t events() const { return events_; }
  /// Index of the column named name, or -1.
  long column(const std::string& name) const;

  /// The message of channel i for a row, replacing out. stamp_ns is the message's time.
  void encode(std::size_t i, const double* row, std::uint64_t stamp_ns, std::string& out) const;
  /// An events message (foxglove.Log) of text at stamp_ns, replacing out.
  void encode_event(const std::string& text, std::uint64_t stamp_ns, std::string& out) const;

 private:
  std::vector<std::string> names_;
  std::vector<TelemetryChannel> channels_;
  std::size_t events_ = 0;
  std::string limits_json_;
};

}  // namespace glidetrack
