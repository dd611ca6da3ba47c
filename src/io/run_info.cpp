// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/io/run_info.h"

#include "glidetrack/util/wall_clock.h"

namespace glidetrack {

const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::kCompleted: return "completed";
    case StopReason::kNonFinite: return "non_finite";
    case StopReason::kInterrupted: return "interrupted";
    case StopReason::kWriteError: return "write_error";
    case StopReason::kFailsafe: return "failsafe";
    case StopReason::kClock: return "clock";
    case StopReason::kNoConnection: return "no_connection";
    case StopReason::kMissionComplete: return "mission_complete";
    case StopReason::kInfeasible: return "infeasible";
  }
  return "unknown";
}

Json run_info_json(const RunInfo& info) {
  const BuildInfo& build = build_info();
  Json j = Json::object();
  j["command"] = info.command;
  j["arguments"] = info.arguments;
  j["scenario"] = info.scenario;
  j["scenario_sha256"] = info.scenario_sha256;
  j["version"] = build.version;
  j["git_commit"] = build.git_commit;
  j["build_type"] = build.build_type;
  j["compiler"] = build.compiler;
  if (info.start_unix_s) {
    j["start_time_utc"] = utc_iso8601(*info.start_unix_s);
    j["start_unix_s"] = *info.start_unix_s;
  }
  j["wall_time_s"] = info.wall_time_s;
  if (!info.integrator.empty()) j["integrator"] = info.integrator;
  if (info.control_steps) j["control_steps"] = *info.control_steps;
  if (info.integration_steps || info.control_steps) j["integration_steps"] = info.integration_steps ? Json(*info.integration_steps) : Json();
  if (info.t_end) j["t_end"] = *info.t_end;
  j["stop_reason"] = to_string(info.stop_reason);
  j["message"] = info.message;
  Json files = Json::array();
  for (const InputFile& f : info.input_files) files.push_back({{"path", f.path}, {"sha256", f.sha256}, {"bytes", f.bytes}});
  j["input_files"] = std::move(files);
  for (const auto& [key, value] : info.extra.items()) j[key] = value;
  return j;
}

void write_run_info(const RunInfo& info, const std::string& path) { write_json_file(path, run_info_json(info)); }

}  // namespace glidetrack
