// SPDX-License-Identifier: BSD-3-Clause
// glidetrack simulate SCENARIO.yaml --out DIR
// Runs the open-loop scenario and writes DIR/log.csv (one row per control step, columns of
// loop/log_layout.h) and DIR/run.json (io/run_info.h, with the vehicle's actuators). Exit 1 if the state turns non-finite or the
// log cannot be written, 130/143 on SIGINT/SIGTERM: the log is then complete up to its last row
// and run.json records why the run stopped (stop_reason non_finite, write_error, interrupted).
// A run whose log would exceed --max-log-size is refused before it starts (exit 2).
#include <array>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_support.h"
#include "command_registry.h"
#include "data_dir.h"
#include "run_record.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/loop/log_layout.h"
#include "glidetrack/io/run_info.h"
#include "glidetrack/io/scenario_file.h"
#include "glidetrack/io/sha256.h"
#include "glidetrack/loop/input_schedule.h"
#include "glidetrack/loop/run_loop.h"
#include "glidetrack/util/interrupt.h"

namespace glidetrack::app {

namespace {

struct SimulateOptions {
  std::string scenario;
  std::string out;
  bool quiet = false;
  std::uint64_t max_log_bytes = kDefaultMaxLogBytes;
};

int run_simulate(SimulateOptions opt) {
  opt.scenario = resolve_config(opt.scenario, "scenarios", "scenario");
  const Scenario sc = load_scenario_file(opt.scenario);
  const GliderModel model(sc.vehicle);
  const InputSchedule schedule(sc.inputs);

  LogLayout layout;
  const BaseColumns base = BaseColumns::add(layout, sc.settings.limits);
  LogRow row(layout);

  // The log has one row per control step: refuse a run whose log cannot fit before starting it.
  const long periods = control_periods(sc.settings);
  require_log_fits(
      static_cast<double>(periods + 1), layout.size(), opt.max_log_bytes,
      [&] { return ConfigNode::load_file(opt.scenario).at("duration"); },
      std::to_string(periods + 1) + " rows of " + std::to_string(layout.size()) + " columns");

  const std::filesystem::path out = prepare_output_dir(opt.out);
  RunRecord record("simulate", opt.scenario, out);
  const std::string log_path = (out / "log.csv").string();
  InputSchedule::Cursor cursor = schedule.cursor();

  // Rows the sink has handed to the log, and the time of the last one.
  long rows_logged = 0;
  double t_logged = 0.0;
  SimulationResult result;
  StopReason stop_reason = StopReason::kCompleted;
  std::string message;
  int code = kExitOk;
  std::unique_ptr<CsvLog> log;
  try {
    log = std::make_unique<CsvLog>(log_path, layout.names());
    result = run_simulation(
        model, sc.settings, sc.initial.x, sc.initial.achieved,
        [&](double t, const Vector12&, const Input&) { return cursor.at(t); },
        [&](double t, const Vector12& x, const Input& achieved, const Input& cmd) {
          base.fill(row.data(), t, x, achieved, cmd);
          log->write_row(row.data(), row.size());
          ++rows_logged;
          t_logged = t;
        });
    stop_reason = result.reason;
    message = result.message;
    if (result.reason != StopReason::kCompleted) code = kExitFailure;
  } catch (const Interrupted& e) {
    stop_reason = StopReason::kInterrupted;
    message = std::string(e.what()) + " at t = " + std::to_string(t_logged) + " s; the log holds every row up to it";
    code = exit_code_for_signal(e.signal());
  } catch (const LogWriteError& e) {
    stop_reason = StopReason::kWriteError;
    message = e.what();
    code = kExitFailure;
  }
  if (log) {
    try {
      log->close();  // every complete row reaches the file, or the error is known
    } catch (const LogWriteError& e) {
      if (stop_reason != StopReason::kWriteError) {
        stop_reason = StopReason::kWriteError;
        message = e.what();
        if (code == kExitOk || code == kExitFailure) code = kExitFailure;
      }
    }
  }
  const bool write_failed = stop_reason == StopReason::kWriteError;
  const bool interrupted = stop_reason == StopReason::kInterrupted;
  const long rows_in_file = log ? log->rows_written() : 0;
  const double wall = record.elapsed();

  RunInfo& info = record.info();
  info.integrator = integrator_name(sc.settings.integrator);
  info.control_steps = write_failed ? rows_in_file : (interrupted ? rows_logged : result.control_steps);
  if (sc.settings.integrator == IntegratorKind::kRk4 && *info.control_steps > 0)
    info.integration_steps = (*info.control_steps - 1) * substeps_per_control(sc.settings);
  info.t_end = write_failed ? static_cast<double>(std::max(rows_in_file - 1, 0L)) * sc.settings.control_period
                            : (interrupted ? t_logged : result.t_end);
  info.extra["vehicle"] = sc.vehicle_file;
  info.extra["actuators"] = actuators_json(sc.settings.limits);
  info.extra["duration_s"] = sc.settings.duration;
  info.extra["step_s"] = sc.settings.dt;
  info.extra["control_period_s"] = sc.settings.control_period;
  info.extra["log_rows"] = rows_in_file;
  code = record.finish(code, stop_reason, message);

  if (code != kExitOk) {
    std::cerr << "error: " << opt.scenario << ": " << message << "\n"
              << "log up to t = " << *info.t_end << " s (" << rows_in_file << " rows) in " << log_path << "\n";
    return code;
  }
  if (!opt.quiet)
    std::cout << "simulated " << result.t_end << " s (" << result.control_steps << " control steps, "
            << info.integrator << ") in " << wall << " s; wrote " << log_path << "\n";
  return kExitOk;
}

std::function<int()> setup(CLI::App& app) {
  auto opt = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "Run an open-loop scenario and log the state");
  cmd->add_option("scenario", opt->scenario, "scenario file, or the name of a shipped scenario (e.g. straight_glide)")->required();
  cmd->add_option("--out", opt->out, "output directory for log.csv and run.json")->required();
  add_quiet_flag(cmd, opt->quiet);
  add_max_log_size_option(cmd, opt->max_log_bytes);
  return [opt] { return run_simulate(*opt); };
}

static RegisterCommand reg("simulate", setup);

}  // namespace
}  // namespace glidetrack::app
