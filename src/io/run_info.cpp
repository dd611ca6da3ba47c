#include "glidetrack/io/run_info.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#ifndef GLIDETRACK_VERSION
#error "GLIDETRACK_VERSION must be defined by the build"
#endif

namespace glidetrack {

const char* library_version() { return GLIDETRACK_VERSION; }

std::string json_string(const std::string& text) {
  std::string s = "\"";
  for (char c : text) {
    switch (c) {
      case '"': s += "\\\""; break;
      case '\\': s += "\\\\"; break;
      case '\n': s += "\\n"; break;
      case '\t': s += "\\t"; break;
      case '\r': s += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char esc[8];
          std::snprintf(esc, sizeof esc, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          s += esc;
        } else {
          s += c;
        }
    }
  }
  return s + "\"";
}

namespace {
std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";  // JSON has no NaN or infinity
  char s[32];
  const auto end = std::to_chars(s, s + sizeof s, v).ptr;  // shortest exact form
  return std::string(s, end);
}
}  // namespace

std::string run_info_json(const RunInfo& info) {
  std::vector<std::pair<std::string, std::string>> fields;  // key, JSON value
  fields.emplace_back("command", json_string(info.command));
  std::string args = "[";
  for (std::size_t i = 0; i < info.arguments.size(); ++i) args += (i ? ", " : "") + json_string(info.arguments[i]);
  fields.emplace_back("arguments", args + "]");
  fields.emplace_back("scenario", json_string(info.scenario));
  fields.emplace_back("scenario_sha256", json_string(info.scenario_sha256));
  fields.emplace_back("version", json_string(info.version));
  fields.emplace_back("wall_time_s", json_number(info.wall_time_s));
  fields.emplace_back("integrator", json_string(info.integrator));
  fields.emplace_back("control_steps", std::to_string(info.control_steps));
  fields.emplace_back("integration_steps", info.integration_steps >= 0 ? std::to_string(info.integration_steps) : "null");
  fields.emplace_back("t_end", json_number(info.t_end));
  fields.emplace_back("stop_reason", json_string(info.stop_reason));
  fields.emplace_back("message", json_string(info.message));
  for (const auto& [k, v] : info.extra_strings) fields.emplace_back(k, json_string(v));
  for (const auto& [k, v] : info.extra_numbers) fields.emplace_back(k, json_number(v));
  std::string out = "{\n";
  for (std::size_t i = 0; i < fields.size(); ++i) {
    out += "  " + json_string(fields[i].first) + ": " + fields[i].second;
    out += i + 1 < fields.size() ? ",\n" : "\n";
  }
  return out + "}\n";
}

void write_run_info(const RunInfo& info, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot open " + path + " for writing");
  out << run_info_json(info);
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace glidetrack
