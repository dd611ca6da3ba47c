// SPDX-License-Identifier: BSD-3-Clause
// The library's folders are layers, and includes point down only (docs/notation.md and the
// README map them):
//   app -> simulation, identification, robot -> control, estimation, references -> io
//       -> integration, actuators -> model, optimization;   util is used by any layer and uses none.
// Code that a lower layer needs belongs in that lower layer. The check reads every header and
// source file of the library and the CLI.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

namespace {

const std::map<std::string, int>& layer_of() {
  static const std::map<std::string, int> layers = {
      {"util", -1},       {"model", 0},         {"optimization", 0}, {"actuators", 1},  {"integration", 1},
      {"io", 2},          {"references", 3},    {"control", 3},    {"estimation", 3},
      {"simulation", 4},  {"identification", 4}, {"robot", 4},     {"app", 5},
  };
  return layers;
}

// Includes that point up today, each a known item of work: the steady-glide solver checks a
// glide against the actuator limits, and the scenario reader builds the simulation settings.
const std::set<std::string> kKnownUpward = {
    "model/steady_glide.h -> actuators/actuators.h",
    "io/scenario_file.h -> simulation/input_schedule.h",
    "io/scenario_file.h -> simulation/simulation.h",
};

struct Edge {
  std::string from_file, from_layer, to_file, to_layer;
};

std::vector<Edge> includes_under(const std::filesystem::path& root, const std::string& prefix) {
  std::vector<Edge> out;
  const std::regex inc("^#include \"glidetrack/([a-z_]+)/([a-z_0-9]+\\.h)\"");
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string rel = std::filesystem::relative(entry.path(), root).generic_string();
    const std::string layer = rel.substr(0, rel.find('/'));
    std::ifstream f(entry.path());
    std::string line;
    std::smatch m;
    while (std::getline(f, line))
      if (std::regex_search(line, m, inc))
        out.push_back({prefix + rel, layer, m[1].str() + "/" + m[2].str(), m[1].str()});
  }
  return out;
}

}  // namespace

TEST(Layers, EveryIncludePointsDownOrSideways) {
  const std::filesystem::path src = std::filesystem::path(GLIDETRACK_SOURCE_DIR);
  std::vector<Edge> edges = includes_under(src / "include" / "glidetrack", "");
  for (const Edge& e : includes_under(src / "src", "")) edges.push_back(e);
  ASSERT_GT(edges.size(), 100u) << "the include scan found too little";
  int checked = 0;
  for (const Edge& e : edges) {
    const auto from = layer_of().find(e.from_layer), to = layer_of().find(e.to_layer);
    ASSERT_NE(from, layer_of().end()) << e.from_file << ": folder " << e.from_layer << " has no layer";
    ASSERT_NE(to, layer_of().end()) << e.from_file << " includes " << e.to_file << " of a folder with no layer";
    ++checked;
    if (from->second < 0) {
      EXPECT_EQ(e.to_layer, "util") << e.from_file << ": util/ must include no other layer, found " << e.to_file;
      continue;
    }
    if (to->second <= from->second) continue;
    const std::string file = e.from_file.substr(e.from_file.find('/') + 1);
    const std::string edge = e.from_layer + "/" + file + " -> " + e.to_file;
    EXPECT_TRUE(kKnownUpward.count(edge)) << edge << " points up (" << e.from_layer << " is below " << e.to_layer << ")";
  }
  EXPECT_GT(checked, 100);
}

TEST(Layers, ParameterNamingLivesInTheModel) {
  // The perturbed plant of the simulation layer and the identification both name vehicle
  // parameters; the naming is the model's.
  const std::filesystem::path src = std::filesystem::path(GLIDETRACK_SOURCE_DIR);
  EXPECT_TRUE(std::filesystem::exists(src / "include/glidetrack/model/vehicle_parameters.h"));
  EXPECT_FALSE(std::filesystem::exists(src / "include/glidetrack/identification/vehicle_parameters.h"));
  for (const Edge& e : includes_under(src / "src" / "simulation", "simulation/"))
    EXPECT_NE(e.to_layer, "identification") << e.from_file << " includes " << e.to_file;
}
