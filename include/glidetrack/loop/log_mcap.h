// SPDX-License-Identifier: BSD-3-Clause
// A log's rows as MCAP messages (to a file, io/mcap_writer.h, or to live clients,
// robot/telemetry_server.h, through io/message_sink.h), for Foxglove and PlotJuggler: one channel
// per group of columns of the log layout (loop/log_layout.h), JSON-encoded (message encoding
// "json"), each with a JSON Schema (schema encoding "jsonschema"). The channels a log gets
// follow from its columns, so any log -- simulate, a study's run, a mission, the robot
// runtime's, sim-robot's plant.csv -- and a live recorder holding the layout of its rows give
// the same channels for the same columns:
//
//   topic           schema                columns
//   state           glidetrack.State      x y z phi theta psi v1 v2 v3 w1 w2 w3 (the plant's state)
//   state/pose      foxglove.PoseInFrame  x y z and the attitude phi theta psi as a quaternion, frame "ned"
//   estimate        glidetrack.Estimate   x_hat .. w3_hat (the robot runtime: x .. w3), sigma_*,
//                                         dead_reckoning, time_since_tag
//   estimate/pose   foxglove.PoseInFrame  as state/pose, of the estimate
//   reference       glidetrack.Reference  x_d y_d z_d theta_d s_ref and the errors e_rho e_z e_theta xi e_psi euler_limit
//   command         glidetrack.Command    m0_cmd rp1_cmd delta_cmd gamma_cmd, ctrl_*, the robot's mass_pct
//                                         pump_pct servo_deg (and sim-robot's *_cmd of them), sent
//   actuators       glidetrack.Actuators  m0 rp1 delta gamma as achieved
//   failsafe        glidetrack.Failsafe   failsafe (the code), its name as `reason`, connected, owed
//   measurements    glidetrack.Measurements  meas_*, st_*, imu_*, depth_meas, tag_count, tag_*
//   timing          glidetrack.Timing     t_clock t_wall late compute overrun skipped
//   log             glidetrack.LogColumns every other column
//
// Each topic is the settings' prefix, then '/' and the name above ("/state", or
// "/linear/proposed/state" for a study's run). A channel exists where the log has its columns
// (state and estimate need all twelve of theirs, reference x_d, y_d and z_d, failsafe its
// code; the others any one). Messages other than the poses are flat: {"timestamp": {"sec",
// "nsec"}, "t": time since the start [s], then each column under its log name}, in SI units
// and radians as the log holds them (docs/scenarios.md, "log.csv"). A value that is not a
// number (NaN: no valid reply, the controller did not run) is JSON's null, and the schemas
// allow it. No column is left out: those no other channel takes go to "log".
//
// Frames: positions are in the inertial frame NED ("ned"; the tank frame of estimation/tank.h
// for the robot), attitudes the body (FRD) in it. write_ned_frame() gives Foxglove's 3D panel
// the frame "ned" below a frame "world" that is ENU (x east, y north, z up), so depth is drawn
// downward.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "glidetrack/io/message_sink.h"

namespace glidetrack {

struct LogMcapSettings {
  /// Prefix of every topic: "" for one run, e.g. "/linear/proposed" for a study's run.
  std::string prefix;
  /// The robot runtime logs its state estimate in the state columns (x .. w3): they then feed
  /// "estimate" and "estimate/pose", and no "state".
  bool state_is_estimate = false;
  /// The name of each failsafe code (robot/failsafe.h's failsafe_reason_name(code)), for the
  /// failsafe channel's `reason`; a code without a name is "unknown".
  std::vector<std::string> failsafe_names;
};

/// The channels of one log in one MCAP file.
class LogMcap {
 public:
  /// Adds the channels that `columns` (the log's header, in order) feed to `writer`, with
  /// their schemas (shared by channels of identical schema). std::invalid_argument if a column
  /// name is empty or repeated.
  LogMcap(MessageSink& writer, const std::vector<std::string>& columns, LogMcapSettings settings = {});

  /// One message on every channel for one row of n == columns.size() values, at log and
  /// publish time log_time [ns]. Allocates nothing once its text buffer has grown to the
  /// longest message; LogWriteError if the writer fails.
  void write_row(const double* row, std::size_t n, std::uint64_t log_time);

  /// The topics added, in order.
  const std::vector<std::string>& topics() const { return topics_; }
  /// The channel id of each topic, in the order of topics().
  const std::vector<std::uint16_t>& channel_ids() const { return ids_; }

 private:
  struct Field {
    std::string key;  // ,"name":
    std::size_t column = 0;
  };
  struct Flat {
    std::uint16_t id = 0;
    std::vector<Field> fields;
    std::size_t failsafe_field = static_cast<std::size_t>(-1);  // the field after which `reason` follows
  };
  struct Pose {
    std::uint16_t id = 0;
    std::array<std::size_t, 6> at{};  // x y z phi theta psi
  };
  void add_flat(const std::string& name, const std::string& schema, const std::string& description,
                const std::vector<std::size_t>& columns);
  void add_pose(const std::string& name, const std::array<std::size_t, 6>& at);

  MessageSink& writer_;
  LogMcapSettings settings_;
  std::vector<std::string> columns_;
  std::size_t n_columns_ = 0;
  std::size_t t_column_ = static_cast<std::size_t>(-1);
  std::vector<Flat> flat_;
  std::vector<Pose> poses_;
  std::vector<std::string> topics_;
  std::vector<std::uint16_t> ids_;
  std::string text_;  // the message being written, reused
};

/// Foxglove's log levels (foxglove.Log).
enum class McapLogLevel : int { kDebug = 1, kInfo = 2, kWarning = 3, kError = 4, kFatal = 5 };

/// A channel of foxglove.Log messages, "<prefix>/events": a run's events (events.log) as
/// Foxglove's Log panel shows them.
class McapEvents {
 public:
  McapEvents(MessageSink& writer, const std::string& prefix);
  /// One event at log_time [ns]: its text, level, the process that wrote it (`name`, e.g.
  /// "run-robot") and where it came from (file and line; "" and 0 for a live event).
  void write(std::uint64_t log_time, McapLogLevel level, std::string_view text, std::string_view name,
             std::string_view file, long line);
  const std::string& topic() const { return topic_; }

 private:
  MessageSink& writer_;
  std::uint16_t id_ = 0;
  std::string topic_;
  std::string text_;
};

/// Adds the channel "/tf" (foxglove.FrameTransform) and writes on it, at log_time [ns], the
/// frame "ned" in the frame "world" (ENU): the rotation taking NED to ENU, (x, y, z) ->
/// (y, x, -z). Returns the channel id.
std::uint16_t write_ned_frame(MessageSink& writer, std::uint64_t log_time);

}  // namespace glidetrack
