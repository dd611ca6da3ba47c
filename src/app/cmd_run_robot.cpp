// SPDX-License-Identifier: BSD-3-Clause
// glidetrack run-robot CONFIG.yaml --out DIR [--host H] [--port N] [--duration S] [--fsync-every N]
// The 10 Hz control runtime of the robot (docs/robot.md): connects to a robot server over
// TCP and runs read sensors -> estimate -> control -> command every period, logging every
// cycle to DIR/log.csv, events to DIR/events.log and a summary with loop timing to
// DIR/run.json. Every row reaches the kernel as its cycle ends; --fsync-every N (or the config's
// log.fsync_every) syncs the log to storage every N rows. SIGINT/SIGTERM end the run with the
// safe state commanded.
// Exit 0: mission complete; 1: failsafe (an implausible clock and a log write error included)
// or no connection; 2: bad input; 130/143: stopped by SIGINT/SIGTERM (stop_reason interrupted).
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "cli_support.h"
#include "command_registry.h"
#include "data_dir.h"
#include "run_record.h"
#include "telemetry_options.h"
#include "glidetrack/io/run_info.h"
#include "glidetrack/io/sha256.h"
#include "glidetrack/robot/mcap_recorder.h"
#include "glidetrack/robot/robot_config.h"
#include "glidetrack/util/format.h"
#include "glidetrack/util/interrupt.h"
#include "glidetrack/util/wall_clock.h"

namespace glidetrack::app {


namespace {

struct RunRobotOptions {
  std::string config;
  std::string out;
  std::string host;
  int port = 0;
  double duration = 0.0;
  long fsync_every = -1;  // -1: the config's log.fsync_every
  bool quiet = false;
  std::uint64_t max_log_bytes = kDefaultMaxLogBytes;
  double pace = 0.0;
  bool mcap = false;
  TelemetryOptions telemetry;
};

void add_timing(RunInfo& info, const char* name, const Percentiles& p) {
  const std::string n(name);
  info.extra[n + "_p50_s"] = p.p50;
  info.extra[n + "_p99_s"] = p.p99;
  info.extra[n + "_max_s"] = p.max;
}

int run_robot(const RunRobotOptions& opt) {
  const std::string config_file = resolve_config(opt.config, "robot", "config");
  RunRobotConfig cfg = load_run_robot_config(config_file);
  if (!opt.host.empty()) cfg.link.host = opt.host;
  if (opt.port != 0) cfg.link.port = opt.port;
  if (opt.duration > 0.0) cfg.runtime.duration = opt.duration;
  cfg.runtime.pace = opt.pace;
  check_telemetry_options(opt.telemetry);
  if (opt.fsync_every >= 0) cfg.runtime.fsync_every = opt.fsync_every;

  validate(cfg.runtime);
  // One log row per cycle, at most max_runtime_cycles() of them: refuse before connecting.
  const long max_cycles = max_runtime_cycles(cfg.runtime, cfg.failsafe.hold);
  const std::size_t columns = runtime_log_columns().size();
  const std::string what = std::to_string(max_cycles) + " cycles of " + std::to_string(columns) + " columns";
  if (opt.duration > 0.0)
    require_log_fits(static_cast<double>(max_cycles), columns, opt.max_log_bytes, "--duration",
                     shortest_decimal(opt.duration) + " s", what);
  require_log_fits(
      static_cast<double>(max_cycles), columns, opt.max_log_bytes,
      [&] { return ConfigNode::load_file(config_file).at("loop").at("duration"); }, what);

  const GliderModel model(cfg.vehicle);
  const std::unique_ptr<Estimator> estimator = make_estimator(model, cfg.estimator);
  std::unique_ptr<Controller> controller = make_controller(cfg.controller, model);
  FailsafeMonitor failsafe(cfg.failsafe);
  const TextProtocol protocol(cfg.protocol);
  RobotLink link(protocol, cfg.link);
  RobotCycle cycle(*estimator, *controller, *cfg.reference, cfg.wiring, failsafe, cfg.runtime.metric_errors,
                     1.0 / cfg.runtime.rate);
  RobotRuntime runtime(link, cycle, cfg.runtime);
  const std::unique_ptr<TelemetryServer> telemetry =
      start_telemetry(opt.telemetry, cfg.vehicle.actuators, "run-robot", "", true, opt.quiet);
  if (telemetry) runtime.add_observer(*telemetry);

  const std::filesystem::path out = prepare_output_dir(opt.out);
  RunRecord record("run-robot", config_file, out);
  runtime.open_log((out / "log.csv").string());
  runtime.open_events((out / "events.log").string(), !opt.quiet);
  // The run recorded live as MCAP (docs/robot.md): its open chunk reaches the file every second.
  std::unique_ptr<McapRecorder> mcap;
  if (opt.mcap) {
    mcap = std::make_unique<McapRecorder>((out / "log.mcap").string(),
                                          std::max(1L, std::lround(cfg.runtime.rate)));
    runtime.add_observer(*mcap);
  }

  State x0;
  x0.x = cfg.launch.x;
  // SIGINT/SIGTERM (cli_support.h) set the stop request; the runtime polls it every cycle.
  const RuntimeResult r = runtime.run(x0, cfg.launch.achieved, g_interrupt_signal);
  RunInfo& info = record.info();
  info.control_steps = r.cycles;
  info.t_end = r.t_end;
  StopReason reason = StopReason::kFailsafe;
  if (r.completed)
    reason = StopReason::kCompleted;
  else if (r.failsafe == FailsafeReason::kSignal)
    reason = StopReason::kInterrupted;
  else if (r.failsafe == FailsafeReason::kLogWrite)
    reason = StopReason::kWriteError;
  else if (r.failsafe == FailsafeReason::kClock)
    reason = StopReason::kClock;
  else if (r.cycles == 0)
    reason = StopReason::kNoConnection;
  info.extra["vehicle"] = cfg.vehicle_file;
  info.extra["actuators"] = actuators_json(cfg.vehicle.actuators);
  info.extra["controller"] = cfg.controller.name;
  info.extra["reference"] = cfg.reference_name;
  info.extra["server"] = cfg.link.host + ":" + std::to_string(cfg.link.port);
  info.extra["failsafe"] = failsafe_reason_name(r.failsafe);
  info.extra["failsafe_time_s"] = r.failsafe_time;
  info.extra["rate_hz"] = cfg.runtime.rate;
  // The time base of the log (docs/robot.md, "Time"): t runs on this clock; t_wall counts from
  // the anchor's monotonic instant, and t_unix is the anchor's Unix time plus t_wall's clock.
  info.extra["clock"] = cfg.runtime.clock == ClockSource::kLocal ? "local" : r.stepped ? "server, stepped" : "server";
  info.extra["t_wall_origin_unix_s"] = r.anchor.unix_s;
  info.extra["mission_start_unix_s"] = std::isfinite(r.t0_unix) ? Json(r.t0_unix) : Json();
  info.extra["mission_start_utc"] = std::isfinite(r.t0_unix) ? Json(utc_iso8601(r.t0_unix)) : Json();
  info.extra["fsync_every"] = cfg.runtime.fsync_every;
  add_timing(info, "period_jitter", r.timing.period_error);
  add_timing(info, "start_lateness", r.timing.start_lateness);
  add_timing(info, "cycle_compute", r.timing.compute);
  info.extra["overruns"] = r.timing.overruns;
  info.extra["skipped_deadlines"] = r.timing.skipped_deadlines;
  info.extra["read_timeouts"] = r.link.read_timeouts;
  info.extra["late_replies_dropped"] = r.link.late_dropped;
  info.extra["commands_sent"] = r.link.commands_sent;
  info.extra["reconnects"] = r.link.connects > 0 ? r.link.connects - 1 : 0;
  if (mcap) {
    info.extra["mcap"] = mcap->path();
    info.extra["mcap_messages"] = mcap->messages();
  }
  if (telemetry) {
    telemetry->stop();  // sends what is queued, at most a second
    info.extra["telemetry_port"] = telemetry->port();
    info.extra["telemetry_sessions"] = telemetry->sessions();
    info.extra["telemetry_dropped"] = telemetry->dropped();
    info.extra["telemetry_ring_drops"] = telemetry->ring_drops();
  }
  int code = kExitFailure;
  if (r.completed) code = kExitOk;
  if (r.failsafe == FailsafeReason::kSignal) code = exit_code_for_signal(interrupt_requested());
  code = record.finish(code, reason, r.message);

  const bool ok = r.completed || r.failsafe == FailsafeReason::kSignal;
  if (!ok && opt.quiet) std::cerr << "run-robot: " << r.message << "\n";
  if (opt.quiet) return code;
  const TimingSummary& tm = r.timing;
  std::cout << "run-robot: " << r.cycles << " cycles, t_end = " << r.t_end << " s, "
            << (r.completed ? "mission complete" : r.message) << "\n"
            << "  loop period jitter p50/p99/max = " << tm.period_error.p50 * 1e3 << " / " << tm.period_error.p99 * 1e3
            << " / " << tm.period_error.max * 1e3 << " ms; start lateness p50/p99/max = "
            << tm.start_lateness.p50 * 1e3 << " / " << tm.start_lateness.p99 * 1e3 << " / "
            << tm.start_lateness.max * 1e3 << " ms; overruns " << tm.overruns << "; skipped " << tm.skipped_deadlines
            << "\n  wrote " << (out / "log.csv").string() << "\n";
  return code;
}

std::function<int()> setup(CLI::App& app) {
  auto opt = std::make_shared<RunRobotOptions>();
  CLI::App* cmd = app.add_subcommand("run-robot", "Run the 10 Hz control runtime against a robot server");
  cmd->add_option("config", opt->config, "runtime config, or the name of a shipped one (e.g. run_eq21)")->required();
  cmd->add_option("--out", opt->out, "output directory for log.csv, events.log and run.json")->required();
  cmd->add_option("--host", opt->host, "robot server address (default: the config's robot.host)");
  cmd->add_option("--port", opt->port, "robot server port (default: the config's robot.port)")
      ->check(CLI::Range(1, 65535))
      ->default_str("");
  cmd->add_option("--duration", opt->duration, "mission length [s] (default: the config's loop.duration)")
      ->default_str("")
      ->check(finite_positive());
  cmd->add_option("--pace", opt->pace,
                  "stepped server clock: at most this many mission seconds per wall-clock second, to watch a "
                  "stepped run live (default: as fast as both sides compute)")
      ->check(finite_positive())
      ->default_str("");
  cmd->add_flag("--mcap", opt->mcap,
                "also record the run live as MCAP, DIR/log.mcap: the channels of glidetrack export, for Foxglove and "
                "PlotJuggler");
  add_telemetry_options(cmd, opt->telemetry);
  cmd->add_option("--fsync-every", opt->fsync_every,
                  "sync log.csv and events.log to storage every N rows; 0: never (the rows reach the kernel "
                  "every cycle either way; default: the config's log.fsync_every, else 0)")
      ->check(CLI::Range(0L, kMaxSyncEvery))
      ->default_str("");
  add_max_log_size_option(cmd, opt->max_log_bytes);
  add_quiet_flag(cmd, opt->quiet)->description("no events on stderr and no summary on stdout (why a run failed still on stderr)");
  return [opt] { return run_robot(*opt); };
}

static RegisterCommand reg("run-robot", setup);

}  // namespace
}  // namespace glidetrack::app
