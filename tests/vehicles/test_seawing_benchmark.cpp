// SPDX-License-Identifier: BSD-3-Clause
// Seawing's tracking benchmark (config/benchmarks/seawing.yaml, docs/benchmark.md): the
// recommended design against min(baseline, PID) on the whole test split, the split the
// recommended gains were not tuned on. A study-level test: it flies 200 cases with four
// controllers (about 90 s of CPU).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "glidetrack/io/config_reader.h"
#include "glidetrack/simulation/benchmark_report.h"
#include "glidetrack/simulation/benchmark_run.h"
#include "glidetrack/simulation/benchmark_spec.h"

using namespace glidetrack;

TEST(SeawingBenchmark, RecommendedMeetsItsTargetsOnTheTestSplit) {
  // Given Seawing's benchmark and its test split
  const BenchmarkSpec spec =
      read_benchmark(ConfigNode::load_file(std::string(GLIDETRACK_SOURCE_DIR) + "/config/benchmarks/seawing.yaml"));
  std::vector<long> indices(static_cast<std::size_t>(spec.test.cases));
  std::iota(indices.begin(), indices.end(), 0L);
  auto index_of = [&](const std::string& name) {
    for (std::size_t i = 0; i < spec.controllers.size(); ++i)
      if (spec.controllers[i].name == name) return static_cast<int>(i);
    ADD_FAILURE() << "no controller " << name;
    return 0;
  };
  const int rec = index_of("recommended");
  const std::vector<int> baselines = {index_of("baseline"), index_of("pid")};
  // when every controller flies every case
  const std::vector<CaseResult> results = run_benchmark(spec, Split::kTest, indices, 0);
  std::vector<double> ratios;
  long wins = 0, feasible = 0, failed = 0;
  double roll_at_limit = 0.0;
  for (const CaseResult& r : results) {
    for (const ControllerOutcome& o : r.outcomes) failed += o.completed ? 0 : 1;
    if (!r.label.feasible) continue;
    ++feasible;
    const double q = ratios_to_best_other(r, baselines)[static_cast<std::size_t>(rec)];
    ratios.push_back(q);
    wins += q < 1.0 ? 1 : 0;
    roll_at_limit += r.outcomes[static_cast<std::size_t>(rec)].tail_at_limit;
  }
  const double median = nearest_rank_quantile(ratios, 0.5);
  const double win_share = static_cast<double>(wins) / static_cast<double>(feasible);
  std::printf("Seawing test split: %ld feasible of %zu cases; recommended against min(baseline, pid): median ratio "
              "%.3f, wins %.1f %%, roll at a limit %.2f %% of steps\n",
              feasible, results.size(), median, 100.0 * win_share, 100.0 * roll_at_limit / static_cast<double>(feasible));
  // then no run turns non-finite, and on the feasible cases the recommended design has a median
  // ratio of at most 0.75 to the better of the baseline and the PID, and wins at least 80 %
  EXPECT_EQ(failed, 0);
  EXPECT_GT(feasible, 150);
  EXPECT_LE(median, 0.75);
  EXPECT_GE(win_share, 0.80);
  // without holding its rolling mass at a range limit
  EXPECT_LT(roll_at_limit / static_cast<double>(feasible), 0.01);
}
