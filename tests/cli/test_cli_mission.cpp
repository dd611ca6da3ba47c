// SPDX-License-Identifier: BSD-3-Clause
// `glidetrack mission`: a shipped mission flown by one law on a short time limit writes a log
// that parses, metrics.csv with every metric, metrics.md and run.json with the law's stop
// reason; --law names a law of the mission; bad input exits 2 naming the file, key and line.
#include <gtest/gtest.h>

#include <regex>

#include "cli_run.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/simulation/mission_report.h"
#include "glidetrack/simulation/mission_run.h"

using namespace glidetrack::testing_cli;

namespace {

const std::string kSource = GLIDETRACK_SOURCE_DIR;

// config/missions/<name>.yaml with its paths absolute and the time limit `time_limit` [s].
std::string short_mission(const std::string& name, const std::string& time_limit) {
  std::string text = read_text(kSource + "/config/missions/" + name + ".yaml");
  text = std::regex_replace(text, std::regex("\\.\\./"), kSource + "/config/");
  return std::regex_replace(text, std::regex("time_limit: [0-9]+"), "time_limit: " + time_limit);
}

std::vector<std::string> header_of(const std::string& csv) {
  std::vector<std::string> out;
  std::string cell;
  for (char c : csv.substr(0, csv.find('\n'))) {
    if (c == ',')
      out.push_back(cell), cell.clear();
    else
      cell += c;
  }
  out.push_back(cell);
  return out;
}

}  // namespace

TEST(MissionCli, OneLawOnAShortTimeLimitWritesItsLogMetricsAndRecord) {
  // Given the Miniglider's square with a time limit of 300 s, flown by ALOS alone
  TempDir dir;
  write_text(dir.file("square.yaml"), short_mission("miniglider_square", "300"));
  const CliResult r =
      run_cli({"mission", dir.file("square.yaml"), "--out", dir.file("out"), "--law", "alos", "--no-plots"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("alos: completed at t = 300 s"), std::string::npos) << r.out;

  // Then the log parses, with the mission's columns, one row per control step
  const glidetrack::ActuatorLimits limits =
      glidetrack::load_vehicle_file(kSource + "/config/vehicles/miniglider.yaml").actuators;
  const std::vector<std::string> columns =
      glidetrack::mission_log_layout(limits, glidetrack::GuidanceLaw::kAlos).names();
  const glidetrack::CsvTable log = glidetrack::read_csv(dir.file("out/alos/log.csv"), columns);
  EXPECT_EQ(log.header, columns);
  EXPECT_EQ(log.rows.size(), 3001u);
  EXPECT_DOUBLE_EQ(log.rows.back()[static_cast<std::size_t>(log.column("t"))], 300.0);

  // and metrics.csv has every metric of the Miniglider's inputs (a tail: delta) for the one law
  const std::string csv = read_text(dir.file("out/metrics.csv"));
  EXPECT_EQ(header_of(csv), glidetrack::mission_metrics_columns(limits));
  for (const char* c :
       {"rms_cross", "max_vertical", "time_to_finish", "pump_travel", "m0_at_limit", "rp1_travel_per_min",
        "delta_at_limit", "delta_travel_per_min", "feasible_a_priori", "feasible", "infeasible_reason"}) {
    const auto h = header_of(csv);
    EXPECT_NE(std::find(h.begin(), h.end(), c), h.end()) << c;
  }
  EXPECT_NE(csv.find("\nalos,alos,completed,"), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2) << csv;
  const glidetrack::CsvTable metrics =
      glidetrack::read_csv(dir.file("out/metrics.csv"), {"rms_cross", "time", "reached"});
  ASSERT_EQ(metrics.rows.size(), 1u);
  EXPECT_EQ(metrics.rows[0][1], 300.0);
  EXPECT_NE(read_text(dir.file("out/metrics.md")).find("| alos | completed |"), std::string::npos);

  // and run.json records the law's stop reason and the mission's waypoints
  const std::string run = read_text(dir.file("out/run.json"));
  EXPECT_NE(run.find("\"command\": \"mission\""), std::string::npos) << run;
  EXPECT_TRUE(std::regex_search(run, std::regex("\"law\": \"alos\",[^}]*\"stop_reason\": \"completed\""))) << run;
  EXPECT_NE(run.find("\"waypoints\""), std::string::npos) << run;
  EXPECT_NE(run.find("\"stop_reason\": \"completed\""), std::string::npos) << run;
}

TEST(MissionCli, LawIsALawOfTheMissionAndBadInputExits2) {
  TempDir dir;
  write_text(dir.file("square.yaml"), short_mission("miniglider_square", "10"));
  // Given --law naming no law of the mission, then exit 2 naming the option and the laws
  const CliResult bogus =
      run_cli({"mission", dir.file("square.yaml"), "--out", dir.file("out"), "--law", "bogus", "--no-plots"}, dir);
  EXPECT_EQ(bogus.exit_code, 2);
  EXPECT_NE(bogus.err.find("--law"), std::string::npos) << bogus.err;
  EXPECT_NE(bogus.err.find("alos, ilos, backstepping, path_parameter, tracking"), std::string::npos) << bogus.err;
  // Given a mission whose last leg is shorter than the switch radius, then exit 2 with file, line and key
  std::string text = short_mission("miniglider_square", "10");
  text = std::regex_replace(text, std::regex("\\[0, 50\\]\\]"), "[49.8, 50]]");
  write_text(dir.file("short_leg.yaml"), text);
  const CliResult leg = run_cli({"mission", dir.file("short_leg.yaml"), "--out", dir.file("out2"), "--no-plots"}, dir);
  EXPECT_EQ(leg.exit_code, 2);
  const std::string where = dir.file("short_leg.yaml") + ":" + std::to_string(line_of(text, "waypoints:")) +
                            ": mission.waypoints[3]: expected a leg longer than mission.switching.radius";
  EXPECT_NE(leg.err.find(where), std::string::npos) << leg.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out2")));
}
