// run.json: the record written next to every log, so a result can be traced to the exact
// command, input bytes and library that produced it.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace glidetrack {

/// The version of the glidetrack library (GLIDETRACK_VERSION at build time).
const char* library_version();

struct RunInfo {
  std::string command;                 ///< sub-command, e.g. "simulate"
  std::vector<std::string> arguments;  ///< the full command line, argv[0] first
  std::string scenario;                ///< scenario file as given
  std::string scenario_sha256;         ///< SHA-256 of the scenario file bytes (hex)
  std::string version = library_version();
  double wall_time_s = 0.0;            ///< wall-clock time of the run [s]
  std::string integrator;              ///< "rk4" or "dopri5"
  long control_steps = 0;              ///< logged samples (one per control step)
  long integration_steps = -1;         ///< fixed integration steps taken; -1 when not counted
  double t_end = 0.0;                  ///< time of the last logged sample [s]
  std::string stop_reason;             ///< "completed" or "non_finite"
  std::string message;                 ///< why the run stopped early; empty otherwise
  /// Further fields for other commands, written as JSON strings / numbers after the above.
  std::vector<std::pair<std::string, std::string>> extra_strings;
  std::vector<std::pair<std::string, double>> extra_numbers;
};

/// The JSON text of info (an object, one key per line, keys in the order of RunInfo).
std::string run_info_json(const RunInfo& info);

/// Writes run_info_json(info) to path. Throws std::runtime_error if it cannot.
void write_run_info(const RunInfo& info, const std::string& path);

/// JSON string literal of text (quotes and escapes included).
std::string json_string(const std::string& text);

}  // namespace glidetrack
