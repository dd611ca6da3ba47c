// SPDX-License-Identifier: BSD-3-Clause
// The shipped benchmark file, read with edits: the benchmark tests' starting point.
#pragma once

#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "glidetrack/io/config_reader.h"
#include "glidetrack/simulation/benchmark_spec.h"

namespace glidetrack::test {

inline std::string source_path(const std::string& rel) { return std::string(GLIDETRACK_SOURCE_DIR) + "/" + rel; }

// The shipped benchmark file, with its relative paths made absolute and `edit` applied.
inline std::string benchmark_text(const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  std::string text =
      read_input_file(source_path("config/benchmarks/tracking.yaml"), kMaxConfigFileBytes, "a benchmark file");
  text = std::regex_replace(text, std::regex("\\.\\./"), source_path("config/"));
  for (const auto& [from, to] : edits) text = std::regex_replace(text, std::regex(from), to);
  return text;
}

inline BenchmarkSpec spec_with(const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  return read_benchmark(ConfigNode::parse(benchmark_text(edits), "tracking.yaml"));
}

}  // namespace glidetrack::test
