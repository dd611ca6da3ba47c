// SPDX-License-Identifier: BSD-3-Clause
// glidetrack study STUDY --out DIR [--threads N] [--seed S] [--no-plots] [--quiet] [--max-log-size BYTES]
// Runs a study file of any kind (config/studies/*.yaml, or a shipped one by name), read and run
// by simulation/study_file.h: every trajectory with every controller. Writes
// DIR/<trajectory>/<controller>/log.csv (.../trial_<k>/log.csv for an experiment study),
// DIR/rms.json (DIR/budget.json for an error budget), DIR/table.md, DIR/run.json and, unless
// --no-plots, the figures (scripts/plot_study.py, plot_experiment.py or plot_budget.py), which
// read the vehicle's actuators from a run.json written before them. On a terminal a progress
// line counts the runs or trials.
// Exit codes: 0 done; 1 a run turned non-finite, a log could not be written or plotting failed;
// 2 bad input (a study whose logs would exceed --max-log-size included); 130/143 on SIGINT/SIGTERM.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <variant>

#include "cli_support.h"
#include "command_registry.h"
#include "data_dir.h"
#include "progress.h"
#include "run_record.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/io/run_info.h"
#include "glidetrack/io/scenario_file.h"
#include "glidetrack/io/sha256.h"
#include "glidetrack/simulation/study_file.h"
#include "glidetrack/util/interrupt.h"

namespace glidetrack::app {

namespace {

struct StudyOptions {
  std::string file;
  std::string out;
  int threads = 0;
  std::uint64_t seed = 0;
  CLI::Option* seed_option = nullptr;
  bool no_plots = false;
  bool quiet = false;
  std::uint64_t max_log_bytes = kDefaultMaxLogBytes;
};

// Refuses a study whose logs cannot fit before anything runs: each log holds one row per
// control step.
void require_study_logs_fit(const ConfigNode& root, const StudyFile& study, std::uint64_t limit) {
  const LogSet logs = study.logs();
  if (logs.count == 0.0) return;
  require_log_fits(
      logs.count * logs.rows, logs.columns, limit, [&] { return root.at("duration"); },
      std::to_string(static_cast<long>(logs.count)) + " logs of " + std::to_string(static_cast<long>(logs.rows)) +
          " rows of " + std::to_string(logs.columns) + " columns");
}

int run_study_command(StudyOptions opt) {
  opt.file = resolve_config(opt.file, "studies", "study");
  const ConfigNode root = ConfigNode::load_file(opt.file);
  StudyFile study = read_study_file(root);
  const int threads = thread_count(opt.threads);
  if (opt.seed_option->count() > 0) {
    try {
      study.set_seed(opt.seed);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("--seed", e.what());
    }
  }
  require_study_logs_fit(root, study, opt.max_log_bytes);
  const std::filesystem::path out = prepare_output_dir(opt.out);

  RunRecord record("study", opt.file, out);
  RunInfo& info = record.info();
  info.extra["kind"] = study.kind();
  info.extra["threads"] = threads;
  if (const std::optional<std::uint64_t> seed = study.seed()) info.extra["seed"] = *seed;
  info.extra["actuators"] = actuators_json(study.sim().limits);
  if (const ExperimentStudy* e = std::get_if<ExperimentStudy>(&study.spec))
    info.extra["tank"] = tank_json(e->settings.tank.geometry);

  StudyReport report;
  try {
    // An error budget reports no progress: its jobs are the cells of its tables.
    std::optional<ProgressLine> progress;
    if (study.jobs() > 0) progress.emplace("study", study.job_unit(), study.jobs(), opt.quiet);
    report = run_study_file(study, opt.out, threads, [&] {
      if (progress) progress->tick();
    });
    if (progress) progress->finish();
    for (const StudyRunRecord& r : report.runs)
      if (!r.completed)
        std::cerr << "warning: " << r.trajectory << "/" << r.controller
                  << (r.trial >= 0 ? " trial " + std::to_string(r.trial) : std::string()) << ": " << r.message << "\n";
    write_study_report(report, opt.out);
  } catch (const Interrupted& e) {
    // Every log written so far ends on a complete row; the tables need every run.
    const std::string message = std::string(e.what()) + "; rms.json and table.md not written";
    std::cerr << "error: " << opt.file << ": " << message << "\n";
    return record.finish(exit_code_for_signal(e.signal()), StopReason::kInterrupted, message);
  } catch (const LogWriteError& e) {
    std::cerr << "error: " << opt.file << ": " << e.what() << "\n";
    return record.finish(kExitFailure, StopReason::kWriteError, e.what());
  }
  const double sim_wall = record.elapsed();

  if (!opt.quiet) std::cout << report.table << "\n";

  info.integrator = integrator_name(study.sim().integrator);
  info.control_steps = report.control_steps;
  info.t_end = report.t_end;
  info.extra["runs"] = report.run_count;
  info.extra["simulation_wall_time_s"] = sim_wall;
  info.extra["plots"] = opt.no_plots ? "skipped" : "drawing";
  info.extra["run_results"] = study_run_results(report, out);
  const StopReason reason = report.all_completed ? StopReason::kCompleted : StopReason::kNonFinite;
  // The figures read the actuators (and an experiment's tank) from run.json.
  if (!opt.no_plots) record.write_before_figures(reason);
  const int plot_status = opt.no_plots ? 0 : run_plot_script(study.figure_script(), opt.out, opt.quiet);
  info.extra["plots"] = opt.no_plots ? "skipped" : (plot_status == 0 ? "written" : "failed");
  const int code = record.finish(!report.all_completed || plot_status != 0 ? kExitFailure : kExitOk, reason);
  if (!opt.quiet)
    std::cout << "study written to " << opt.out << " (" << report.run_count << " runs, " << sim_wall
              << " s simulation)\n";
  return code;
}

std::function<int()> setup(CLI::App& app) {
  auto opt = std::make_shared<StudyOptions>();
  CLI::App* sub = app.add_subcommand("study", "Run a study: every trajectory with every controller (Table 2)");
  sub->add_option("study", opt->file, "Study file, or the name of a shipped study (e.g. paper_simulation)")->required();
  sub->add_option("--out", opt->out, "Output directory")->required();
  add_threads_option(sub, opt->threads);
  opt->seed_option = add_seed_option(sub, opt->seed, "an experiment study's trials (default: the study file's seed)");
  opt->seed_option->default_str("");
  sub->add_flag("--no-plots", opt->no_plots, "Skip the figures");
  add_quiet_flag(sub, opt->quiet);
  add_max_log_size_option(sub, opt->max_log_bytes);
  return [opt]() { return run_study_command(*opt); };
}

RegisterCommand reg("study", setup);

}  // namespace
}  // namespace glidetrack::app
