// SPDX-License-Identifier: BSD-3-Clause
// The library's folders are layers, and includes point down only (the README's "Layout"):
//   app -> simulation, identification, robot -> loop, guidance -> control, estimation, references -> io
//       -> integration, actuators -> model, optimization;   util is used by any layer and uses none.
// loop/ holds the two pieces every loop is made of (the plant simulator and the control cycle),
// the simulation loop and the log layout; simulation/, identification/ and robot/ compose them.
// Code that a lower layer needs belongs in that lower layer. Folders of one layer are siblings
// and use each other only where the architecture orders them (a control law reads reference
// samples): two siblings that include each other, or one composition built on another, are a
// knot that can no longer be built, tested or replaced apart. Files stay short enough to read
// as one idea. The checks read every header and source file of the library and the CLI.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

const std::map<std::string, int>& layer_of() {
  static const std::map<std::string, int> layers = {
      {"util", -1},       {"model", 0},          {"optimization", 0}, {"actuators", 1},
      {"integration", 1}, {"io", 2},             {"references", 3},   {"control", 3},
      {"estimation", 3},  {"loop", 4},           {"guidance", 4},           {"simulation", 5},   {"identification", 5},
      {"robot", 5},       {"app", 6},
  };
  return layers;
}

// Includes that point up today, each a known item of work: the steady-glide solver checks a
// glide against the actuator limits, and the scenario reader builds the simulation settings.
const std::set<std::string> kKnownUpward = {
    "model/steady_glide.h -> actuators/actuators.h",
    "io/scenario_file.h -> loop/input_schedule.h",
    "io/scenario_file.h -> loop/simulation_settings.h",
};

// The order of siblings that the architecture itself sets: "from -> to" lets any file of
// `from` include any header of `to`, both folders of one layer.
const std::set<std::string> kSiblingOrder = {
    "control -> references",  // a law is computed on a reference sample (control/controller.h)
};

// Sideways includes that tie siblings together today, each a known item of work (none: the
// identification replays its logs and the robot runtime logs through loop/).
const std::set<std::string> kKnownSideways = {};

// Source files over kMaxLines today, each a known item of work (none).
constexpr long kMaxLines = 700;
const std::set<std::string> kKnownLong = {};

struct Edge {
  std::string from_file, from_layer, to_file, to_layer;
  // "folder/file -> folder/header", the form of the lists above.
  std::string name() const { return from_file + " -> " + to_file; }
};

const std::filesystem::path& source_dir() {
  static const std::filesystem::path src(GLIDETRACK_SOURCE_DIR);
  return src;
}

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

// Every include of a glidetrack header from the library's headers and sources and the CLI.
std::vector<Edge> all_includes() {
  std::vector<Edge> edges = includes_under(source_dir() / "include" / "glidetrack", "");
  for (const Edge& e : includes_under(source_dir() / "src", "")) edges.push_back(e);
  return edges;
}

bool is_sideways(const Edge& e) {
  const auto from = layer_of().find(e.from_layer), to = layer_of().find(e.to_layer);
  return from != layer_of().end() && to != layer_of().end() && from->second >= 0 && e.from_layer != e.to_layer &&
         from->second == to->second;
}

// A cycle of folders through `edges` ("a -> b -> a"), or "" if they form none.
std::string folder_cycle(const std::map<std::string, std::set<std::string>>& edges) {
  std::map<std::string, int> state;  // 0 unseen, 1 on the path, 2 done
  std::vector<std::string> path;
  std::string cycle;
  std::function<bool(const std::string&)> visit = [&](const std::string& f) {
    state[f] = 1;
    path.push_back(f);
    const auto out = edges.find(f);
    if (out != edges.end())
      for (const std::string& g : out->second) {
        if (state[g] == 1) {
          for (auto it = std::find(path.begin(), path.end(), g); it != path.end(); ++it) cycle += *it + " -> ";
          cycle += g;
          return true;
        }
        if (state[g] == 0 && visit(g)) return true;
      }
    path.pop_back();
    state[f] = 2;
    return false;
  };
  for (const auto& [f, out] : edges)
    if (state[f] == 0 && visit(f)) return cycle;
  return "";
}

}  // namespace

TEST(Layers, EveryIncludePointsDownOrSideways) {
  const std::vector<Edge> edges = all_includes();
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
    EXPECT_TRUE(kKnownUpward.count(e.name()))
        << e.name() << " points up (" << e.from_layer << " is below " << e.to_layer << ")";
  }
  EXPECT_GT(checked, 100);
}

TEST(Layers, SidewaysIncludesTieNoSiblingsIntoAKnot) {
  // Given every include between two folders of one layer,
  // when it is not along the order the architecture sets for those siblings,
  // then it is one of today's known exceptions; a new one fails, naming its file.
  const std::vector<Edge> edges = all_includes();
  std::set<std::string> seen;
  int sideways = 0;
  for (const Edge& e : edges) {
    if (!is_sideways(e)) continue;
    ++sideways;
    if (kSiblingOrder.count(e.from_layer + " -> " + e.to_layer)) continue;
    seen.insert(e.name());
    EXPECT_TRUE(kKnownSideways.count(e.name()))
        << e.name() << " ties the sibling folders " << e.from_layer << " and " << e.to_layer
        << " (layer " << layer_of().at(e.from_layer) << ") into a knot: move what both need down a layer";
  }
  EXPECT_GT(sideways, 0) << "the scan found no include between siblings, not even control -> references";
  // A known exception that is gone is struck from the list, so the list only shrinks.
  for (const std::string& known : kKnownSideways)
    EXPECT_TRUE(seen.count(known)) << known << " no longer exists: strike it from kKnownSideways";

  // The order of siblings joins folders of one layer and is a partial order: it has no cycle.
  std::map<std::string, std::set<std::string>> order;
  for (const std::string& o : kSiblingOrder) {
    const std::string from = o.substr(0, o.find(" -> ")), to = o.substr(o.find(" -> ") + 4);
    ASSERT_TRUE(layer_of().count(from) && layer_of().count(to)) << o;
    EXPECT_EQ(layer_of().at(from), layer_of().at(to)) << o << " joins folders of different layers";
    order[from].insert(to);
  }
  EXPECT_EQ(folder_cycle(order), "") << "the order of siblings has a cycle";

  // With the known exceptions left out, no folder reaches itself through the includes.
  std::map<std::string, std::set<std::string>> folders;
  for (const Edge& e : edges)
    if (e.from_layer != e.to_layer && !kKnownUpward.count(e.name()) && !kKnownSideways.count(e.name()))
      folders[e.from_layer].insert(e.to_layer);
  EXPECT_EQ(folder_cycle(folders), "") << "the folders depend on each other in a cycle";
}

TEST(Layers, NoSourceFileIsOver700Lines) {
  // One idea, one file: a file this long holds several, and the next reader cannot see its shape.
  std::set<std::string> seen;
  long files = 0;
  for (const char* root : {"src", "include", "python/src"}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(source_dir() / root)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || !(ext == ".cpp" || ext == ".h" || ext == ".hpp" || ext == ".py")) continue;
      ++files;
      std::ifstream f(entry.path());
      long lines = 0;
      for (std::string line; std::getline(f, line);) ++lines;
      const std::string rel = std::filesystem::relative(entry.path(), source_dir()).generic_string();
      if (lines <= kMaxLines) continue;
      seen.insert(rel);
      EXPECT_TRUE(kKnownLong.count(rel)) << rel << " has " << lines << " lines, more than " << kMaxLines
                                         << ": split it by responsibility";
    }
  }
  EXPECT_GT(files, 100) << "the file scan found too little";
  for (const std::string& known : kKnownLong)
    EXPECT_TRUE(seen.count(known)) << known << " is no longer over " << kMaxLines << " lines: strike it from kKnownLong";
}

TEST(Layers, ParameterNamingLivesInTheModel) {
  // The perturbed plant of the simulation layer and the identification both name vehicle
  // parameters; the naming is the model's.
  EXPECT_TRUE(std::filesystem::exists(source_dir() / "include/glidetrack/model/vehicle_parameters.h"));
  EXPECT_FALSE(std::filesystem::exists(source_dir() / "include/glidetrack/identification/vehicle_parameters.h"));
  for (const Edge& e : all_includes()) {
    if (e.from_layer != "simulation") continue;
    EXPECT_NE(e.to_layer, "identification") << e.from_file << " includes " << e.to_file;
  }
}

TEST(Layers, TheParticleSwarmSitsBelowItsUsers) {
  // Identification and the benchmark's tuning both run the swarm; it knows only a cost of a
  // vector, so it lives in optimization/, which includes util alone.
  EXPECT_TRUE(std::filesystem::exists(source_dir() / "include/glidetrack/optimization/pso.h"));
  EXPECT_FALSE(std::filesystem::exists(source_dir() / "include/glidetrack/identification/pso.h"));
  int from_optimization = 0;
  for (const Edge& e : all_includes()) {
    if (e.from_layer != "optimization") continue;
    ++from_optimization;
    EXPECT_TRUE(e.to_layer == "optimization" || e.to_layer == "util") << e.name();
  }
  EXPECT_GT(from_optimization, 0);
}
