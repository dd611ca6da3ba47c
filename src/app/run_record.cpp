// SPDX-License-Identifier: BSD-3-Clause
#include "run_record.h"

#include <iostream>

#include "command_registry.h"
#include "glidetrack/io/input_files.h"
#include "glidetrack/io/sha256.h"

namespace glidetrack::app {

RunRecord::RunRecord(const std::string& command, const std::string& file, const std::filesystem::path& out)
    : out_(out), start_(std::chrono::steady_clock::now()) {
  info_.command = command;
  info_.arguments = command_line();
  info_.scenario = file;
  info_.scenario_sha256 = sha256_file_hex(file);
}

int RunRecord::finish(int code, StopReason reason, const std::string& message) {
  info_.stop_reason = reason;
  info_.message = message;
  info_.input_files = recorded_input_files();  // the files read since the record was made too
  info_.wall_time_s = elapsed();
  try {
    write_run_info(info_, (out_ / "run.json").string());
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    if (code == kExitOk) code = kExitFailure;
  }
  return code;
}

double RunRecord::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace glidetrack::app
