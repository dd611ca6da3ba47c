// SPDX-License-Identifier: BSD-3-Clause
// The cost of read_csv against the width of the header (docs/performance.md, "CSV reader"):
//   BM_CsvReadHeader/N   a file whose header holds N distinct column names and one row
// Every name is checked against every other for a duplicate; with a hash map that is one
// pass, so the time grows in proportion to N (the O(N) fit and its RMS say how closely;
// ns_per_column is the time per column). The quadratic check did N^2 / 2 comparisons. The file is GLIDETRACK_BENCH_LOG_DIR/bench_csv_reader.csv (default /tmp).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "glidetrack/io/csv_log.h"

using namespace glidetrack;

namespace {

std::string bench_csv_path() {
  const char* dir = std::getenv("GLIDETRACK_BENCH_LOG_DIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/bench_csv_reader.csv";
}

void BM_CsvReadHeader(benchmark::State& state) {
  const long n = state.range(0);
  const std::string path = bench_csv_path();
  {
    std::ofstream f(path, std::ios::binary);
    for (long i = 0; i < n; ++i) f << (i ? "," : "") << "c" << i;
    f << "\n";
    for (long i = 0; i < n; ++i) f << (i ? "," : "") << "0";
    f << "\n";
  }
  for (auto _ : state) {
    const CsvTable t = read_csv(path);
    benchmark::DoNotOptimize(t.header.data());
    if (static_cast<long>(t.header.size()) != n) state.SkipWithError("wrong column count");
  }
  state.SetComplexityN(n);
  state.counters["ns_per_column"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
  std::remove(path.c_str());
}

}  // namespace

BENCHMARK(BM_CsvReadHeader)->RangeMultiplier(4)->Range(1 << 10, 1 << 20)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);
