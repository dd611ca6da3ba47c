// SPDX-License-Identifier: BSD-3-Clause
// run.json of a command that runs something (simulate, study, identify, benchmark,
// benchmark-merge, tune, run-robot), written however it ends: completed, interrupted, stopped
// by a non-finite state, a write error, or the robot's failsafe.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>

#include "glidetrack/io/json.h"
#include "glidetrack/io/run_info.h"

namespace glidetrack::app {

class RunRecord {
 public:
  /// `file` is the command's main input file; its SHA-256 is recorded. run.json goes to `out`.
  RunRecord(const std::string& command, const std::string& file, const std::filesystem::path& out);
  /// The record's fields (integrator, control steps, t_end) and the command's own (extra).
  RunInfo& info() { return info_; }
  Json& extra() { return info_.extra; }
  /// Writes run.json with the stop reason, the wall time and every file read since the record
  /// was made; returns code, or kExitFailure if run.json cannot be written.
  int finish(int code, StopReason reason, const std::string& message = "");
  /// Wall time since the record was made [s].
  double elapsed() const;

 private:
  RunInfo info_;
  std::filesystem::path out_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace glidetrack::app
