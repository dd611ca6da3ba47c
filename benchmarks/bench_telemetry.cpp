// SPDX-License-Identifier: BSD-3-Clause
// What live telemetry costs the control thread (docs/performance.md, "Telemetry"): one row
// handed to the server, a copy into its ring. The server thread's encoding of a row is
// BM_LogMcapRowRobot (bench_mcap.cpp): the same channels.
#include <benchmark/benchmark.h>

#include <chrono>
#include <thread>
#include <vector>

#include "glidetrack/robot/robot_runtime.h"
#include "glidetrack/robot/telemetry_server.h"

using namespace glidetrack;

namespace {

std::vector<double> row_of_runtime_log() {
  std::vector<double> row(runtime_log_columns().size());
  for (std::size_t i = 0; i < row.size(); ++i) row[i] = 0.1 + 1.0 / 3.0 * static_cast<double>(i);
  return row;
}

// The control thread: TelemetryServer::row() for one runtime row. Every 512 rows the timer
// stops while the server thread drains its ring, as it does between two 10 Hz cycles.
void BM_TelemetryRowPublish(benchmark::State& st) {
  TelemetrySettings s;
  s.port = 0;
  s.poll_period = 0.001;
  TelemetryServer server(s, ActuatorLimits::paper());
  server.begin(runtime_log_columns());
  const std::vector<double> row = row_of_runtime_log();
  long k = 0;
  for (auto _ : st) {
    server.row(row.data(), row.size());
    if (++k % 512 == 0) {
      st.PauseTiming();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      st.ResumeTiming();
    }
  }
  if (server.ring_drops() > 0) st.SkipWithError("the ring overflowed: the figure would be the drop path's");
}
BENCHMARK(BM_TelemetryRowPublish)->Iterations(51200);

}  // namespace
