// SPDX-License-Identifier: BSD-3-Clause
// run.json of a long command (benchmark, benchmark-merge, tune), written however it ends:
// completed, interrupted or stopped by a write error.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>

#include "glidetrack/io/json.h"
#include "glidetrack/io/run_info.h"

namespace glidetrack::app {

class RunRecord {
 public:
  /// `file` is the command's main input file; its SHA-256 is recorded.
  RunRecord(const std::string& command, const std::string& file, const std::string& integrator,
            const std::filesystem::path& out);
  Json& extra() { return info_.extra; }
  /// Writes run.json with the stop reason; returns code, or kExitFailure if run.json cannot be written.
  int finish(int code, const std::string& stop_reason, const std::string& message = "");
  /// Wall time since the record was made [s].
  double elapsed() const;

 private:
  RunInfo info_;
  std::filesystem::path out_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace glidetrack::app
