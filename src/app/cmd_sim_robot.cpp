// SPDX-License-Identifier: BSD-3-Clause
// glidetrack sim-robot CONFIG.yaml --port N [--out DIR] [--port-file FILE] [--lifetime S]
// The simulated robot server (docs/robot.md): the robot server's text protocol on
// 127.0.0.1:N, backed by the plant and the sensor models. --port 0 picks a free port; the
// chosen port is printed ("listening on 127.0.0.1:PORT") and, with --port-file, written to
// FILE (atomically) for scripts and tests. Runs until SIGINT/SIGTERM or --lifetime seconds.
#include <signal.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli_support.h"
#include "command_registry.h"
#include "data_dir.h"
#include "telemetry_options.h"
#include "glidetrack/robot/robot_config.h"
#include "glidetrack/util/interrupt.h"

namespace glidetrack::app {
namespace {

struct SimRobotOptions {
  std::string config;
  int port = 5005;
  std::string out;
  std::string port_file;
  double lifetime = 0.0;
  std::uint64_t seed = 0;
  CLI::Option* seed_option = nullptr;
  bool quiet = false;
  TelemetryOptions telemetry;
};

int run_sim_robot(const SimRobotOptions& opt) {
  SimRobotConfig cfg = load_sim_robot_config(resolve_config(opt.config, "robot", "config"));
  if (opt.seed_option->count() > 0) cfg.sensor_seed = opt.seed;
  const GliderModel model(cfg.vehicle);
  SimRobotServer server(model, cfg.wiring, cfg.sensors, cfg.tank, cfg.sensor_seed, cfg.initial.x, cfg.initial.achieved,
                        cfg.server, opt.port);
  if (!opt.port_file.empty()) check_output_file(opt.port_file, "--port-file");
  if (!opt.out.empty()) {
    prepare_output_dir(opt.out);
    server.open_log((std::filesystem::path(opt.out) / "plant.csv").string());
    server.open_events((std::filesystem::path(opt.out) / "events.log").string(), !opt.quiet);
  } else {
    server.open_events("", !opt.quiet);
  }
  if (!opt.port_file.empty()) write_port_file(opt.port_file, server.port(), "--port-file");
  check_telemetry_options(opt.telemetry);
  const std::unique_ptr<TelemetryServer> telemetry =
      start_telemetry(opt.telemetry, cfg.vehicle.actuators, "sim-robot", "/plant", false, opt.quiet);
  if (telemetry) server.add_observer(*telemetry);
  if (!opt.quiet)
    std::cout << "sim-robot: listening on 127.0.0.1:" << server.port() << " ("
              << (cfg.server.stepped ? "stepped clock" : "free-running clock, speed " + std::to_string(cfg.server.speed))
              << ")" << std::endl;
  // SIGINT/SIGTERM (cli_support.h) set the stop request; the server polls it every 50 ms.
  std::atomic<bool> stop{false};
  server.run(stop, g_interrupt_signal, opt.lifetime > 0.0 ? opt.lifetime : 1e12);
  const SimServerStats& s = server.stats();
  if (opt.quiet) return kExitOk;
  std::cout << "sim-robot: stopped at t = " << server.time() << " s; " << s.connections << " connections, "
            << s.reads << " reads, " << s.commands << " commands (" << s.commands_rejected << " rejected), " << s.steps
            << " steps, " << s.invalid_lines << " invalid lines, " << s.faults << " faults" << std::endl;
  return kExitOk;
}

std::function<int()> setup(CLI::App& app) {
  auto opt = std::make_shared<SimRobotOptions>();
  CLI::App* cmd = app.add_subcommand("sim-robot", "Serve the robot protocol from a simulated robot");
  cmd->add_option("config", opt->config, "server config, or the name of a shipped one (e.g. sim_tank)")->required();
  cmd->add_option("--port", opt->port, "TCP port on 127.0.0.1; 0 picks a free one")->check(CLI::Range(0, 65535));
  cmd->add_option("--out", opt->out, "output directory for plant.csv and events.log");
  cmd->add_option("--port-file", opt->port_file, "write the listening port to this file");
  cmd->add_option("--lifetime", opt->lifetime, "stop after this many wall-clock seconds (default: until a signal)")
      ->check(finite_positive())
      ->default_str("");
  opt->seed_option = add_seed_option(cmd, opt->seed, "the sensor noise and garbage lines (default: the config's seed)");
  opt->seed_option->default_str("");
  add_telemetry_options(cmd, opt->telemetry);
  add_quiet_flag(cmd, opt->quiet)->description("no events on stderr and no summary on stdout (errors still on stderr)");
  return [opt] { return run_sim_robot(*opt); };
}

static RegisterCommand reg("sim-robot", setup);

}  // namespace
}  // namespace glidetrack::app
