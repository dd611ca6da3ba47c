// SPDX-License-Identifier: BSD-3-Clause
// The live-telemetry options of run-robot and sim-robot (docs/robot.md, "Live view"):
//   --telemetry-port N        serve the Foxglove WebSocket protocol and the live page on port N
//                             (0 picks a free one); without it no server runs
//   --telemetry-bind ADDR     the address to listen on: 127.0.0.1 unless given; any other
//                             address is warned about, as the telemetry has no authentication
//   --telemetry-port-file F   write the port listened on to F
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "glidetrack/robot/telemetry_server.h"

namespace glidetrack::app {

struct TelemetryOptions {
  int port = 0;
  std::string bind = "127.0.0.1";
  std::string port_file;
  CLI::Option* port_option = nullptr;
  bool enabled() const { return port_option != nullptr && port_option->count() > 0; }
};

void add_telemetry_options(CLI::App* cmd, TelemetryOptions& o);

/// Checks the options before a run starts (CLI::ValidationError naming the option).
void check_telemetry_options(const TelemetryOptions& o);

/// The server the options ask for, listening, or nullptr without --telemetry-port. prefix goes
/// before every topic ("/plant" for the simulated robot's truth); state_is_estimate for a log
/// whose state columns are an estimate (run-robot). Prints where it listens unless quiet, and
/// the no-authentication warning for an address that is not loopback.
std::unique_ptr<TelemetryServer> start_telemetry(const TelemetryOptions& o, const ActuatorLimits& limits,
                                                 const std::string& name, const std::string& prefix,
                                                 bool state_is_estimate, bool quiet);

/// Writes port and a newline to path through a temporary file, so a reader sees all of it or
/// nothing. CLI::ValidationError naming option if it cannot.
void write_port_file(const std::string& path, int port, const std::string& option);

}  // namespace glidetrack::app
