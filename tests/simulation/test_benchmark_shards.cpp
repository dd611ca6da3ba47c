// SPDX-License-Identifier: BSD-3-Clause
// Shards (simulation/benchmark_shards.h) are disjoint and cover every case; results do not
// depend on the thread count, and shards merge back to the whole.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "benchmark_files.h"
#include "glidetrack/io/json.h"
#include "glidetrack/simulation/benchmark_report.h"
#include "glidetrack/simulation/benchmark_run.h"
#include "glidetrack/simulation/benchmark_shards.h"

using namespace glidetrack;
using glidetrack::test::spec_with;

TEST(Benchmark, ResultsDoNotDependOnTheThreadCountAndShardsMergeToTheWhole) {
  const BenchmarkSpec spec = spec_with({{"duration: 600\\.0", "duration: 60.0"}, {"duration: 420\\.0", "duration: 40.0"},
                                        {"cases: 500", "cases: 7"}});
  const std::vector<long> all = shard_cases(7, Shard{});
  const std::string serial = json_text(shard_json(spec, "x", Split::kTest, Shard{}, run_benchmark(spec, Split::kTest, all, 1)));
  const std::string parallel = json_text(shard_json(spec, "x", Split::kTest, Shard{}, run_benchmark(spec, Split::kTest, all, 3)));
  EXPECT_EQ(serial, parallel);

  std::vector<ShardFile> shards;
  for (long i : {2L, 1L, 3L}) {
    const Shard sh{i, 3};
    const Json doc = shard_json(spec, "x", Split::kTest, sh, run_benchmark(spec, Split::kTest, shard_cases(7, sh), 2));
    const std::string path = ::testing::TempDir() + "benchmark_shard_" + std::to_string(i) + ".json";
    write_json_file(path, doc);
    shards.push_back(read_shard_json(path));
  }
  const std::vector<CaseResult> merged = merge_shards(shards);
  EXPECT_EQ(json_text(shard_json(spec, "x", Split::kTest, Shard{}, merged)), serial);
  EXPECT_EQ(benchmark_summary(spec, Split::kTest, merged),
            benchmark_summary(spec, Split::kTest, run_benchmark(spec, Split::kTest, all, 2)));

  // A missing or repeated shard is refused, naming the shard file.
  std::vector<ShardFile> missing(shards.begin(), shards.begin() + 2);
  EXPECT_THROW(merge_shards(missing), ConfigError);
  std::vector<ShardFile> twice = shards;
  twice[2] = twice[0];
  EXPECT_THROW(merge_shards(twice), ConfigError);
  // So is a shard whose cases were drawn from another seed.
  EXPECT_EQ(shards[1].seed, 2002u);
  std::vector<ShardFile> reseeded = shards;
  reseeded[1].seed = 7;
  try {
    merge_shards(reseeded);
    ADD_FAILURE() << "a shard of another seed was merged";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("seed"), std::string::npos) << e.what();
  }
}

TEST(Benchmark, ShardsAreDisjointAndCoverEveryCase) {
  std::vector<int> hits(100, 0);
  for (long i = 1; i <= 7; ++i)
    for (long k : shard_cases(100, Shard{i, 7})) ++hits[static_cast<std::size_t>(k)];
  for (int h : hits) EXPECT_EQ(h, 1);
  EXPECT_EQ(parse_shard("2/5").number, 2);
  EXPECT_EQ(parse_shard("2/5").count, 5);
  for (const char* bad : {"0/3", "4/3", "1/0", "a/3", "3", "-1/3", "1/3/4", ""})
    EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
}
