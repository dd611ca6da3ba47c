// SPDX-License-Identifier: BSD-3-Clause
// The experiment study of Sec. 5 in simulation (config/studies/paper_experiment.yaml):
// ordering of the controllers, finiteness, determinism across thread counts and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "glidetrack/simulation/experiment.h"

using namespace glidetrack;

namespace {

std::string study_path() { return std::string(GLIDETRACK_SOURCE_DIR) + "/config/studies/paper_experiment.yaml"; }

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

double mean_e_rho(const ExperimentRun& r) {
  double s = 0.0;
  for (const TrialMetrics& t : r.trials) s += t.truth.e_rho;
  return s / static_cast<double>(r.trials.size());
}

}  // namespace

TEST(ExperimentStudy, BacksteppingBeatsPidAndNothingDiverges) {
  // Given the full study: Eq. (21) and (22), 10 trials of 420 s per controller, trial k of a
  // trajectory drawing the same noise and current for every controller
  const ExperimentStudy study = read_experiment_study(ConfigNode::load_file(study_path()));
  const std::vector<ExperimentRun> runs = run_experiment_study(study, "", 2);
  ASSERT_EQ(runs.size(), 8u);
  for (const char* traj : {"eq21", "eq22"}) {
    std::map<std::string, double> e_rho;
    for (const ExperimentRun& r : runs) {
      if (r.trajectory != traj) continue;
      for (const TrialMetrics& t : r.trials) {
        EXPECT_TRUE(t.completed) << traj << "/" << r.controller << ": " << t.message;
        EXPECT_TRUE(std::isfinite(t.truth.e_rho) && std::isfinite(t.truth.e_theta)) << traj << "/" << r.controller;
        EXPECT_EQ(t.truth.samples, 4201);
      }
      e_rho[r.controller] = mean_e_rho(r);
    }
    // Then every backstepping design has a lower mean RMS e_rho than the PID
    for (const char* c : {"proposed", "baseline", "recommended"}) EXPECT_LT(e_rho.at(c), e_rho.at("pid")) << traj << "/" << c;
    // and the proposed and baseline laws are within 15 % of each other (docs/reproduction.md:
    // the proposed one is lower on Eq. 21, the baseline on Eq. 22)
    EXPECT_LT(std::abs(e_rho.at("proposed") - e_rho.at("baseline")), 0.15 * e_rho.at("baseline")) << traj;
    // and the recommended design has the lowest mean of all (docs/control.md, "What it does and
    // does not achieve"), with a depth error within its governor's 0.1 m allowance
    for (const char* c : {"proposed", "baseline", "pid"}) EXPECT_LT(e_rho.at("recommended"), e_rho.at(c)) << traj << "/" << c;
    for (const ExperimentRun& r : runs) {
      if (r.trajectory != traj || r.controller != "recommended") continue;
      for (const TrialMetrics& t : r.trials) {
        EXPECT_LT(t.truth.e_z, 0.1) << traj;
      }
    }
  }
}

TEST(ExperimentStudy, LogsAreByteIdenticalWhateverTheThreadCount) {
  ExperimentStudy study = read_experiment_study(ConfigNode::load_file(study_path()));
  study.settings.sim.duration = 40.0;
  study.trials = 2;
  const auto base = std::filesystem::temp_directory_path() / "glidetrack_experiment_determinism";
  std::filesystem::remove_all(base);
  run_experiment_study(study, (base / "t1").string(), 1);
  run_experiment_study(study, (base / "t2").string(), 2);
  int compared = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(base / "t1")) {
    if (entry.path().filename() != "log.csv") continue;
    const auto rel = std::filesystem::relative(entry.path(), base / "t1");
    const std::string a = slurp(entry.path().string()), b = slurp((base / "t2" / rel).string());
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b) << rel;
    ++compared;
  }
  EXPECT_EQ(compared, 16);  // 2 trajectories x 4 controllers x 2 trials
  std::filesystem::remove_all(base);
}

TEST(ExperimentStudy, TrialsDifferBySeedOnly) {
  ExperimentStudy study = read_experiment_study(ConfigNode::load_file(study_path()));
  study.settings.sim.duration = 30.0;
  const GliderModel model(study.settings.model);
  auto c1 = make_controller(study.controllers[0], model);
  const TrialMetrics a = run_trial(study.settings, *c1, *study.trajectories[0].second, 7, nullptr);
  const TrialMetrics b = run_trial(study.settings, *c1, *study.trajectories[0].second, 7, nullptr);
  const TrialMetrics c = run_trial(study.settings, *c1, *study.trajectories[0].second, 8, nullptr);
  EXPECT_EQ(a.truth.e_rho, b.truth.e_rho);
  EXPECT_NE(a.truth.e_rho, c.truth.e_rho);
}

TEST(ExperimentStudy, PlantPerturbationScalesNamedParameters) {
  const VehicleParams nominal = miniglider_params();
  const VehicleParams p = perturbed(nominal, PlantPerturbation{{{"C_D0", 1.1}, {"m_w", 0.5}}});
  EXPECT_DOUBLE_EQ(p.hydro.C_D0, 1.1 * nominal.hydro.C_D0);
  EXPECT_DOUBLE_EQ(p.m_w, 0.5 * nominal.m_w);
  EXPECT_THROW(perturbed(nominal, PlantPerturbation{{{"no_such_field", 1.0}}}), std::invalid_argument);
}

TEST(ExperimentStudy, BadStudyFilesNameKeyAndLine) {
  std::ifstream in(study_path());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  auto expect_error = [&](const std::string& from, const std::string& to, const std::string& key) {
    std::string bad = text;
    const auto pos = bad.find(from);
    ASSERT_NE(pos, std::string::npos) << from;
    bad.replace(pos, from.size(), to);
    const auto path = std::filesystem::temp_directory_path() / "glidetrack_bad_experiment.yaml";
    std::ofstream(path) << bad;
    // Relative paths resolve against the original folder: copy the file next to it instead.
    const auto local = std::filesystem::path(GLIDETRACK_SOURCE_DIR) / "config/studies/.bad_experiment_test.yaml";
    std::filesystem::copy_file(path, local, std::filesystem::copy_options::overwrite_existing);
    try {
      read_experiment_study(ConfigNode::load_file(local.string()));
      ADD_FAILURE() << "no error for " << to;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_GT(e.line(), 0) << e.what();
    }
    std::filesystem::remove(local);
  };
  expect_error("C_D0: 1.1", "C_DD0: 1.1", "plant.scale.C_DD0");
  expect_error("sigma: [0.003, 0.003, 0.0]", "sigma: [0.003, -0.003, 0.0]", "current.sigma");
  expect_error("trials: 10", "trials: 0", "trials");
}

TEST(ExperimentStudy, ATrialOfAGliderWithoutATailLogsTheRollOfItsMass) {
  // Given the experiment study flown by Seawing, which turns by rolling its movable mass: one
  // short trial of a descending turn per controller
  const std::string config = std::string(GLIDETRACK_SOURCE_DIR) + "/config/";
  std::string text = slurp(study_path());
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto pos = text.find(from);
    ASSERT_NE(pos, std::string::npos) << from;
    text.replace(pos, from.size(), to);
  };
  replace("../vehicles/miniglider.yaml", config + "vehicles/seawing.yaml");
  replace("plant:\n  scale: {C_D0: 1.1, C_L_alpha: 0.9, C_M0: 1.1, m_w: 0.95}   # factors on the Table 1 values\n", "");
  replace("../controllers/experiment.yaml", config + "controllers/seawing.yaml");
  replace("duration: 420.0", "duration: 20.0");
  replace("step: 0.01", "step: 0.05");
  replace("initial_v_body: [0.05, 0.0, 0.0]", "initial_v_body: [0.3, 0.0, 0.0]");
  for (const char* file : {"tanks/paper_tank.yaml", "sensors/default.yaml", "sensors/estimator_ekf.yaml"})
    replace(std::string("../") + file, config + file);
  replace("trials: 10", "trials: 1");
  replace("  eq21: {type: eq21}\n  eq22: {type: eq22}",
          "  turn:\n    type: sinusoidal\n    x: {sin: 120.0, omega: 0.0025}\n"
          "    y: {offset: 120.0, cos: -120.0, omega: 0.0025}\n    z: {offset: 10.0, rate: 0.2}\n"
          "    theta: {offset: -0.55}");
  replace("paper:", "unused_paper:");
  text = text.substr(0, text.find("unused_paper:"));
  const auto base = std::filesystem::temp_directory_path() / "glidetrack_experiment_rolling_mass";
  std::filesystem::remove_all(base);
  std::filesystem::create_directories(base);
  std::ofstream(base / "study.yaml") << text;
  const ExperimentStudy study = read_experiment_study(ConfigNode::load_file((base / "study.yaml").string()));
  ASSERT_TRUE(study.settings.sim.limits.gamma.used);
  run_experiment_study(study, (base / "out").string(), 2);
  // Then each log has the columns of Seawing's inputs, gamma and gamma_cmd, and no tail
  const std::vector<std::string> columns = experiment_log_columns(study.settings.sim.limits);
  EXPECT_NE(std::find(columns.begin(), columns.end(), "gamma_cmd"), columns.end());
  EXPECT_EQ(std::find(columns.begin(), columns.end(), "delta"), columns.end());
  EXPECT_EQ(columns.size(), experiment_log_columns().size());  // one steering input either way
  for (const char* controller : {"proposed", "pid"}) {
    std::istringstream log(slurp((base / "out" / "turn" / controller / "trial_0" / "log.csv").string()));
    std::string header, line, last;
    std::getline(log, header);
    EXPECT_EQ(header.find(",delta"), std::string::npos) << controller;
    const std::size_t at = header.find(",gamma,");
    ASSERT_NE(at, std::string::npos) << controller;
    // and the roll the controller commanded is logged: not zero throughout
    const auto column = static_cast<std::size_t>(std::count(header.begin(), header.begin() + static_cast<long>(at), ',') + 1);
    bool rolled = false;
    while (std::getline(log, line)) {
      std::istringstream fields(line);
      std::string v;
      for (std::size_t i = 0; i <= column; ++i) std::getline(fields, v, ',');
      rolled = rolled || std::abs(std::stod(v)) > 1e-3;
    }
    EXPECT_TRUE(rolled) << controller;
  }
  std::filesystem::remove_all(base);
}
