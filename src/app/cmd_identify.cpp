// SPDX-License-Identifier: BSD-3-Clause
// glidetrack identify RUN --out DIR [--threads N] [--seed S] [--no-plots] [--quiet]
// Trajectory identification of Sec. 5.2 (docs/identification.md): particle swarm optimisation of
// the chosen vehicle parameters against logged (or synthetic) open-loop manoeuvres. Writes
// DIR/vehicle.yaml (loadable by `simulate`), report.md, parameters.csv, convergence.csv,
// logs.csv, overlay_<log>.csv, run.json, the synthetic logs under DIR/logs/, and, unless
// --no-plots, convergence.png and overlay_<log>.png (scripts/plot_identification.py).
// On a terminal a progress line on stderr shows the iteration, the best cost and the time left.
// Exit codes: 0 ok; 1 the run failed (plotting included); 2 bad input (run file, log or range).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>

#include "cli_support.h"
#include "command_registry.h"
#include "data_dir.h"
#include "progress.h"
#include "run_record.h"
#include "glidetrack/identification/identification.h"
#include "glidetrack/identification/identification_config.h"
#include "glidetrack/identification/identification_report.h"
#include "glidetrack/identification/synthetic_log.h"
#include "glidetrack/io/run_info.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/io/scenario_file.h"
#include "glidetrack/loop/log_layout.h"
#include "glidetrack/io/sha256.h"
#include "glidetrack/util/format.h"
#include "glidetrack/util/interrupt.h"

namespace glidetrack::app {


namespace {

struct IdentifyOptions {
  std::string file;
  std::string out;
  int threads = -1;  // -1: as the run file says
  std::uint64_t seed = 0;
  CLI::Option* seed_option = nullptr;
  bool no_plots = false;
  bool quiet = false;
  std::uint64_t max_log_bytes = kDefaultMaxLogBytes;
};


int run_identify(IdentifyOptions opt) {
  namespace fs = std::filesystem;
  opt.file = resolve_config(opt.file, "identification", "run");
  const IdentificationConfig config = load_identification_config(opt.file);
  // Synthetic logs are written (one row per control step) and read back: refuse before
  // starting a set whose logs cannot fit.
  double rows = 0.0;
  std::string what;
  for (const LogSource& src : config.logs) {
    if (!src.scenario) continue;
    const double log_rows = static_cast<double>(control_periods(src.scenario->settings) + 1);
    rows += log_rows;
    what += (what.empty() ? "" : ", ") + src.name + ": " + std::to_string(static_cast<long>(log_rows)) + " rows";
  }
  require_log_fits(
      rows, base_log_columns().size(), opt.max_log_bytes, [&] { return ConfigNode::load_file(opt.file).at("logs"); },
      "synthetic logs " + what);
  const fs::path out = prepare_output_dir(opt.out);

  IdentificationProblem problem = identification_problem(config);
  if (opt.threads >= 0) problem.pso.threads = opt.threads;
  if (opt.seed_option->count() > 0) problem.pso.seed = opt.seed;
  RunRecord record("identify", opt.file, out);
  RunInfo& info = record.info();
  info.integrator = integrator_name(IntegratorKind::kRk4);  // every log is replayed with RK4 (trajectory_cost.h)
  info.extra["start_vehicle"] = config.vehicle_file;
  const LogRequirements req = log_requirements(config);
  try {
    for (const LogSource& src : config.logs) {
      std::string path = src.file;
      if (src.scenario) {
        fs::create_directories(out / "logs");
        path = (out / "logs" / (src.name + ".csv")).string();
        write_csv_table(synthetic_log(*src.scenario, src.synthetic), path);
      }
      problem.logs.push_back({src.name, src.holdout, read_flight_log(path, req)});
    }
    ProgressLine progress("identify", "iterations", static_cast<std::size_t>(problem.pso.max_iterations), opt.quiet);
    const IdentificationResult result = identify(problem, [&](const PsoIteration& h) {
      progress.set(static_cast<std::size_t>(h.iteration), "best cost " + significant(h.best_cost, 4));
    });
    progress.finish();
    const double wall = record.elapsed();
    write_identification_outputs(opt.out, opt.file, problem, result, config.truth ? &*config.truth : nullptr, wall);

    int plot_status = 0;
    if (!opt.no_plots) {
      plot_status = run_plot_script("plot_identification.py", opt.out, opt.quiet);
    }

    info.extra["pso_stop_reason"] = result.pso.stop_reason;
    info.extra["plots"] = opt.no_plots ? "skipped" : (plot_status == 0 ? "written" : "failed");
    info.extra["cost_start"] = result.cost_start;
    info.extra["cost_swarm"] = result.cost_swarm;
    info.extra["cost_identified"] = result.cost_identified;
    info.extra["evaluations"] = result.pso.evaluations;
    info.extra["iterations"] = result.pso.history.back().iteration;
    info.extra["particles"] = problem.pso.particles;
    info.extra["seed"] = problem.pso.seed;
    info.extra["swarm_wall_time_s"] = result.pso.history.back().elapsed_s;
    const int code = record.finish(plot_status == 0 ? kExitOk : kExitFailure, StopReason::kCompleted);

    if (!opt.quiet)
      std::cout << "identified " << result.parameters.size() << " parameters: cost " << result.cost_start << " -> "
              << result.cost_identified << " (" << result.pso.evaluations << " evaluations, "
              << result.pso.history.back().elapsed_s << " s); wrote " << opt.out << "/vehicle.yaml and report.md\n";
    return code;
  } catch (const DataError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const Interrupted& e) {
    if (!opt.quiet) std::fprintf(stderr, "\n");
    const std::string message = std::string(e.what()) + "; no vehicle file written";
    std::cerr << "error: " << opt.file << ": " << message << "\n";
    return record.finish(exit_code_for_signal(e.signal()), StopReason::kInterrupted, message);
  } catch (const LogWriteError& e) {
    std::cerr << "error: " << opt.file << ": " << e.what() << "\n";
    return record.finish(kExitFailure, StopReason::kWriteError, e.what());
  }
}

std::function<int()> setup(CLI::App& app) {
  auto opt = std::make_shared<IdentifyOptions>();
  CLI::App* sub = app.add_subcommand("identify", "Identify vehicle parameters from logged manoeuvres (Sec. 5.2)");
  sub->add_option("run", opt->file, "Identification run file, or the name of a shipped one (e.g. miniglider_synthetic)")
      ->required();
  sub->add_option("--out", opt->out, "Output directory")->required();
  add_threads_option(sub, opt->threads)->description("worker threads; 0 for every core (default: the run file's pso.threads)")
      ->default_str("");
  opt->seed_option = add_seed_option(sub, opt->seed, "the particle swarm (default: the run file's pso.seed)");
  opt->seed_option->default_str("");
  add_max_log_size_option(sub, opt->max_log_bytes);
  sub->add_flag("--no-plots", opt->no_plots, "Skip the figures");
  add_quiet_flag(sub, opt->quiet);
  return [opt]() { return run_identify(*opt); };
}

static RegisterCommand reg("identify", setup);

}  // namespace
}  // namespace glidetrack::app
