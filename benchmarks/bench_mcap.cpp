// SPDX-License-Identifier: BSD-3-Clause
// MCAP costs (docs/performance.md, "MCAP export"): one McapWriter::write_message of a message
// the size of a state message, chunk writes, CRCs and message indexes amortised in; and one
// LogMcap::write_row, every channel of one log row formatted as JSON and written, for a
// simulate log (base columns) and for the robot runtime's log, the cost a live recorder pays
// per control cycle. Files go to /tmp and are rewritten from the start each run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "glidetrack/io/mcap_writer.h"
#include "glidetrack/loop/log_layout.h"
#include "glidetrack/loop/log_mcap.h"
#include "glidetrack/robot/robot_runtime.h"

using namespace glidetrack;

namespace {

// A /state message of a simulate run, as LogMcap writes it (270 bytes).
const std::string kStateMessage =
    R"({"timestamp":{"sec":312,"nsec":500000000},"t":312.5,"x":14.038746812938071,"y":-0.0003175413227164471,)"
    R"("z":4.985839004066612,"phi":-0.00010230577340711378,"theta":-0.5141734985021133,"psi":0.0000871302911487838,)"
    R"("v1":0.04426101808963553,"v2":0.0000065719,"v3":0.001,"w1":0.0,"w2":0.0,"w3":0.0})";

void BM_McapWriteMessage(benchmark::State& state) {
  McapWriter w("/tmp/glidetrack_bench_message.mcap");
  const std::uint16_t c = w.add_channel(0, "/state", "json");
  std::uint64_t t = 0;
  for (auto _ : state) {
    w.write_message(c, t, t, kStateMessage);
    t += 10000000;
  }
  w.close();
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * kStateMessage.size()));
}
BENCHMARK(BM_McapWriteMessage);

// One row of plausible values for `columns` (a glide, a few NaN where the robot logs them).
std::vector<double> row_of(const std::vector<std::string>& columns) {
  std::vector<double> row(columns.size());
  for (std::size_t i = 0; i < row.size(); ++i) row[i] = 0.1 * std::sin(1.0 + 0.37 * static_cast<double>(i));
  return row;
}

void log_rows(benchmark::State& state, const std::vector<std::string>& columns, bool estimate) {
  McapWriter w("/tmp/glidetrack_bench_rows.mcap");
  LogMcapSettings s;
  s.state_is_estimate = estimate;
  LogMcap channels(w, columns, s);
  std::vector<double> row = row_of(columns);
  std::uint64_t t = 0;
  for (auto _ : state) {
    row[0] = static_cast<double>(t) * 1e-9;
    channels.write_row(row.data(), row.size(), t);
    t += 100000000;
  }
  w.close();
  state.counters["channels"] = static_cast<double>(channels.topics().size());
  state.counters["bytes_per_row"] = static_cast<double>(w.bytes_written()) / static_cast<double>(state.iterations());
}

void BM_LogMcapRowSimulate(benchmark::State& state) { log_rows(state, base_log_columns(), false); }
BENCHMARK(BM_LogMcapRowSimulate);

void BM_LogMcapRowRobot(benchmark::State& state) { log_rows(state, runtime_log_columns(), true); }
BENCHMARK(BM_LogMcapRowRobot);

}  // namespace
