// SPDX-License-Identifier: BSD-3-Clause
// One loop: the plant is integrated in one place only, the plant simulator
// (loop/plant_simulator.cpp), and every driver -- simulations, studies, the benchmark, tuning,
// the simulated robot, the Python module -- goes through it. The check reads every source and
// header of the library, the CLI and the Python module, comments left out.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace {

struct Call {
  std::string file;
  int line;
  std::string text;
};

// Lines of code (outside // comments) that call one of `functions`.
std::vector<Call> calls_under(const std::filesystem::path& root, const std::string& prefix,
                              const std::vector<std::string>& functions) {
  std::vector<Call> out;
  std::string alternatives;
  for (const std::string& f : functions) alternatives += (alternatives.empty() ? "" : "|") + f;
  const std::regex call("\\b(" + alternatives + ")\\s*\\(");
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = entry.path().extension().string();
    if (ext != ".cpp" && ext != ".h") continue;
    std::ifstream in(entry.path());
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      const std::string code = line.substr(0, line.find("//"));
      if (std::regex_search(code, call))
        out.push_back({prefix + std::filesystem::relative(entry.path(), root).generic_string(), n, line});
    }
  }
  return out;
}

}  // namespace

TEST(OneLoop, ThePlantIsIntegratedInThePlantSimulatorOnly) {
  // Given every source of the library, the CLI and the Python module
  const std::filesystem::path src = GLIDETRACK_SOURCE_DIR;
  const std::vector<std::string> integrators = {"rk4_plant_step", "integrate_dopri5"};
  std::vector<Call> calls = calls_under(src / "src", "src/", integrators);
  for (const Call& c : calls_under(src / "include", "include/", integrators)) calls.push_back(c);
  for (const Call& c : calls_under(src / "python" / "src", "python/src/", integrators)) calls.push_back(c);
  // Then the plant's integrators are called by the plant simulator alone (their own definitions
  // and declarations in integration/ aside)
  int in_simulator = 0;
  for (const Call& c : calls) {
    if (c.file.rfind("src/integration/", 0) == 0 || c.file.rfind("include/glidetrack/integration/", 0) == 0) continue;
    if (c.file == "src/loop/plant_simulator.cpp") {
      ++in_simulator;
      continue;
    }
    ADD_FAILURE() << c.file << ":" << c.line << " integrates the plant outside loop/plant_simulator.cpp: " << c.text;
  }
  // And the simulator does integrate it (the scan sees the calls it should)
  EXPECT_GE(in_simulator, 2);
}

TEST(OneLoop, NoDriverFillsALogRowByPosition) {
  // Given every source of the library, the CLI and the Python module
  const std::filesystem::path src = GLIDETRACK_SOURCE_DIR;
  // Then no log row is written through an offset into the base columns: rows are filled by the
  // indices each piece got for its named columns (loop/log_layout.h)
  const std::regex by_position("kBaseLogColumns|fill_base_row|row\\[[0-9]+ *\\+");
  for (const char* dir : {"src", "include", "python/src"}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(src / dir)) {
      if (!entry.is_regular_file()) continue;
      std::ifstream in(entry.path());
      std::string line;
      int n = 0;
      while (std::getline(in, line)) {
        ++n;
        if (std::regex_search(line.substr(0, line.find("//")), by_position))
          ADD_FAILURE() << entry.path().generic_string() << ":" << n << " fills a log row by position: " << line;
      }
    }
  }
}
