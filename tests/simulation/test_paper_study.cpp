// SPDX-License-Identifier: BSD-3-Clause
// Regression of the simulation study of Sec. 4 (config/studies/paper_simulation.yaml):
// the acceptance ratios, convergence, finiteness and byte-identical logs whatever the
// number of threads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "glidetrack/simulation/study.h"

using namespace glidetrack;

namespace {

const SimulationStudy& paper_study() {
  static const SimulationStudy s =
      read_simulation_study(ConfigNode::load_file(std::string(GLIDETRACK_SOURCE_DIR) + "/config/studies/paper_simulation.yaml"));
  return s;
}

const std::map<std::string, TrackingMetrics>& metrics_of(const std::string& traj) {
  static std::map<std::string, std::map<std::string, TrackingMetrics>> cache;
  if (cache.empty()) {
    for (const StudyRun& r : run_study(paper_study(), "", 2)) {
      EXPECT_EQ(r.result.run.reason, StopReason::kCompleted) << r.trajectory << "/" << r.controller;
      cache[r.trajectory][r.controller] = r.result.metrics;
    }
  }
  return cache[traj];
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace

TEST(PaperStudy, ProposedBeatsBaselineAndPidOnTheLinearGlide) {
  const auto& m = metrics_of("linear");
  const double ratio = m.at("proposed").e_rho / std::min(m.at("baseline").e_rho, m.at("pid").e_rho);
  EXPECT_LE(ratio, 0.70);
  EXPECT_LT(m.at("proposed").final_e_rho, 0.3);
}

TEST(PaperStudy, ProposedBeatsBaselineAndPidOnTheSawtooth) {
  const auto& m = metrics_of("sawtooth");
  const double ratio = m.at("proposed").e_rho / std::min(m.at("baseline").e_rho, m.at("pid").e_rho);
  EXPECT_LE(ratio, 0.85);
}

TEST(PaperStudy, EveryRunStaysFiniteAndTracksDepth) {
  for (const char* traj : {"linear", "sawtooth"}) {
    for (const auto& [name, m] : metrics_of(traj)) {
      EXPECT_TRUE(std::isfinite(m.e_rho) && std::isfinite(m.e_z) && std::isfinite(m.e_theta) && std::isfinite(m.xi))
          << traj << "/" << name;
      EXPECT_EQ(m.samples, 60001) << traj << "/" << name;
    }
  }
}

TEST(PaperStudy, RegressionAgainstRecordedRmsValues) {
  // Recorded with `glidetrack study config/studies/paper_simulation.yaml`; 2 % tolerance
  // absorbs compiler and floating-point differences, not behaviour changes.
  const std::map<std::string, std::map<std::string, double>> e_rho = {
      {"linear",
       {{"proposed", 1.5639}, {"baseline", 3.5282}, {"pid", 3.0980}, {"proposed_sideslip", 1.5551},
        {"baseline_sideslip", 3.5374}}},
      {"sawtooth",
       {{"proposed", 0.3374}, {"baseline", 0.6926}, {"pid", 0.7526}, {"proposed_sideslip", 0.4161},
        {"baseline_sideslip", 1.3553}}}};
  for (const auto& [traj, row] : e_rho)
    for (const auto& [ctl, v] : row) EXPECT_NEAR(metrics_of(traj).at(ctl).e_rho, v, 0.02 * v) << traj << "/" << ctl;
}

TEST(PaperStudy, LogsAreByteIdenticalWhateverTheThreadCount) {
  SimulationStudy s = paper_study();
  s.run.sim.duration = 60.0;
  const auto base = std::filesystem::temp_directory_path() / "glidetrack_study_determinism";
  std::filesystem::remove_all(base);
  const auto one = run_study(s, (base / "t1").string(), 1);
  const auto two = run_study(s, (base / "t2").string(), 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    const std::string a = slurp(one[i].log_path), b = slurp(two[i].log_path);
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b) << one[i].log_path;
  }
  std::filesystem::remove_all(base);
}

TEST(PaperStudy, RecommendedKeepsTheMarginsOfTable2) {
  // The recommended design (docs/control.md) on the paper's own references and perfect model
  for (const auto& [traj, bound] : {std::pair<const char*, double>{"linear", 0.70}, {"sawtooth", 0.85}}) {
    const auto& m = metrics_of(traj);
    const double ratio = m.at("recommended").e_rho / std::min(m.at("baseline").e_rho, m.at("pid").e_rho);
    EXPECT_LE(ratio, bound) << traj;
  }
}

TEST(PaperStudy, RecommendedKeepsItsMarginUnderHydrodynamicModelError) {
  // Given the Sec. 4 study flown by a plant with 20 % more drag and less lift than the model
  // (config/studies/robustness_hydrodynamics.yaml), whose sawtooth it cannot glide for most
  // of its length
  const SimulationStudy study = read_simulation_study(
      ConfigNode::load_file(std::string(GLIDETRACK_SOURCE_DIR) + "/config/studies/robustness_hydrodynamics.yaml"));
  std::map<std::string, std::map<std::string, TrackingMetrics>> m;
  for (const StudyRun& r : run_study(study, "", 2)) {
    ASSERT_EQ(r.result.run.reason, StopReason::kCompleted) << r.trajectory << "/" << r.controller;
    m[r.trajectory][r.controller] = r.result.metrics;
  }
  for (const char* traj : {"linear", "sawtooth"}) {
    const auto& c = m.at(traj);
    // Then the recommended design stays below 0.85 of the better of baseline and PID
    EXPECT_LE(c.at("recommended").e_rho / std::min(c.at("baseline").e_rho, c.at("pid").e_rho), 0.85) << traj;
    // at a depth error its governor's 0.3 m allowance bounds, up to the inner loop's own error
    EXPECT_LT(c.at("recommended").e_z, 0.3 + c.at("proposed").e_z) << traj;
  }
}
