// SPDX-License-Identifier: BSD-3-Clause
// Guidance and mission files (simulation/mission_file.h): the shipped files read and hold the
// setup of examples/mission_compare.cpp, every setting of a law is declared once in its schema,
// and every bad value is reported at the key that set it, with its line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "glidetrack/io/param_reader.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/simulation/mission_file.h"
#include "glidetrack/simulation/mission_report.h"
#include "glidetrack/util/constants.h"
#include "support/param_schema_checks.h"

using namespace glidetrack;

namespace {

const std::string kSource = GLIDETRACK_SOURCE_DIR;

std::vector<std::string> yaml_files(const std::string& folder) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/config/" + folder))
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

const PathFollowerConfig& law(const MissionFile& f, const std::string& name) {
  for (const PathFollowerConfig& c : f.laws)
    if (c.name == name) return c;
  throw std::runtime_error("no law " + name);
}

// A mission file with absolute paths (parsed text resolves paths against ".").
std::string mission_text(const std::string& vehicle = "seawing") {
  return "vehicle: " + kSource + "/config/vehicles/" + vehicle + ".yaml\n" +   // line 1
         "guidance: " + kSource + "/config/guidance/" + vehicle + ".yaml\n" +  // 2
         "integration: {method: rk4, step: 0.05}\n"                            // 3
         "control_period: 0.1\n"                                               // 4
         "start: {x: 0, y: 0, z: 5, psi: 0, speed: 0.2}\n"                     // 5
         "current: {velocity: [0, 0.1, 0]}\n"                                  // 6
         "mission:\n"                                                          // 7
         "  speed: 0.4\n"                                                      // 8
         "  waypoints: [[0, 0], [1000, 0], [1000, 1000]]\n"                    // 9
         "  depth: {yoyo: {min: 5, max: 100, glide_angle: 0.5236}}\n"          // 10
         "  switching: {rule: radius, radius: 100}\n"                          // 11
         "  time_limit: 20000\n";                                              // 12
}

// The text with lines `line` to `through` (1-based; 0: `line` alone) replaced by `with`.
std::string replace_line(const std::string& text, int line, const std::string& with, int through = 0) {
  std::size_t from = 0;
  for (int i = 1; i < line; ++i) from = text.find('\n', from) + 1;
  std::size_t to = text.find('\n', from);
  for (int i = line; i < through; ++i) to = text.find('\n', to + 1);
  return text.substr(0, from) + with + text.substr(to);
}

}  // namespace

TEST(MissionFile, EveryShippedMissionAndGuidanceFileReads) {
  // Given every shipped mission file, when it is read, then it names laws and a mission
  const std::vector<std::string> missions = yaml_files("missions");
  ASSERT_GE(missions.size(), 3u);
  for (const std::string& path : missions) {
    SCOPED_TRACE(path);
    const MissionFile f = load_mission_file(path);
    EXPECT_FALSE(f.laws.empty());
    EXPECT_GE(f.mission.waypoints.size(), 2u);
    EXPECT_EQ(f.sim.duration, f.mission.time_limit);
  }
  // and every guidance file reads all its laws, in file order
  for (const std::string& path : yaml_files("guidance")) {
    SCOPED_TRACE(path);
    // config/guidance/<vehicle>.yaml, or <vehicle>_<what>.yaml (seawing_ablations.yaml)
    const std::string stem = std::filesystem::path(path).stem().string();
    const std::string vehicle = stem.substr(0, stem.find('_'));
    const VehicleParams vp = load_vehicle_file(kSource + "/config/vehicles/" + vehicle + ".yaml");
    const std::vector<PathFollowerConfig> laws = read_guidance_file(ConfigNode::load_file(path), {}, vp.actuators);
    ASSERT_FALSE(laws.empty());
    EXPECT_EQ(laws[0].name, "alos");
    if (stem != vehicle) continue;  // an ablation file holds the laws it compares
    ASSERT_EQ(laws.size(), 5u);
    EXPECT_EQ(laws[4].name, "tracking");
    EXPECT_EQ(laws[4].law, GuidanceLaw::kTracking);
  }
}

TEST(MissionFile, TheShippedSquaresAreThreeLegsRoundASquare) {
  // Given the square of the Miniglider and Seawing's (examples/mission_compare.cpp flies them, L = 1 m and 20 m)
  for (const auto& [name, L] : {std::pair<std::string, double>{"miniglider", 1.0}, {"seawing", 20.0}}) {
    SCOPED_TRACE(name);
    const MissionFile f = load_mission_file(kSource + "/config/missions/" + name + "_square.yaml");
    const Mission& m = f.mission;
    // Then the mission is three legs of 50 L, with the example's band, speed and current
    ASSERT_EQ(m.waypoints.size(), 4u);
    EXPECT_EQ(m.waypoints[1], Eigen::Vector3d(50 * L, 0, 0));
    EXPECT_EQ(m.waypoints[3], Eigen::Vector3d(0, 50 * L, 0));
    EXPECT_EQ(m.depth, MissionDepth::kYoyo);
    EXPECT_DOUBLE_EQ(m.glide_angle, (L == 1.0 ? 40.0 : 30.0) * kRadPerDeg);
    EXPECT_EQ(m.switch_radius, L == 1.0 ? 0.5 : 100.0);
    EXPECT_EQ(f.x0[kZ], m.depth_min);
    EXPECT_EQ(f.x0[kV1], 0.5 * m.speed);
    EXPECT_EQ(f.current.mean, Eigen::Vector3d(0, L == 1.0 ? 0.01 : 0.1, 0));
    EXPECT_EQ(f.sim.dt, 0.05);
    EXPECT_EQ(f.sim.control_period, 0.1);
    // and every law of the guidance file flies it
    ASSERT_EQ(f.laws.size(), 5u);
    EXPECT_EQ(law(f, "tracking").controller.name, "recommended");
  }
}

TEST(GuidanceSchema, EveryMemberOfEveryGuidanceStructIsDeclared) {
  test::expect_every_member_declared<LosGains>("LosGains");
  test::expect_every_member_declared<ReferenceFilterGains>("ReferenceFilterGains");
  test::expect_every_member_declared<AutopilotGains>("AutopilotGains");
  test::expect_every_member_declared<CourseGains>("CourseGains");
  test::expect_every_member_declared<SpeedAssignment>("SpeedAssignment");
  test::expect_every_member_declared<PathFollowerConfig>("PathFollowerConfig");
}

TEST(GuidanceFile, EachBlockIsReadOnlyWithTheLawsThatUseIt) {
  const std::string head = "kind: guidance\nguidance:\n  g:\n";
  auto read = [&](const std::string& law) {
    return read_guidance_file(ConfigNode::parse(head + law, "g.yaml"), {}, ActuatorLimits::paper());
  };
  // Given ALOS with a course block (the backstepping law's), then the error is at that key
  const std::string alos =
      "    law: alos\n    los: {delta_h: 1, delta_v: 1}\n    filter: {frequency: 0.2}\n"
      "    autopilot: {pitch_frequency: 0.3, k_psi: 0.1, heading_distance: 1}\n";
  EXPECT_EQ(read(alos)[0].law, GuidanceLaw::kAlos);
  try {
    read(alos + "    course: {delta_h: 1, delta_v: 1, k_course: 0.05}\n");
    FAIL() << "a course block under law: alos was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "guidance.g.course");
    EXPECT_EQ(e.line(), 8);
    EXPECT_NE(e.expectation().find("law: backstepping"), std::string::npos) << e.what();
  }
  // Given the backstepping law without its course block, then the missing block is named
  try {
    read("    law: backstepping\n    autopilot: {pitch_frequency: 0.3, k_psi: 0.1, heading_distance: 1}\n");
    FAIL() << "a backstepping law without course was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "guidance.g.course");
  }
  // Given a tracking law with a preset but no controllers file, then the preset is refused
  try {
    read("    law: tracking\n    preset: recommended\n");
    FAIL() << "a preset without a controllers file was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "guidance.g.preset");
    EXPECT_EQ(e.line(), 5);
  }
  // Given ALOS with a preset, then the preset is refused
  try {
    read(alos + "    preset: recommended\n");
    FAIL() << "a preset under law: alos was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "guidance.g.preset");
  }
}

namespace {

struct BadMission {
  const char* what;
  int line;              // replaced line of mission_text()
  const char* with;      // its new text
  const char* key;       // expected key path
  int error_line;        // expected line
  const char* fragment;  // in the expectation
  int through = 0;       // last replaced line (0: `line` alone)
};

void PrintTo(const BadMission& c, std::ostream* os) { *os << c.what; }

// "a leg shorter than the switch radius" -> "ALegShorterThanTheSwitchRadius"
std::string case_name(const ::testing::TestParamInfo<BadMission>& info) {
  std::string name;
  bool up = true;
  for (const char* p = info.param.what; *p; ++p) {
    const char ch = *p;
    if (std::isalnum(static_cast<unsigned char>(ch))) {
      name += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(ch))) : ch;
      up = false;
    } else {
      up = true;
    }
  }
  return name;
}

}  // namespace

class BadMissionFile : public ::testing::TestWithParam<BadMission> {};

TEST_P(BadMissionFile, IsRefusedAtTheKeyThatSetIt) {
  const BadMission& c = GetParam();
  const std::string text = replace_line(mission_text(), c.line, c.with, c.through);
  try {
    read_mission_file(ConfigNode::parse(text, "m.yaml"));
    FAIL() << c.what << ": accepted\n" << text;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "m.yaml");
    EXPECT_EQ(e.key_path(), c.key) << e.what();
    EXPECT_EQ(e.line(), c.error_line) << e.what();
    EXPECT_NE(e.expectation().find(c.fragment), std::string::npos) << e.what();
    EXPECT_EQ(e.expectation().rfind("expected", 0), 0u) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadMissionFile,
    ::testing::Values(
        BadMission{"a leg shorter than the switch radius", 9, "  waypoints: [[0, 0], [1000, 0], [1000, 50]]",
                   "mission.waypoints[2]", 9, "longer than mission.switching.radius = 100 m"},
        BadMission{"two waypoints at one place", 9, "  waypoints: [[0, 0], [0, 0], [1000, 1000]]",
                   "mission.waypoints[1]", 9, "apart from mission.waypoints[0]"},
        BadMission{"rows of different widths", 9, "  waypoints: [[0, 0], [1000, 0, 20], [1000, 1000]]",
                   "mission.waypoints[1]", 9, "a row of 2 numbers [x, y]"},
        BadMission{"2-D rows with depth: waypoints", 10, "  depth: waypoints", "mission.depth", 10, "rows [x, y, z]"},
        BadMission{"3-D rows with a yo-yo", 9, "  waypoints: [[0, 0, 5], [1000, 0, 50], [1000, 1000, 5]]",
                   "mission.depth", 10, "depth: waypoints"},
        BadMission{"a 3-D waypoint above the surface", 9,
                   "  waypoints: [[0, 0, 5], [1000, 0, -3], [1000, 1000, 5]]\n  depth: waypoints",
                   "mission.waypoints[1][2]", 9, "z >= 0", 10},
        BadMission{"one waypoint", 9, "  waypoints: [[0, 0]]", "mission.waypoints", 9, "at least 2 waypoints"},
        BadMission{"a negative speed", 8, "  speed: -0.4", "mission.speed", 8, "speed > 0"},
        BadMission{"a zero switch radius", 11, "  switching: {rule: radius, radius: 0}", "mission.switching.radius", 11,
                   "switch radius > 0"},
        BadMission{"an unknown switching rule", 11, "  switching: {rule: circle, radius: 100}",
                   "mission.switching.rule", 11, "normal_plane"},
        BadMission{"a vertical glide", 10, "  depth: {yoyo: {min: 5, max: 100, glide_angle: 1.6}}",
                   "mission.depth.yoyo.glide_angle", 10, "(0, pi/2)"},
        BadMission{"a glide Seawing cannot fly", 10, "  depth: {yoyo: {min: 5, max: 100, glide_angle: 1.5}}",
                   "mission.depth.yoyo.glide_angle", 10, "glides the vehicle can fly"},
        BadMission{"a band upside down", 10, "  depth: {yoyo: {min: 50, max: 10, glide_angle: 0.5}}",
                   "mission.depth.yoyo.max", 10, "greater than min = 50 m"},
        BadMission{"a loiter of no radius", 12, "  time_limit: 20000\n  loiter: {radius: 0, duration: 60}",
                   "mission.loiter.radius", 13, "loiter radius > 0"},
        BadMission{
            "a loiter band after a yo-yo", 12,
            "  time_limit: 20000\n  loiter: {radius: 150, duration: 60, yoyo: {min: 5, max: 9, glide_angle: 0.5}}",
            "mission.loiter.yoyo", 13, "expected no yoyo"},
        BadMission{"a time limit of no whole control periods", 12, "  time_limit: 20000.05", "mission.time_limit", 12,
                   "whole number of control periods"},
        BadMission{"a negative progress window", 12, "  time_limit: 20000\n  progress_window: -1",
                   "mission.progress_window", 13, "progress window >= 0"},
        BadMission{"an unknown mission key", 12, "  time_limit: 20000\n  speeed: 1", "mission.speeed", 13,
                   "unknown key"},
        BadMission{"a current with dopri5", 3, "integration: {method: dopri5, step: 0.05}", "current", 6, "needs rk4"},
        BadMission{"a start above the surface", 5, "start: {x: 0, y: 0, z: -1, psi: 0, speed: 0.2}", "start.z", 5,
                   ">= 0"}),
    case_name);

TEST(MissionFile, LawsNamedByTheMissionAreCheckedAtItsKey) {
  // Given a mission that names a law its guidance file lacks, then the error is at laws[1]
  const std::string text = replace_line(mission_text(), 4, "control_period: 0.1\nlaws: [alos, bogus]");
  try {
    read_mission_file(ConfigNode::parse(text, "m.yaml"));
    FAIL() << "an unknown law was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "laws[1]");
    EXPECT_EQ(e.line(), 5);
    EXPECT_NE(e.expectation().find("alos, ilos, backstepping, path_parameter, tracking"), std::string::npos)
        << e.what();
  }
  // and the laws it names are flown in its order
  const std::string two = replace_line(mission_text(), 4, "control_period: 0.1\nlaws: [tracking, alos]");
  const MissionFile f = read_mission_file(ConfigNode::parse(two, "m.yaml"));
  ASSERT_EQ(f.laws.size(), 2u);
  EXPECT_EQ(f.laws[0].name, "tracking");
  EXPECT_EQ(f.laws[1].name, "alos");
  // while every law of the guidance file stays at hand (for --law) and is checked against the mission
  EXPECT_EQ(f.guidance_laws.size(), 5u);
}

TEST(MissionReport, MetricsCsvHasOneColumnPerFieldAndOneRowPerLaw) {
  // Given two runs on a vehicle with a rolling mass
  const ActuatorLimits limits = load_vehicle_file(kSource + "/config/vehicles/seawing.yaml").actuators;
  MissionLawRun a{"alos", GuidanceLaw::kAlos, {}};
  a.result.reason = StopReason::kMissionComplete;
  a.result.metrics.rms_cross = 0.1;
  a.result.message = "mission complete, at last";
  MissionLawRun b{"tracking", GuidanceLaw::kTracking, {}};
  b.result.reason = StopReason::kInfeasible;
  b.result.metrics.infeasible_reason = "leg 0: \"no\" progress";
  const std::string csv = mission_metrics_csv({a, b}, limits);
  // Then the header names gamma's use (not delta's) and every row has every column
  const std::vector<std::string> columns = mission_metrics_columns(limits);
  EXPECT_NE(std::find(columns.begin(), columns.end(), "gamma_at_limit"), columns.end());
  EXPECT_EQ(std::find(columns.begin(), columns.end(), "delta_at_limit"), columns.end());
  EXPECT_NE(csv.find("\nalos,alos,mission_complete,0.1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",\"leg 0: \"\"no\"\" progress\","), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
}
