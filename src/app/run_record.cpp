// SPDX-License-Identifier: BSD-3-Clause
#include "run_record.h"

#include <iostream>

#include "command_registry.h"
#include "glidetrack/io/input_files.h"
#include "glidetrack/io/sha256.h"
#include "glidetrack/util/wall_clock.h"

namespace glidetrack::app {

RunRecord::RunRecord(const std::string& command, const std::string& file, const std::filesystem::path& out)
    : out_(out), start_(std::chrono::steady_clock::now()) {
  info_.start_unix_s = anchor_wall_clock().unix_s;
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

void RunRecord::write_before_figures(StopReason reason) {
  RunInfo now = info_;
  now.stop_reason = reason;
  now.input_files = recorded_input_files();
  now.wall_time_s = elapsed();
  try {
    write_run_info(now, (out_ / "run.json").string());
  } catch (const std::exception&) {
    // finish() writes the same file and reports the error with the command's exit code
  }
}

double RunRecord::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

namespace {

Json channel_json(const ChannelLimits& c, const char* unit) {
  return Json{{"unit", unit}, {"min", c.min}, {"max", c.max}, {"rate", c.rate}, {"time_constant", c.time_constant}};
}

}  // namespace

Json actuators_json(const ActuatorLimits& limits) {
  Json j = Json::object();
  if (limits.m0.used) j["m0"] = channel_json(limits.m0, "kg");
  if (limits.rp1.used) j["rp1"] = channel_json(limits.rp1, "m");
  if (limits.delta.used) j["delta"] = channel_json(limits.delta, "rad");
  if (limits.gamma.used) j["gamma"] = channel_json(limits.gamma, "rad");
  return j;
}

Json tank_json(const TankGeometry& tank) {
  return Json{{"length", tank.length}, {"width", tank.width}, {"depth", tank.depth}};
}

}  // namespace glidetrack::app
