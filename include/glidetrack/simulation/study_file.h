// SPDX-License-Identifier: BSD-3-Clause
// A study file of any kind, read and run as one: the file's `kind:` chooses a simulation study
// (Sec. 4, Table 2, simulation/study.h), an experiment study (Sec. 5, Table 3,
// simulation/experiment.h) or an error budget of the experiment (simulation/error_budget.h).
// `glidetrack study` and the Python module's study() both run a file through these functions,
// so both give the same numbers, files and errors for every kind.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "glidetrack/io/config_reader.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/io/json.h"
#include "glidetrack/simulation/error_budget.h"
#include "glidetrack/simulation/experiment.h"
#include "glidetrack/simulation/study.h"

namespace glidetrack {

/// The values a study file's `kind:` may take: simulation, experiment, error_budget.
const std::vector<std::string>& study_kinds();

/// A study file, read.
struct StudyFile {
  std::variant<SimulationStudy, ExperimentStudy, ErrorBudget> spec;

  /// "simulation", "experiment" or "error_budget", as the file's `kind:` names it.
  std::string kind() const;
  /// The resolved path of the file.
  const std::string& file() const;
  /// The seed of the trials; none for a simulation study, which draws no random numbers.
  std::optional<std::uint64_t> seed() const;
  /// Runs the trials with `seed` instead of the file's. std::invalid_argument for a simulation study.
  void set_seed(std::uint64_t seed);
  /// Run length, steps, control period and integrator of every run.
  const SimulationSettings& sim() const;
  /// How many times run_study_file calls on_job_done: once per run (simulation) or trial
  /// (experiment); 0 for an error budget, which reports no progress.
  std::size_t jobs() const;
  /// What a job is: "runs" or "trials".
  const char* job_unit() const;
  /// The logs a run with an output folder writes: one per run or trial, each of one row per
  /// control step. None for an error budget, which writes its tables only.
  LogSet logs() const;
  /// The script of scripts/ that draws this kind's figures from its output folder:
  /// plot_study.py, plot_experiment.py or plot_budget.py.
  const char* figure_script() const;
};

/// Reads a study file of any kind. ConfigError at `kind` for a kind not in study_kinds(), and
/// every error of the kind's own reader.
StudyFile read_study_file(const ConfigNode& root);

/// One simulation run, or one trial of an experiment study, as the run record lists it.
struct StudyRunRecord {
  std::string trajectory, controller;
  int trial = -1;  ///< the trial of an experiment study; -1 for a simulation run
  bool completed = true;
  std::string message;  ///< why the run stopped, if it did not complete
  long control_steps = 0;
  double t_end = 0.0;    ///< [s]
  std::string log_path;  ///< a simulation run's log; empty when none was written
};

/// What a study gives: the results document and table, and every run.
struct StudyReport {
  std::string results_name;  ///< "rms.json", or "budget.json" for an error budget
  Json results;              ///< what results_name holds
  std::string table;         ///< table.md
  /// Every simulation run or experiment trial; empty for an error budget, whose runs are the
  /// rows of its tables.
  std::vector<StudyRunRecord> runs;
  std::size_t run_count = 0;  ///< runs or trials, an error budget's included
  bool all_completed = true;
  long control_steps = 0;  ///< the logged control steps of every run in `runs`
  double t_end = 0.0;      ///< the latest time any run in `runs` reached [s]
};

/// Runs every run of the study on `threads` threads (<= 0: every core); with `out_dir`, the
/// runs write their logs there (simulation/study.h, simulation/experiment.h). The numbers do not
/// depend on the thread count. `on_job_done`, if given, is called after each job (jobs()),
/// from the thread that ran it.
StudyReport run_study_file(const StudyFile& study, const std::string& out_dir, int threads,
                           const std::function<void()>& on_job_done = {});

/// Writes out_dir/<results_name> and out_dir/table.md, making out_dir if it does not exist.
void write_study_report(const StudyReport& report, const std::string& out_dir);

/// Every run of `report` as run.json lists it (`run_results`): trajectory, controller, the trial
/// of an experiment study, stop reason, control steps, t_end and the log's path relative to
/// `out_dir`.
Json study_run_results(const StudyReport& report, const std::filesystem::path& out_dir);

}  // namespace glidetrack
