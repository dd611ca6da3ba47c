// SPDX-License-Identifier: BSD-3-Clause
// The path-following benchmark (config/benchmarks/paths_*.yaml, docs/guidance.md) on a reduced
// test split of each vehicle: no law's run turns non-finite or reaches the Euler limit, the
// results do not depend on the thread count, and a split run in shards reads back, through its
// cases.csv, into the same report byte for byte.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "glidetrack/io/config_reader.h"
#include "glidetrack/simulation/benchmark_shards.h"
#include "glidetrack/simulation/path_benchmark.h"

using namespace glidetrack;

namespace {

const std::string kSource = GLIDETRACK_SOURCE_DIR;

PathBenchmarkSpec spec_of(const std::string& name) {
  return read_path_benchmark(ConfigNode::load_file(kSource + "/config/benchmarks/" + name + ".yaml"));
}

std::vector<long> first(long n) {
  std::vector<long> v;
  for (long i = 0; i < n; ++i) v.push_back(i);
  return v;
}

}  // namespace

class PathBenchmark : public ::testing::TestWithParam<std::string> {};

TEST_P(PathBenchmark, EveryLawFliesEveryCaseAndTheThreadCountChangesNothing) {
  const PathBenchmarkSpec spec = spec_of(GetParam());
  const std::vector<long> cases = first(4);
  const std::vector<PathCaseResult> one = run_path_benchmark(spec, Split::kTest, cases, 1);
  const std::vector<PathCaseResult> two = run_path_benchmark(spec, Split::kTest, cases, 2);
  EXPECT_EQ(path_cases_csv(spec, one), path_cases_csv(spec, two));
  for (const PathLawSummary& s : summarise(spec, one)) {
    EXPECT_EQ(s.non_finite, 0) << s.law;
    EXPECT_EQ(s.euler_limit, 0) << s.law;
  }
  ASSERT_EQ(one.size(), cases.size());
  for (const PathCaseResult& c : one) EXPECT_EQ(c.runs.size(), spec.laws.size());
}

TEST_P(PathBenchmark, ShardsReadBackIntoTheSameReport) {
  const PathBenchmarkSpec spec = spec_of(GetParam());
  const long n = 3;
  const std::vector<PathCaseResult> whole = run_path_benchmark(spec, Split::kTest, first(n), 2);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("glidetrack_path_shards_" + GetParam() + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::vector<PathCaseResult> merged;
  for (long k = 1; k <= 2; ++k) {
    const std::vector<long> idx = shard_cases(n, Shard{k, 2});
    const std::vector<PathCaseResult> part = run_path_benchmark(spec, Split::kTest, idx, 1);
    const std::string path = (dir / ("shard" + std::to_string(k) + ".csv")).string();
    std::ofstream(path) << path_cases_csv(spec, part);
    for (PathCaseResult& c : read_path_cases(path, spec, Split::kTest)) merged.push_back(std::move(c));
  }
  std::sort(merged.begin(), merged.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
  EXPECT_EQ(path_cases_csv(spec, merged), path_cases_csv(spec, whole));
  EXPECT_EQ(path_report_md(spec, Split::kTest, merged), path_report_md(spec, Split::kTest, whole));
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Vehicles, PathBenchmark, ::testing::Values("paths_miniglider", "paths_seawing"));

// The issue's targets on the Miniglider's whole test split (docs/guidance.md, "The
// path-following benchmark"): the project's law has a median RMS cross-track error of at most
// 0.8 times ALOS's, reaches at least as many waypoints, and uses no more pump travel over the
// cases both complete. (On Seawing the corners, which every law shares, hold its ratio at 0.88;
// the docs show it with the one-leg ablation.)
TEST(PathBenchmarkTargets, OnTheMinigliderTestSplitTheProjectsLawBeatsAlos) {
  const PathBenchmarkSpec spec = spec_of("paths_miniglider");
  const std::vector<PathCaseResult> results = run_path_benchmark(spec, Split::kTest, first(spec.test.cases), 0);
  const std::vector<PathLawSummary> s = summarise(spec, results);
  const auto of = [&](const std::string& name) {
    for (const PathLawSummary& x : s)
      if (x.law == name) return x;
    ADD_FAILURE() << "no law " << name;
    return PathLawSummary{};
  };
  const PathLawSummary bs = of("backstepping");
  std::printf("backstepping against alos on %ld cases: median ratio %.3f, reached %ld (%ld), pump %.2f (%.2f) kg\n",
              bs.cases, bs.median_ratio, bs.reached, bs.baseline_reached, bs.pump, bs.baseline_pump);
  EXPECT_EQ(bs.cases, spec.test.cases);
  EXPECT_LE(bs.median_ratio, 0.8);
  EXPECT_GE(bs.reached, bs.baseline_reached);
  EXPECT_LE(bs.pump, bs.baseline_pump);
  for (const PathLawSummary& x : s) {
    EXPECT_EQ(x.non_finite, 0) << x.law;
    EXPECT_EQ(x.euler_limit, 0) << x.law;
  }
}
