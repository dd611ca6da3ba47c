// SPDX-License-Identifier: BSD-3-Clause
#include "telemetry_options.h"

#include <boost/asio/ip/address.hpp>
#include <filesystem>
#include <iostream>

#include "cli_support.h"
#include "glidetrack/io/csv_log.h"

namespace glidetrack::app {

void add_telemetry_options(CLI::App* cmd, TelemetryOptions& o) {
  o.port_option = cmd->add_option("--telemetry-port", o.port,
                                  "serve live telemetry (Foxglove WebSocket protocol) and the live page on this port; "
                                  "0 picks a free one (docs/robot.md, \"Live view\")")
                      ->check(CLI::Range(0, 65535))
                      ->default_str("");
  cmd->add_option("--telemetry-bind", o.bind,
                  "address the telemetry listens on (default 127.0.0.1; the telemetry has no authentication)")
      ->needs(o.port_option);
  cmd->add_option("--telemetry-port-file", o.port_file, "write the telemetry port to this file")->needs(o.port_option);
}

void check_telemetry_options(const TelemetryOptions& o) {
  if (!o.enabled()) return;
  boost::system::error_code ec;
  boost::asio::ip::make_address(o.bind, ec);
  if (ec) throw CLI::ValidationError("--telemetry-bind", "expected an IPv4 or IPv6 address, got '" + o.bind + "'");
  if (!o.port_file.empty()) check_output_file(o.port_file, "--telemetry-port-file");
}

std::unique_ptr<TelemetryServer> start_telemetry(const TelemetryOptions& o, const ActuatorLimits& limits,
                                                 const std::string& name, const std::string& prefix,
                                                 bool state_is_estimate, bool quiet) {
  if (!o.enabled()) return nullptr;
  TelemetrySettings s;
  s.bind = o.bind;
  s.port = o.port;
  s.name = name;
  s.topic_prefix = prefix;
  s.state_is_estimate = state_is_estimate;
  std::unique_ptr<TelemetryServer> server;
  try {
    server = std::make_unique<TelemetryServer>(s, limits);
  } catch (const std::runtime_error& e) {
    throw CLI::ValidationError("--telemetry-port", e.what());
  }
  if (!o.port_file.empty()) write_port_file(o.port_file, server->port(), "--telemetry-port-file");
  const boost::asio::ip::address address = boost::asio::ip::make_address(o.bind);
  if (!address.is_loopback())
    std::cerr << name << ": warning: telemetry listens on " << o.bind
              << ", not loopback; it has no authentication: anyone who can reach this port sees the run\n";
  if (!quiet) std::cout << name << ": live view on http://" << o.bind << ":" << server->port() << "/" << std::endl;
  return server;
}

void write_port_file(const std::string& path, int port, const std::string& option) {
  const std::string tmp = path + ".tmp";
  try {
    write_text_file(tmp, std::to_string(port) + "\n");
  } catch (const std::exception& e) {
    throw CLI::ValidationError(option, e.what());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw CLI::ValidationError(option, "cannot write '" + path + "': " + ec.message());
}

}  // namespace glidetrack::app
