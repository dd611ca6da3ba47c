// SPDX-License-Identifier: BSD-3-Clause
// Live telemetry of a run (docs/robot.md, "Live view"): a WebSocket server that speaks the
// Foxglove WebSocket protocol (subprotocol foxglove.websocket.v1: serverInfo, advertise,
// subscribe/unsubscribe, binary message data), so Foxglove connects to it as it is, and an HTTP
// server on the same port for the built-in page (GET /), which draws the path against the
// reference, depth, pitch, each actuator against its limits, the failsafe and link state and
// the loop timing, live.
//
// Threads: the control thread calls row() and event() (RowObserver), which copy into
// preallocated rings and return; nothing there blocks or allocates. The server's own thread
// drains the rings every poll_period, encodes each row once per channel -- the channels and
// schemas of loop/log_mcap.h, the same as `glidetrack export` writes to MCAP -- and queues it to
// every client subscribed to it. A client's queue is bounded (queue_bytes): a
// slow or stalled client loses messages (counted in dropped()), never delays a control cycle
// or another client. Rows the server thread has not drained when the ring is full are lost too
// (ring_drops()).
//
// The server has no authentication: it binds to loopback unless told otherwise.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "glidetrack/model/actuator_limits.h"
#include "glidetrack/robot/runtime_observer.h"

namespace glidetrack {

struct TelemetrySettings {
  std::string bind = "127.0.0.1";     ///< address to listen on; loopback unless asked otherwise
  int port = 8765;                    ///< TCP port; 0 picks a free one
  std::string name = "glidetrack";    ///< serverInfo name
  std::string topic_prefix;           ///< before every topic ("/plant" for the simulated robot's truth)
  bool state_is_estimate = false;     ///< the log's state columns are an estimate (run-robot)
  int max_clients = 16;               ///< more are refused with HTTP 503, >= 1
  std::size_t queue_bytes = 4u << 20; ///< most bytes queued to one client [B]
  std::size_t ring_rows = 1024;       ///< rows between two polls of the server thread, >= 2
  double poll_period = 0.02;          ///< [s], > 0
  double linger = 1.0;                ///< at stop, most time spent sending what is queued [s]
};

/// Throws std::invalid_argument on a bad value.
void validate(const TelemetrySettings& s);

class TelemetryServer : public RowObserver {
 public:
  /// Listens at once (throws std::runtime_error naming the address if it cannot) and starts
  /// the server thread. limits go into serverInfo's metadata (actuator_limits, JSON).
  TelemetryServer(const TelemetrySettings& settings, const ActuatorLimits& limits);
  /// stop().
  ~TelemetryServer() override;
  TelemetryServer(const TelemetryServer&) = delete;
  TelemetryServer& operator=(const TelemetryServer&) = delete;

  /// The port listened on (the one picked for port 0).
  int port() const;
  /// Sends what is queued (at most `linger` seconds), closes every client and joins the thread.
  void stop();

  void begin(const std::vector<std::string>& columns) override;
  void row(const double* values, std::size_t n) override;
  void event(double t, const std::string& text) override;
  void end() override;

  /// Messages not sent to a client whose queue was full, over all clients.
  std::uint64_t dropped() const;
  /// Rows lost because the ring was full.
  std::uint64_t ring_drops() const;
  /// Clients connected over the server's life (WebSocket sessions).
  std::uint64_t sessions() const;
  /// Clients connected now.
  int clients() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace glidetrack
