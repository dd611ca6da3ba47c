// SPDX-License-Identifier: BSD-3-Clause
// Shards (simulation/benchmark_shards.h) are disjoint and cover every case; results do not
// depend on the thread count, and shards merge back to the whole.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <utility>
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
  // --shard refuses a count the merge would refuse: more shards than a split can have cases.
  EXPECT_EQ(parse_shard("1/10000000").count, kMaxBenchmarkCases);
  EXPECT_THROW(parse_shard("1/10000001"), std::invalid_argument);
}

namespace {
// A shard.json of two hand-written cases, with one field replaced by `forged` (a JSON text).
std::string forged_shard(const std::string& key, const std::string& forged) {
  Json outcome = {{"e_rho", 0.5},         {"e_z", 0.1},           {"final_e_rho", 0.2}, {"max_e_rho", 0.9},
                  {"completed", true},    {"euler_limit_samples", 0}, {"tail_at_limit", 0.0},
                  {"tail_travel", 1.0},   {"rp1_travel", 0.01},   {"m0_travel", 0.001}};
  Json row = {{"index", 0},          {"id", "test-000000"}, {"family", "straight"}, {"description", "d"},
              {"feasible", true},    {"flagged_share", 0.0}, {"issue", ""},        {"offset", 1.0},
              {"depth_offset", -0.5}, {"heading_error", -0.3}, {"current_speed", 0.0}, {"outcomes", Json::array({outcome})}};
  Json doc = {{"format", "glidetrack benchmark shard 2"}, {"benchmark", "/b.yaml"}, {"benchmark_sha256", "x"},
              {"split", "test"}, {"seed", 2002}, {"shard", Json::array({1, 1})}, {"cases", 1},
              {"controllers", Json::array({"pid"})},
              {"inputs", Json::array({Json{{"path", "/b.yaml"}, {"sha256", std::string(64, 'a')}}})},
              {"results", Json::array({row})}};
  Json* target = &doc;
  if (key.rfind("outcome.", 0) == 0) target = &doc["results"][0]["outcomes"][0];
  else if (key.rfind("row.", 0) == 0) target = &doc["results"][0];
  const std::string name = key.substr(key.find('.') + 1);
  (*target)[name] = Json::parse(forged);
  const std::string path = ::testing::TempDir() + "forged_shard.json";
  write_json_file(path, doc);
  return path;
}
}  // namespace

TEST(Benchmark, AShardWithANumberOutsideItsRangeIsRefusedAtItsKey) {
  // Given a well-formed shard, it reads back.
  EXPECT_EQ(read_shard_json(forged_shard("row.offset", "1.0")).results.size(), 1u);
  // When one number is forged, then the read fails naming its key path.
  const std::vector<std::pair<std::string, std::string>> forged = {
      {"outcome.e_rho", "-5"},          {"outcome.e_z", "null"},        {"outcome.max_e_rho", "-1e-300"},
      {"outcome.tail_at_limit", "1.5"}, {"outcome.m0_travel", "-1"},    {"outcome.euler_limit_samples", "-2"},
      {"row.flagged_share", "2"},       {"row.offset", "-1"},           {"row.heading_error", "4"},
      {"row.index", "1"},               {"row.id", "\"test-000001\""},  {"row.id", "\"train-000000\""},
      {"row.current_speed", "-0.1"},    {"doc.controllers", "[]"},      {"doc.inputs", "[{\"path\": \"/v\", \"sha256\": \"zz\"}]"}};
  for (const auto& [key, value] : forged) {
    try {
      read_shard_json(forged_shard(key, value));
      ADD_FAILURE() << key << " = " << value << " was read";
    } catch (const ConfigError& e) {
      const std::string name = key.substr(key.find('.') + 1);
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
  // A run that did not complete may have no errors (null), and reads back.
  const std::string path = forged_shard("outcome.completed", "false");
  EXPECT_NO_THROW(read_shard_json(path));
}

TEST(Benchmark, ShardsOfChangedInputFilesDoNotMerge) {
  // Given two shards of one split whose vehicle file differs, when merged, then the merge names
  // the input file.
  const BenchmarkSpec spec = spec_with({{"duration: 600\\.0", "duration: 60.0"}, {"duration: 420\\.0", "duration: 40.0"},
                                        {"cases: 500", "cases: 2"}});
  std::vector<ShardFile> shards;
  for (long i : {1L, 2L}) {
    const Shard sh{i, 2};
    const std::vector<InputFile> inputs = {{"/b.yaml", std::string(64, 'a'), 1},
                                           {"/vehicle.yaml", std::string(64, i == 1 ? 'b' : 'c'), 1}};
    const Json doc =
        shard_json(spec, "x", Split::kTest, sh, run_benchmark(spec, Split::kTest, shard_cases(2, sh), 1), inputs);
    const std::string path = ::testing::TempDir() + "inputs_shard_" + std::to_string(i) + ".json";
    write_json_file(path, doc);
    shards.push_back(read_shard_json(path));
  }
  try {
    merge_shards(shards);
    ADD_FAILURE() << "shards of two vehicle files were merged";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("inputs[1]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/vehicle.yaml"), std::string::npos) << e.what();
  }
  shards[1].inputs = shards[0].inputs;
  EXPECT_EQ(merge_shards(shards).size(), 2u);
}
