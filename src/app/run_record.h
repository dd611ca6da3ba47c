// SPDX-License-Identifier: BSD-3-Clause
// run.json of a command that runs something (simulate, study, identify, benchmark,
// benchmark-merge, tune, run-robot), written however it ends: completed, interrupted, stopped
// by a non-finite state, a write error, or the robot's failsafe.
//
// A command whose logs have input columns records the vehicle's actuators in it (`actuators`,
// actuators_json) and an experiment its tank (`tank`): the figure scripts draw the command
// panels at those ranges and in units that suit them, for any vehicle.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>

#include "glidetrack/estimation/tank.h"
#include "glidetrack/io/json.h"
#include "glidetrack/io/run_info.h"
#include "glidetrack/model/actuator_limits.h"

namespace glidetrack::app {

class RunRecord {
 public:
  /// `file` is the command's main input file; its SHA-256 is recorded. run.json goes to `out`.
  /// The record's start time (run.json's start_time_utc and start_unix_s) is now.
  RunRecord(const std::string& command, const std::string& file, const std::filesystem::path& out);
  /// The record's fields (integrator, control steps, t_end) and the command's own (extra).
  RunInfo& info() { return info_; }
  Json& extra() { return info_.extra; }
  /// Writes run.json with the stop reason, the wall time and every file read since the record
  /// was made; returns code, or kExitFailure if run.json cannot be written.
  int finish(int code, StopReason reason, const std::string& message = "");
  /// Writes run.json as the run stands, stopped for `reason` with the wall time so far, for the
  /// figure scripts a command runs before it finishes (they read the actuators from it);
  /// finish() writes it again. A failure to write is left for finish() to report.
  void write_before_figures(StopReason reason);
  /// Wall time since the record was made [s].
  double elapsed() const;

 private:
  RunInfo info_;
  std::filesystem::path out_;
  std::chrono::steady_clock::time_point start_;
};

/// run.json's `actuators`: each input the vehicle has, in the order m0, rp1, delta, gamma, as
/// {unit, min, max, rate, time_constant} in SI units (kg, m, rad; rate per second, null for
/// none; time constant in s).
Json actuators_json(const ActuatorLimits& limits);

/// run.json's `tank`: the water volume of an experiment's tank, {length, width, depth} [m]
/// (estimation/tank.h: x in [-length/2, length/2], y in [-width/2, width/2], z in [0, depth]).
Json tank_json(const TankGeometry& tank);

}  // namespace glidetrack::app
