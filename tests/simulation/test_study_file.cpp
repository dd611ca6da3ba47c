// SPDX-License-Identifier: BSD-3-Clause
// A study file of any kind (study_file.h): the kind chosen by `kind:`, the seed, the jobs that
// report progress, and what a run of each kind reports.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <iterator>
#include <optional>
#include <stdexcept>

#include "glidetrack/simulation/study_file.h"

using namespace glidetrack;

namespace {

std::string study_path(const std::string& name) {
  return std::string(GLIDETRACK_SOURCE_DIR) + "/config/studies/" + name + ".yaml";
}

StudyFile shipped(const std::string& name) { return read_study_file(ConfigNode::load_file(study_path(name))); }

}  // namespace

TEST(StudyFile, EveryShippedStudyIsReadAsTheKindItNames) {
  const std::pair<const char*, const char*> files[] = {{"paper_simulation", "simulation"},
                                                       {"robustness_hydrodynamics", "simulation"},
                                                       {"yaw_gain_sweep", "simulation"},
                                                       {"seawing_simulation", "simulation"},
                                                       {"paper_experiment", "experiment"},
                                                       {"experiment_error_budget", "error_budget"}};
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(GLIDETRACK_SOURCE_DIR) + "/config/studies"))
    n += entry.path().extension() == ".yaml" ? 1 : 0;
  ASSERT_EQ(n, std::size(files)) << "a shipped study this test does not name";
  for (const auto& [name, kind] : files) {
    const StudyFile s = shipped(name);
    EXPECT_EQ(s.kind(), kind) << name;
    EXPECT_EQ(s.file(), study_path(name));
    EXPECT_EQ(s.seed().has_value(), std::string(kind) != "simulation") << name;
  }
  // Given the experiment study (2 trajectories x 4 controllers x 10 trials), its budget and the paper study
  const StudyFile exp = shipped("paper_experiment");
  EXPECT_EQ(exp.jobs(), 80u);
  EXPECT_STREQ(exp.job_unit(), "trials");
  EXPECT_EQ(exp.logs().count, 80.0);
  EXPECT_EQ(exp.logs().rows, static_cast<double>(control_periods(exp.sim()) + 1));
  EXPECT_EQ(exp.logs().columns, experiment_log_columns().size());
  EXPECT_EQ(exp.sim().control_period, 0.1);
  const StudyFile budget = shipped("experiment_error_budget");
  EXPECT_EQ(budget.seed(), exp.seed());  // the budget's trials are the experiment's
  EXPECT_EQ(budget.jobs(), 0u);
  EXPECT_EQ(budget.logs().count, 0.0);
  const StudyFile sim = shipped("paper_simulation");
  EXPECT_STREQ(sim.job_unit(), "runs");
  EXPECT_EQ(sim.logs().columns, tracking_log_columns().size());
  EXPECT_EQ(sim.logs().count, static_cast<double>(sim.jobs()));
  EXPECT_EQ(sim.logs().rows, 60001.0);  // 600 s every 0.01 s (100 Hz), and t = 0
}

TEST(StudyFile, EachKindNamesTheScriptOfItsFigures) {
  // Given a shipped study of each kind, when asked for its figures' script, then it names the
  // script of its kind, and that script is in scripts/.
  const std::pair<const char*, const char*> kinds[] = {{"paper_simulation", "plot_study.py"},
                                                       {"paper_experiment", "plot_experiment.py"},
                                                       {"experiment_error_budget", "plot_budget.py"}};
  for (const auto& [name, script] : kinds) {
    EXPECT_STREQ(shipped(name).figure_script(), script) << name;
    EXPECT_TRUE(std::filesystem::is_regular_file(std::string(GLIDETRACK_SOURCE_DIR) + "/scripts/" + script)) << script;
  }
}

TEST(StudyFile, ASeedReplacesTheTrialsSeedAndASimulationStudyRefusesOne) {
  StudyFile exp = shipped("paper_experiment");
  exp.set_seed(7);
  EXPECT_EQ(exp.seed(), std::optional<std::uint64_t>(7));
  EXPECT_EQ(std::get<ExperimentStudy>(exp.spec).seed, 7u);
  StudyFile budget = shipped("experiment_error_budget");
  budget.set_seed(8);
  EXPECT_EQ(std::get<ErrorBudget>(budget.spec).experiment.seed, 8u);
  StudyFile sim = shipped("paper_simulation");
  EXPECT_THROW(sim.set_seed(7), std::invalid_argument);
  EXPECT_FALSE(sim.seed().has_value());
}

TEST(StudyFile, AnotherKindIsABadInputAtItsKey) {
  try {
    read_study_file(ConfigNode::parse("# a study\nkind: experiments\nname: x\n", "s.yaml"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "kind");
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("expected one of simulation, experiment, error_budget, got 'experiments'"),
              std::string::npos)
        << e.what();
  }
}

TEST(StudyFile, AnExperimentReportsEveryTrialOverItsWholeLength) {
  // Given the experiment study shortened to 20 s and 2 trials per pair
  StudyFile s = shipped("paper_experiment");
  ExperimentStudy& e = std::get<ExperimentStudy>(s.spec);
  e.settings.sim.duration = 20.0;
  e.trials = 2;
  std::atomic<int> done{0};
  // When it runs through the study file
  const StudyReport r = run_study_file(s, "", 2, [&] { ++done; });
  // Then every trial was reported once, ran 201 control cycles (t = 0, 0.1, ..., 20 s) and the
  // numbers are those of the experiment study run on its own
  EXPECT_EQ(done.load(), 16);  // 2 trajectories x 4 controllers x 2 trials
  EXPECT_EQ(r.run_count, 16u);
  ASSERT_EQ(r.runs.size(), 16u);
  EXPECT_EQ(r.results_name, "rms.json");
  for (const StudyRunRecord& run : r.runs) {
    EXPECT_TRUE(run.completed) << run.trajectory << "/" << run.controller << ": " << run.message;
    EXPECT_EQ(run.control_steps, 201);
    EXPECT_NEAR(run.t_end, 20.0, 1e-9);
    EXPECT_TRUE(run.log_path.empty());
  }
  EXPECT_EQ(r.runs[1].trial, 1);
  EXPECT_EQ(r.runs[2].controller, "baseline");
  EXPECT_TRUE(r.all_completed);
  // and the study's length is the sum of its runs', up to the latest time any reached
  EXPECT_EQ(r.control_steps, 16 * 201);
  EXPECT_NEAR(r.t_end, 20.0, 1e-9);
  EXPECT_EQ(json_text(r.results), json_text(experiment_rms_json(run_experiment_study(e, "", 1))));
}

TEST(StudyFile, ABudgetCountsItsTrialsAndReportsNoProgress) {
  const std::string text =
      "kind: error_budget\nname: test\nexperiment: " + study_path("paper_experiment") +
      "\nrows:\n"
      "  - {name: truth, feedback: truth, plant: nominal, current: false}\n"
      "  - {name: full, feedback: estimate, plant: perturbed, current: true, sensor_noise: [imu]}\n";
  StudyFile s = read_study_file(ConfigNode::parse(text, "budget.yaml"));
  ErrorBudget& b = std::get<ErrorBudget>(s.spec);
  b.experiment.settings.sim.duration = 10.0;
  b.experiment.trials = 2;
  int done = 0;
  const StudyReport r = run_study_file(s, "", 2, [&] { ++done; });
  EXPECT_EQ(done, 0);
  EXPECT_EQ(r.results_name, "budget.json");
  EXPECT_TRUE(r.runs.empty());
  EXPECT_EQ(r.control_steps, 0);
  EXPECT_EQ(r.t_end, 0.0);
  EXPECT_EQ(r.run_count, 2u * 2u * 4u * 2u);  // rows x trajectories x controllers x trials
  EXPECT_EQ(r.results["rows"].size(), 2u);
  EXPECT_EQ(r.results["rows"][1]["name"], "full");
}

TEST(StudyFile, ASimulationStudyReportsEachRunAndItsLog) {
  StudyFile s = shipped("paper_simulation");
  SimulationStudy& sim = std::get<SimulationStudy>(s.spec);
  sim.run.sim.duration = 5.0;
  const std::filesystem::path out = std::filesystem::path(::testing::TempDir()) / "study_file_sim";
  std::filesystem::remove_all(out);
  const StudyReport r = run_study_file(s, out.string(), 2);
  ASSERT_EQ(r.runs.size(), sim.trajectories.size() * sim.controllers.size());
  for (const StudyRunRecord& run : r.runs) {
    EXPECT_EQ(run.trial, -1);
    EXPECT_NEAR(run.t_end, 5.0, 1e-9);
    EXPECT_EQ(run.log_path, (out / run.trajectory / run.controller / "log.csv").string());
    EXPECT_TRUE(std::filesystem::is_regular_file(run.log_path));
  }
  write_study_report(r, out.string());
  EXPECT_TRUE(std::filesystem::is_regular_file(out / "rms.json"));
  EXPECT_TRUE(std::filesystem::is_regular_file(out / "table.md"));
  std::filesystem::remove_all(out);
}

TEST(StudyFile, TheRunRecordListsEveryRunWithItsLogInTheOutputFolder) {
  // Given a report of a completed simulation run with a log and an experiment trial that stopped,
  StudyReport r;
  const std::filesystem::path out = "/tmp/out/study";
  r.runs.push_back({"linear", "pid", -1, true, "", 6001, 600.0, (out / "linear" / "pid" / "log.csv").string()});
  r.runs.push_back({"eq21", "proposed", 3, false, "state turned non-finite", 12, 1.1, ""});
  // when run.json's list of runs is made,
  const Json runs = study_run_results(r, out);
  // then each run has its names, its trial if it is one, why it stopped, its length and its log
  // relative to the output folder.
  EXPECT_EQ(json_text_compact(runs),
            "[{\"trajectory\": \"linear\", \"controller\": \"pid\", \"stop_reason\": \"completed\", "
            "\"control_steps\": 6001, \"t_end\": 600, \"log\": \"linear/pid/log.csv\"}, "
            "{\"trajectory\": \"eq21\", \"controller\": \"proposed\", \"trial\": 3, \"stop_reason\": \"non_finite\", "
            "\"control_steps\": 12, \"t_end\": 1.1}]");
}
