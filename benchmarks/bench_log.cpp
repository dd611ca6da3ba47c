// SPDX-License-Identifier: BSD-3-Clause
// The cost of one row of the robot runtime's log (docs/performance.md, "Durable logs"), per
// policy (io/csv_log.h, LogPolicy):
//   BM_RobotLogRow/write_every_row:0/sync_every:0    buffered, as batch runs log
//   BM_RobotLogRow/write_every_row:1/sync_every:0    one write(2) per row, as run-robot logs
//   BM_RobotLogRow/write_every_row:1/sync_every:1    and fdatasync(2) after every row
//   BM_RobotLogRow/write_every_row:1/sync_every:10   and fdatasync(2) every 10 rows
// A row is the runtime's: its 68 columns (robot_runtime.h), filled with values of the digits
// its estimate, replies and timing have. The file is GLIDETRACK_BENCH_LOG_DIR/bench_log.csv
// (default /tmp): syncing costs what the storage behind that directory costs, so the
// benchmark is only meaningful on the storage the robot logs to. Times are wall-clock (a sync
// waits on the device, which CPU time does not see).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "glidetrack/io/csv_log.h"
#include "glidetrack/robot/robot_runtime.h"
#include "glidetrack/util/random.h"

using namespace glidetrack;

namespace {

std::string bench_log_path() {
  const char* dir = std::getenv("GLIDETRACK_BENCH_LOG_DIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/bench_log.csv";
}

// 64 rows of the runtime's log: full-precision estimates and errors (17 digits), replies of 9
// digits, flags and counters.
std::vector<std::vector<double>> runtime_rows(std::size_t columns) {
  Rng rng(3);
  std::vector<std::vector<double>> rows(64, std::vector<double>(columns));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < columns; ++c) {
      const double v = rng.uniform(-2.0, 2.0);
      if (c % 5 == 4) rows[r][c] = std::round(v);                  // flags, counters, statuses
      else if (c % 5 == 3) rows[r][c] = std::round(v * 1e8) / 1e8;  // a 9-digit reply
      else rows[r][c] = v;
    }
    rows[r][0] = 0.1 * static_cast<double>(r);
  }
  return rows;
}

void BM_RobotLogRow(benchmark::State& state) {
  const LogPolicy policy{state.range(0) != 0, static_cast<long>(state.range(1))};
  const std::vector<std::string> columns = runtime_log_columns();
  const std::vector<std::vector<double>> rows = runtime_rows(columns.size());
  const std::string path = bench_log_path();
  std::unique_ptr<CsvLog> log;
  try {
    log = std::make_unique<CsvLog>(path, columns, policy);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  std::size_t k = 0;
  long in_file = 0;
  for (auto _ : state) {
    log->write_row(rows[k].data(), rows[k].size());
    k = (k + 1) % rows.size();
    // A fresh file every 10^4 rows (about 10 MB), outside the timing, so the file stays small.
    if (++in_file == 10000) {
      state.PauseTiming();
      log.reset();
      log = std::make_unique<CsvLog>(path, columns, policy);
      in_file = 0;
      state.ResumeTiming();
    }
  }
  log->close();
  std::remove(path.c_str());
  state.counters["columns"] = static_cast<double>(columns.size());
}
BENCHMARK(BM_RobotLogRow)
    ->ArgNames({"write_every_row", "sync_every"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({1, 10})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace
