// SPDX-License-Identifier: BSD-3-Clause
// run.json: the record written next to every log, so a result can be traced to the exact
// command, input bytes and build that produced it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "glidetrack/io/input_files.h"
#include "glidetrack/io/json.h"
#include "glidetrack/io/stop_reason.h"
#include "glidetrack/version.h"

namespace glidetrack {

struct RunInfo {
  std::string command;                 ///< sub-command, e.g. "simulate"
  std::vector<std::string> arguments;  ///< the full command line, argv[0] first
  std::string scenario;                ///< the main input file as given (scenario, study, run or config file)
  std::string scenario_sha256;         ///< SHA-256 of its bytes (hex)
  /// When the run started: Unix time [s since 1970-01-01T00:00:00Z, UTC], written as
  /// start_unix_s and as start_time_utc in ISO 8601 ("2026-12-22T10:15:03.123Z"); not written
  /// when unset.
  std::optional<double> start_unix_s;
  double wall_time_s = 0.0;            ///< wall-clock time of the run [s]
  std::string integrator;              ///< "rk4" or "dopri5"; not written when empty
  std::optional<long> control_steps;   ///< logged samples (one per control step); not written when unset
  std::optional<long> integration_steps;  ///< fixed integration steps taken; null when not counted
  std::optional<double> t_end;         ///< time of the last logged sample [s]; not written when unset
  StopReason stop_reason = StopReason::kCompleted;  ///< written by its name (stop_reason.h)
  std::string message;                 ///< why the run stopped early; empty otherwise
  /// Every file the process read (io/input_files.h), taken when the RunInfo is made.
  std::vector<InputFile> input_files = recorded_input_files();
  /// Further fields of the command, written after the above in insertion order.
  Json extra = Json::object();
};

/// The run.json document of info. Besides the fields of RunInfo it holds the library
/// version, the git commit, build type and compiler of this build (version.h).
Json run_info_json(const RunInfo& info);

/// Writes run_info_json(info) to path. Throws std::runtime_error naming path if it cannot.
void write_run_info(const RunInfo& info, const std::string& path);

}  // namespace glidetrack
