// SPDX-License-Identifier: BSD-3-Clause
// glidetrack path-benchmark and path-benchmark-merge (docs/guidance.md, "The path-following
// benchmark"): a reduced split writes its report, its shards merge into the same files byte for
// byte, and a merge refuses a missing shard, a foreign one and a changed benchmark file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_run.h"

using namespace glidetrack::testing_cli;

namespace {

const std::string kSource = GLIDETRACK_SOURCE_DIR;

}  // namespace

TEST(CliPathBenchmark, ShardsMergeIntoTheBytesOfOneRunAndAMergeRefusesWhatDoesNotBelong) {
  TempDir dir;
  const std::string file = kSource + "/config/benchmarks/paths_miniglider.yaml";
  // Given a reduced test split run whole and in two shards
  const CliResult whole = run_cli({"path-benchmark", file, "--cases", "3", "--out", dir.file("whole"), "--quiet"}, dir);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  for (const char* k : {"1/2", "2/2"}) {
    const CliResult r = run_cli(
        {"path-benchmark", file, "--cases", "3", "--shard", k, "--out", dir.file(std::string("shard") + k[0]), "--quiet"},
        dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  // When the shards are merged
  const CliResult merged = run_cli({"path-benchmark-merge", dir.file("shard1"), dir.file("shard2"), "--out", dir.file("merged"), "--quiet"}, dir);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  // Then report.md and cases.csv are those of the whole run
  for (const char* f : {"report.md", "cases.csv"})
    EXPECT_EQ(read_text(dir.path() + "/merged/" + f), read_text(dir.path() + "/whole/" + f)) << f;
  EXPECT_NE(read_text(dir.path() + "/whole/report.md").find("| backstepping | 3 |"), std::string::npos);
  // And a merge without every shard is bad input, naming the shard count
  const CliResult missing = run_cli({"path-benchmark-merge", dir.file("shard1"), "--out", dir.file("m2"), "--quiet"}, dir);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("expected all 2 shards"), std::string::npos) << missing.err;
  // And a shard whose cases.csv was edited is refused at its row
  {
    std::string text = read_text(dir.path() + "/shard2/cases.csv");
    const auto pos = text.find(",0,", text.find('\n'));  // a field of the first data row
    ASSERT_NE(pos, std::string::npos);
    std::filesystem::create_directories(dir.path() + "/forged");
    std::filesystem::copy_file(dir.path() + "/shard2/shard.json", dir.path() + "/forged/shard.json");
    text.replace(pos, 3, ",-5,");
    std::ofstream(dir.path() + "/forged/cases.csv") << text;
  }
  const CliResult forged = run_cli({"path-benchmark-merge", dir.file("shard1"), dir.file("forged"), "--out", dir.file("m3"), "--quiet"}, dir);
  EXPECT_EQ(forged.exit_code, 2) << forged.err;
  EXPECT_NE(forged.err.find("forged/cases.csv"), std::string::npos) << forged.err;
}

TEST(CliPathBenchmark, ABadFileIsRefusedAtItsKey) {
  TempDir dir;
  const std::string bad = dir.path() + "/bad.yaml";
  std::string text = read_text(kSource + "/config/benchmarks/paths_seawing.yaml");
  text.replace(text.find("glide_angle: [25, 40]"), 21, "glide_angle: [25, 70]");
  // the vehicle and guidance paths are relative to config/benchmarks/
  for (const char* key : {"vehicle: ../", "guidance: ../"}) {
    const auto p = text.find(key);
    text.replace(p, std::string(key).size(), std::string(key).substr(0, std::string(key).size() - 3) + kSource + "/config/");
  }
  std::ofstream(bad) << text;
  const CliResult r = run_cli({"path-benchmark", bad, "--out", dir.file("out"), "--quiet"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missions.glide_angle"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("expected glides the vehicle holds"), std::string::npos) << r.err;
}
