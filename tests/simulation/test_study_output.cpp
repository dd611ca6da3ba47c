// SPDX-License-Identifier: BSD-3-Clause
// What a study writes for runs that went wrong: names are refused where they would leave the
// output folder, non-finite metrics become null, and a run that stopped before its first
// sample shows no errors rather than zero errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "glidetrack/io/config_reader.h"
#include "glidetrack/io/json.h"
#include "glidetrack/simulation/study.h"

using namespace glidetrack;

namespace {

StudyRun run_with(const std::string& trajectory, const std::string& controller, const TrackingMetrics& m, bool done) {
  StudyRun r;
  r.trajectory = trajectory;
  r.controller = controller;
  r.result.metrics = m;
  r.result.run.reason = done ? StopReason::kCompleted : StopReason::kNonFinite;
  return r;
}

}  // namespace

TEST(StudyOutput, ARunWithoutSamplesHasNoErrorsRatherThanZeroErrors) {
  const TrackingMetrics m = TrackingMetricsAccumulator().result();
  EXPECT_EQ(m.samples, 0);
  EXPECT_TRUE(std::isnan(m.e_z));
  EXPECT_TRUE(std::isnan(m.e_rho));
  EXPECT_TRUE(std::isnan(m.e_theta));
  EXPECT_TRUE(std::isnan(m.xi));
  EXPECT_TRUE(std::isnan(m.final_e_rho));
}

TEST(StudyOutput, NonFiniteMetricsAreNullInRmsJsonAndNamedInTheTable) {
  // Given a run without samples (NaN errors) and one with infinite errors,
  // when the study writes rms.json and its table,
  // then JSON holds null for both, and the table reads n/a for the first and inf for the second
  // (util/format.h), never a number.
  TrackingMetrics inf;
  inf.e_z = inf.e_rho = inf.e_theta = inf.xi = std::numeric_limits<double>::infinity();
  inf.samples = 10;
  const std::vector<StudyRun> runs = {run_with("linear", "proposed", TrackingMetricsAccumulator().result(), false),
                                      run_with("linear", "pid", inf, false)};
  const std::string json = json_text(rms_json(runs));
  EXPECT_EQ(json.find("inf"), std::string::npos) << json;
  EXPECT_EQ(json.find("nan"), std::string::npos) << json;
  EXPECT_NE(json.find("\"e_z\": null"), std::string::npos) << json;
  SimulationStudy study;
  study.name = "s";
  study.trajectories.emplace_back("linear", nullptr);
  const std::string table = table_markdown(study, runs);
  EXPECT_EQ(table.find("0.0000"), std::string::npos) << table;
  for (const char* m : {"e_z", "e_rho", "e_theta", "xi"})
    EXPECT_NE(table.find(std::string("| ") + m + " | n/a | inf |"), std::string::npos) << m << "\n" << table;
}

TEST(StudyOutput, ANameThatWouldLeaveTheOutputFolderIsRefusedAtItsKey) {
  const ConfigNode root = ConfigNode::parse("trajectories:\n  ../../../x: {type: linear_glide}\n  ok-1.b_2: {}\n",
                                            "s.yaml");
  const ConfigNode t = root.at("trajectories");
  try {
    require_folder_name(t.at("../../../x"), "../../../x", "a trajectory name");
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key_path(), "trajectories.../../../x");
  }
  EXPECT_NO_THROW(require_folder_name(t.at("ok-1.b_2"), "ok-1.b_2", "a trajectory name"));
  for (const char* bad : {"", ".hidden", "a/b", "lin\"ear", "a b"})
    EXPECT_THROW(require_folder_name(t, bad, "a name"), ConfigError) << bad;
}
