// SPDX-License-Identifier: BSD-3-Clause
// glidetrack mission MISSION --out DIR [--law NAME]... [--no-plots] [--quiet] [--max-log-size BYTES]
// Flies a mission file (config/missions/*.yaml, or a shipped one by name; simulation/mission_file.h)
// with each of the guidance laws it names, or those of its guidance file that --law names, one
// after the other. Writes
// DIR/<law>/log.csv (the columns of mission_log_layout(), one row per control step),
// DIR/metrics.csv and DIR/metrics.md (simulation/mission_report.h), DIR/run.json with each
// law's stop reason (mission_complete, completed at the time limit, infeasible, non_finite)
// and the mission's waypoints, and unless --no-plots DIR/mission.png (scripts/plot_mission.py).
// Exit codes: 0 every law flew (an infeasible run is a result, not an error); 1 a run turned
// non-finite, an output could not be written or plotting failed; 2 bad input (a mission whose
// logs would exceed --max-log-size included); 130/143 on SIGINT/SIGTERM. A stopped run's log
// holds every row up to its last complete one.
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_support.h"
#include "command_registry.h"
#include "data_dir.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/simulation/mission_file.h"
#include "glidetrack/simulation/mission_report.h"
#include "glidetrack/util/format.h"
#include "glidetrack/util/interrupt.h"
#include "run_record.h"

namespace glidetrack::app {

namespace {

struct MissionOptions {
  std::string file;
  std::string out;
  std::vector<std::string> laws;
  bool no_plots = false;
  bool quiet = false;
  std::uint64_t max_log_bytes = kDefaultMaxLogBytes;
};

// The laws --law names, in its order, each a law of the guidance file; without --law the laws
// of the mission file.
std::vector<PathFollowerConfig> chosen_laws(const MissionFile& mf, const std::vector<std::string>& names) {
  if (names.empty()) return mf.laws;
  std::string known;
  for (const PathFollowerConfig& c : mf.guidance_laws) known += (known.empty() ? "" : ", ") + c.name;
  std::vector<PathFollowerConfig> out;
  for (const std::string& n : names) {
    for (const PathFollowerConfig& c : out)
      if (c.name == n) throw CLI::ValidationError("--law", "expected each law once, got '" + n + "' again");
    bool found = false;
    for (const PathFollowerConfig& c : mf.guidance_laws)
      if (c.name == n) out.push_back(c), found = true;
    if (!found)
      throw CLI::ValidationError("--law",
                                 "expected a law of " + mf.guidance_file + " (" + known + "), got '" + n + "'");
  }
  return out;
}

// What the figure draws besides the logs: the waypoints, the switch radius, the loiter and the
// current [m/s] at the surface with its shear [1/s].
Json mission_json(const MissionFile& mf, const MissionPath& path) {
  const Mission& m = mf.mission;
  Json waypoints = Json::array();
  for (const Eigen::Vector3d& w : m.waypoints) waypoints.push_back(Json::array({w[0], w[1], w[2]}));
  Json j = {{"waypoints", waypoints},
            {"depth", m.depth == MissionDepth::kYoyo ? "yoyo" : "waypoints"},
            {"speed", m.speed},
            {"switch_radius", m.switch_radius},
            {"time_limit", m.time_limit},
            {"progress_window", m.progress_window},
            {"path_length", path.total_length()}};
  if (m.depth == MissionDepth::kYoyo || path.has_loiter())
    j["band"] = {{"min", m.depth_min}, {"max", m.depth_max}, {"glide_angle", m.glide_angle}};
  if (mf.current.kind != CurrentModel::Kind::kNone)
    j["current"] = {{"velocity", Json::array({mf.current.mean[0], mf.current.mean[1], mf.current.mean[2]})},
                    {"shear", Json::array({mf.current.shear[0], mf.current.shear[1], mf.current.shear[2]})}};
  if (path.has_loiter())
    j["loiter"] = {{"centre", Json::array({path.loiter_centre()[0], path.loiter_centre()[1]})},
                   {"radius", m.loiter_radius},
                   {"duration", m.loiter_duration}};
  return j;
}

int run_mission_command(MissionOptions opt) {
  opt.file = resolve_config(opt.file, "missions", "mission");
  const MissionFile mf = load_mission_file(opt.file);
  const std::vector<PathFollowerConfig> laws = chosen_laws(mf, opt.laws);

  // One log per law of one row per control step: refuse a mission whose logs cannot fit.
  const long periods = control_periods(mf.sim);
  std::size_t columns = 0;
  for (const PathFollowerConfig& c : laws) columns = std::max(columns, mission_log_layout(mf.sim.limits, c.law).size());
  require_log_fits(
      static_cast<double>(laws.size()) * static_cast<double>(periods + 1), columns, opt.max_log_bytes,
      [&] { return ConfigNode::load_file(opt.file).at("mission").at("time_limit"); },
      std::to_string(laws.size()) + " logs of up to " + std::to_string(periods + 1) + " rows of " +
          std::to_string(columns) + " columns");

  const std::filesystem::path out = prepare_output_dir(opt.out);
  RunRecord record("mission", opt.file, out);
  const GliderModel model(mf.vehicle);
  const MissionPath path(mf.mission, mf.x0[kZ]);
  RunInfo& info = record.info();
  info.integrator = integrator_name(mf.sim.integrator);
  Json& extra = record.extra();
  extra["vehicle"] = mf.vehicle_file;
  extra["guidance"] = mf.guidance_file;
  extra["actuators"] = actuators_json(mf.sim.limits);
  extra["step_s"] = mf.sim.dt;
  extra["control_period_s"] = mf.sim.control_period;
  extra["mission"] = mission_json(mf, path);

  std::vector<MissionLawRun> runs;
  Json run_results = Json::array();
  long control_steps = 0;
  double t_end = 0.0;
  // The log being written: its law, rows handed to it and the time of the last one.
  std::string law_name;
  long rows = 0;
  double t_logged = 0.0;
  std::unique_ptr<CsvLog> log;
  long rows_in_file = 0;  // of the log closed last
  auto close_log = [&] {
    if (!log) return;
    const std::unique_ptr<CsvLog> l = std::move(log);
    try {
      l->close();  // every complete row reaches the file, or LogWriteError says why
    } catch (const LogWriteError&) {
      rows_in_file = l->rows_written();
      throw;
    }
    rows_in_file = l->rows_written();
  };
  try {
    for (const PathFollowerConfig& law : laws) {
      law_name = law.name;
      rows = 0;
      t_logged = 0.0;
      const std::filesystem::path dir = out / law.name;
      std::filesystem::create_directories(dir);
      const LogLayout layout = mission_log_layout(mf.sim.limits, law.law);
      const std::size_t t_col = layout.at("t");
      log = std::make_unique<CsvLog>((dir / "log.csv").string(), layout.names());
      MissionLawRun run{law.name, law.law, {}};
      run.result = run_mission(model, model, path, law, mf.sim, mf.current, mf.x0, mf.u0, [&](const LogRow& row) {
        log->write_row(row.data(), row.size());
        ++rows;
        t_logged = row.data()[t_col];
      });
      close_log();
      control_steps += rows;
      t_end = std::max(t_end, t_logged);
      run_results.push_back({{"law", law.name},
                             {"guidance_law", to_string(law.law)},
                             {"stop_reason", to_string(run.result.reason)},
                             {"message", run.result.message},
                             {"control_steps", rows},
                             {"t_end", t_logged},
                             {"log", law.name + "/log.csv"}});
      runs.push_back(run);
      if (!opt.quiet) {
        const MissionMetrics& m = run.result.metrics;
        std::cout << law.name << ": " << to_string(run.result.reason) << " at t = " << significant(m.time, 6)
                  << " s, RMS y_e " << significant(m.rms_cross, 4) << " m, RMS e_v " << significant(m.rms_vertical, 4)
                  << " m, " << m.reached << "/" << m.waypoints << " waypoints reached\n";
      }
    }
    write_text_file((out / "metrics.csv").string(), mission_metrics_csv(runs, mf.sim.limits));
    write_text_file((out / "metrics.md").string(), mission_metrics_markdown(mf, runs));
  } catch (const Interrupted& e) {
    try {
      close_log();
    } catch (const LogWriteError&) {
      // the interruption is what the record says; the log holds its complete rows
    }
    const std::string message = std::string(e.what()) + " in law " + law_name +
                                " at t = " + significant(t_logged, 6, kInMessage) +
                                " s; its log holds every row up to it; metrics.csv and metrics.md not written";
    std::cerr << "error: " << opt.file << ": " << message << "\n";
    info.control_steps = control_steps + rows;
    info.t_end = std::max(t_end, t_logged);
    extra["runs"] = run_results;
    return record.finish(exit_code_for_signal(e.signal()), StopReason::kInterrupted, message);
  } catch (const LogWriteError& e) {
    const bool in_a_log = log != nullptr;  // else metrics.csv or metrics.md
    try {
      close_log();
    } catch (const LogWriteError&) {
      // the first error is the one reported
    }
    std::cerr << "error: " << opt.file << ": " << e.what() << "\n";
    info.control_steps = control_steps + (in_a_log ? rows_in_file : 0);
    extra["runs"] = run_results;
    return record.finish(kExitFailure, StopReason::kWriteError, e.what());
  }
  const double sim_wall = record.elapsed();

  bool non_finite = false;
  for (const MissionLawRun& r : runs) non_finite = non_finite || r.result.reason == StopReason::kNonFinite;
  for (const MissionLawRun& r : runs)
    if (r.result.reason == StopReason::kNonFinite) std::cerr << "error: " << r.law << ": " << r.result.message << "\n";

  info.control_steps = control_steps;
  info.t_end = t_end;
  extra["runs"] = run_results;
  extra["simulation_wall_time_s"] = sim_wall;
  const StopReason reason = non_finite ? StopReason::kNonFinite : StopReason::kCompleted;
  int plot_status = 0;
  if (!opt.no_plots) {
    extra["plots"] = "drawing";
    record.write_before_figures(reason);  // the figure reads the waypoints and the actuators from run.json
    plot_status = run_plot_script("plot_mission.py", opt.out, opt.quiet);
  }
  extra["plots"] = opt.no_plots ? "skipped" : (plot_status == 0 ? "written" : "failed");
  const int code = record.finish(non_finite || plot_status != 0 ? kExitFailure : kExitOk, reason);
  if (!opt.quiet)
    std::cout << "mission written to " << opt.out << " (" << runs.size() << " laws, " << significant(sim_wall, 3)
              << " s simulation)\n";
  return code;
}

std::function<int()> setup(CLI::App& app) {
  auto opt = std::make_shared<MissionOptions>();
  CLI::App* cmd = app.add_subcommand("mission", "Fly a mission file with each of its guidance laws");
  cmd->add_option("mission", opt->file, "mission file, or the name of a shipped mission (e.g. seawing_square)")
      ->required();
  cmd->add_option("--out", opt->out, "output directory for the logs, metrics.csv, metrics.md and run.json")->required();
  cmd->add_option("--law", opt->laws,
                  "a law of the mission's guidance file to fly (repeat for more; default: the laws the mission names)")
      ->allow_extra_args(false);  // one name per --law, so a positional after it stays one
  cmd->add_flag("--no-plots", opt->no_plots, "Skip the figure");
  add_quiet_flag(cmd, opt->quiet);
  add_max_log_size_option(cmd, opt->max_log_bytes);
  return [opt] { return run_mission_command(*opt); };
}

RegisterCommand reg("mission", setup);

}  // namespace
}  // namespace glidetrack::app
