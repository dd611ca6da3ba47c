// SPDX-License-Identifier: BSD-3-Clause
// glidetrack tune TUNING --out DIR [--threads N] [--quiet]
// Tunes chosen parameters of one controller preset with the particle swarm on the feasible
// cases among the first N of a benchmark's train split (simulation/tuning.h, docs/benchmark.md).
// Writes DIR/summary.md (boxes, start and tuned values, the scores), DIR/tuned.yaml (the tuned
// values by parameter path, exact), DIR/history.csv (the swarm's convergence) and DIR/run.json.
// On a terminal a progress line counts the iterations.
// Exit codes: 0 done; 1 an output could not be written; 2 bad input; 130/143 on SIGINT/SIGTERM,
// with run.json saying so.
#include <iostream>
#include <memory>

#include "cli_support.h"
#include "command_registry.h"
#include "data_dir.h"
#include "progress.h"
#include "run_record.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/io/scenario_file.h"
#include "glidetrack/simulation/tuning.h"
#include "glidetrack/util/format.h"
#include "glidetrack/util/interrupt.h"

namespace glidetrack::app {

namespace {

struct TuneOptions {
  std::string file;
  std::string out;
  int threads = 0;
  bool quiet = false;
};

int run_tune_command(TuneOptions opt) {
  opt.file = resolve_config(opt.file, "tuning", "tuning");
  const ConfigNode root = ConfigNode::load_file(opt.file);
  const TuningSpec spec = read_tuning(root);
  const std::filesystem::path out = prepare_output_dir(opt.out);
  const int threads = thread_count(opt.threads);
  RunRecord record("tune", opt.file, out);
  record.info().integrator = integrator_name(spec.benchmark.sim.integrator);
  record.extra()["preset"] = spec.preset.name;
  record.extra()["cases"] = spec.cases;
  record.extra()["threads"] = threads;
  try {
    ProgressLine progress("tune", "iterations", static_cast<std::size_t>(spec.pso.max_iterations), opt.quiet);
    const TuningResult result = tune_controller(spec, threads, [&](const PsoIteration& it) {
      check_interrupt();
      progress.set(static_cast<std::size_t>(it.iteration), "best cost " + significant(it.best_cost, 9));
    });
    progress.finish();
    const std::string summary = tuning_summary(spec, result);
    write_text_file((out / "summary.md").string(), summary);
    write_text_file((out / "tuned.yaml").string(), tuning_values_yaml(spec, result));
    write_text_file((out / "history.csv").string(), tuning_history_csv(result));
    record.extra()["feasible_cases"] = result.feasible_cases;
    record.extra()["evaluations"] = result.pso.evaluations;
    record.extra()["best_cost"] = result.best_score.cost;
    if (!opt.quiet) std::cout << summary << "\ntuning written to " << opt.out << "\n";
  } catch (const Interrupted& e) {
    const std::string message = std::string(e.what()) + "; summary.md and tuned.yaml not written";
    std::cerr << "error: " << opt.file << ": " << message << "\n";
    return record.finish(exit_code_for_signal(e.signal()), StopReason::kInterrupted, message);
  } catch (const LogWriteError& e) {
    std::cerr << "error: " << opt.file << ": " << e.what() << "\n";
    return record.finish(kExitFailure, StopReason::kWriteError, e.what());
  }
  return record.finish(kExitOk, StopReason::kCompleted);
}

std::function<int()> setup(CLI::App& app) {
  auto opt = std::make_shared<TuneOptions>();
  CLI::App* sub =
      app.add_subcommand("tune", "Tune a controller preset's gains with the particle swarm on a benchmark's train split");
  sub->add_option("tuning", opt->file, "Tuning file, or the name of a shipped one (e.g. recommended)")->required();
  sub->add_option("--out", opt->out, "Output directory")->required();
  add_threads_option(sub, opt->threads);
  add_quiet_flag(sub, opt->quiet);
  return [opt]() { return run_tune_command(*opt); };
}

RegisterCommand reg("tune", setup);

}  // namespace
}  // namespace glidetrack::app
