// SPDX-License-Identifier: BSD-3-Clause
// `glidetrack benchmark` and `benchmark-merge`: three shards merged give the same summary,
// cases and worst-case logs, byte for byte, as one unsharded run, from the file's seed or
// --seed; the figures are drawn, and `glidetrack plot` redraws them; bad input exits 2
// naming what is wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>

#include "cli_run.h"

using namespace glidetrack::testing_cli;

namespace {

std::string src(const std::string& rel) { return std::string(GLIDETRACK_SOURCE_DIR) + "/" + rel; }

// The shipped benchmark shortened to a few short cases, in `dir`.
std::string small_benchmark(const TempDir& dir, int cases) {
  std::string text = read_text(src("config/benchmarks/tracking.yaml"));
  auto replace = [&](const std::string& a, const std::string& b) { text = std::regex_replace(text, std::regex(a), b); };
  replace("\\.\\./", src("config/"));
  replace("duration: 600\\.0", "duration: 60.0");
  replace("duration: 420\\.0", "duration: 40.0");
  replace("cases: 500", "cases: " + std::to_string(cases));
  write_text(dir.file("bench.yaml"), text);
  return dir.file("bench.yaml");
}

// Every regular file under root, by relative path, with its bytes; run.json left out (it
// records the run itself: command line and wall time).
std::map<std::string, std::string> files_under(const std::string& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (!e.is_regular_file() || e.path().filename() == "run.json") continue;
    files[std::filesystem::relative(e.path(), root).string()] = read_text(e.path().string());
  }
  return files;
}

}  // namespace

TEST(CliBenchmark, ThreeShardsMergeToTheBytesOfOneUnshardedRun) {
  // Given cases drawn from a seed other than the file's, run whole and as three shards
  TempDir dir;
  const std::string bench = small_benchmark(dir, 8);
  const CliResult whole = run_cli(
      {"benchmark", bench, "--out", dir.file("whole"), "--seed", "77", "--threads", "1", "--no-plots", "--quiet"}, dir);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_EQ(whole.out, "");
  std::vector<std::string> shards;
  for (const char* shard : {"1/3", "2/3", "3/3"}) {
    const std::string out = dir.file(std::string("shard") + shard[0]);
    const CliResult r =
        run_cli({"benchmark", bench, "--out", out, "--shard", shard, "--seed", "77", "--threads", "2", "--quiet"}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(out + "/shard.json"));
    EXPECT_FALSE(std::filesystem::exists(out + "/summary.md"));
    shards.push_back(out);
  }
  // Shards may be given in any order.
  const std::vector<std::string> merge = {"benchmark-merge", shards[2], shards[0], shards[1],
                                          "--out", dir.file("merged"), "--no-plots", "--quiet"};
  const CliResult m = run_cli(merge, dir);
  ASSERT_EQ(m.exit_code, 0) << m.err;

  const auto a = files_under(dir.file("whole")), b = files_under(dir.file("merged"));
  ASSERT_TRUE(a.count("summary.md"));
  ASSERT_TRUE(a.count("cases.csv"));
  EXPECT_GE(a.size(), 4u);  // summary, cases and at least one worst case's logs
  EXPECT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(b.at(name) == bytes) << name << " differs";
  }
  // 8 cases x 4 controllers, and a header.
  const std::string csv = a.at("cases.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 33);
  EXPECT_NE(a.at("summary.md").find("## Feasible cases"), std::string::npos);
  // The seed is the one given, recorded in the report and in run.json, and draws other cases
  // than the file's
  EXPECT_NE(a.at("summary.md").find("8 cases drawn from seed 77;"), std::string::npos) << a.at("summary.md");
  EXPECT_NE(read_text(dir.file("whole/run.json")).find("\"seed\": 77,"), std::string::npos);
  EXPECT_NE(read_text(dir.file("merged/run.json")).find("\"seed\": 77,"), std::string::npos);
  const CliResult file_seed = run_cli({"benchmark", bench, "--out", dir.file("file_seed"), "--no-plots", "--quiet"}, dir);
  ASSERT_EQ(file_seed.exit_code, 0) << file_seed.err;
  EXPECT_NE(read_text(dir.file("file_seed/summary.md")).find("drawn from seed 2002;"), std::string::npos);
  EXPECT_NE(read_text(dir.file("file_seed/cases.csv")), a.at("cases.csv"));
}

TEST(CliBenchmark, TheFiguresAreDrawnAndPlotRedrawsThem) {
  TempDir dir;
  const std::string bench = small_benchmark(dir, 4);
  const CliResult r = run_cli({"benchmark", bench, "--out", dir.file("out")}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("## Feasible cases"), std::string::npos) << r.out;  // the summary, on stdout
  EXPECT_NE(r.out.find("benchmark written to " + dir.file("out") + " (4 cases, "), std::string::npos) << r.out;
  for (const char* png : {"out/ratio_cdf.png", "out/worst_cases.png"}) {
    const std::string bytes = read_text(dir.file(png));
    ASSERT_GT(bytes.size(), 10000u) << png;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << png;
  }
  EXPECT_NE(read_text(dir.file("out/run.json")).find("\"plots\": \"written\""), std::string::npos);
  // run.json records the actuators, for the figures of a worst case's log
  EXPECT_NE(read_text(dir.file("out/run.json")).find(R"("m0": {"unit": "kg", "min": -0.0279, "max": 0.0225)"),
            std::string::npos);
  // `glidetrack plot` knows a benchmark directory, and draws it in another format elsewhere
  const CliResult p = run_cli({"plot", dir.file("out"), "--format", "svg", "--out", dir.file("figures")}, dir);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  for (const char* svg : {"figures/ratio_cdf.svg", "figures/worst_cases.svg"}) {
    EXPECT_NE(read_text(dir.file(svg)).find("<svg"), std::string::npos) << svg;
    EXPECT_NE(p.out.find(dir.file(svg)), std::string::npos) << p.out;
  }
}

TEST(CliBenchmark, BadInputExitsTwoAndNamesIt) {
  TempDir dir;
  const std::string bench = small_benchmark(dir, 3);
  CliResult r = run_cli({"benchmark", bench, "--out", dir.file("o"), "--shard", "4/3"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
  r = run_cli({"benchmark", bench, "--out", dir.file("o"), "--split", "validation"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--split"), std::string::npos) << r.err;
  // a test split drawn from the train split's seed would share its cases
  r = run_cli({"benchmark", bench, "--out", dir.file("o"), "--seed", "1001"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--seed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("train split"), std::string::npos) << r.err;
  // --out is a directory, prepared before anything runs
  write_text(dir.file("a_file"), "x");
  r = run_cli({"benchmark", bench, "--out", dir.file("a_file"), "--quiet"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  // worst-case logs larger than --max-log-size are refused before the run, naming the key
  r = run_cli({"benchmark", bench, "--out", dir.file("small"), "--max-log-size", "100K", "--quiet"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("report.worst_cases"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--max-log-size"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("small/summary.md")));

  std::string text = read_text(bench);
  text = std::regex_replace(text, std::regex("seed: 2002"), "seed: 1001");
  write_text(dir.file("same_seed.yaml"), text);
  r = run_cli({"benchmark", dir.file("same_seed.yaml"), "--out", dir.file("o")}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("same_seed.yaml:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("splits.test.seed"), std::string::npos) << r.err;

  // Merging shards of different shard counts, or an incomplete set, names the shard file.
  for (const char* shard : {"1/2", "2/3"}) {
    const std::string out = dir.file(std::string("s") + shard[0] + shard[2]);
    ASSERT_EQ(run_cli({"benchmark", bench, "--out", out, "--shard", shard, "--quiet"}, dir).exit_code, 0);
  }
  r = run_cli({"benchmark-merge", dir.file("s12"), dir.file("s23"), "--out", dir.file("m"), "--quiet"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("shard.json"), std::string::npos) << r.err;
  r = run_cli({"benchmark-merge", dir.file("s12"), "--out", dir.file("m"), "--quiet"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  r = run_cli({"benchmark-merge", dir.file("nowhere"), "--out", dir.file("m"), "--quiet"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nowhere"), std::string::npos) << r.err;
  // The benchmark file changed after the shards ran: the merge refuses to report on it.
  ASSERT_EQ(run_cli({"benchmark", bench, "--out", dir.file("t1"), "--shard", "1/1", "--quiet"}, dir).exit_code, 0);
  write_text(bench, read_text(bench) + "\n# edited\n");
  r = run_cli({"benchmark-merge", dir.file("t1"), "--out", dir.file("m"), "--quiet"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("changed"), std::string::npos) << r.err;
}

TEST(CliTune, WritesTheTunedValuesAndRefusesTheTestSplit) {
  // Given a tuning file over a shortened benchmark: two gains, a few cases, a small swarm
  TempDir dir;
  const std::string bench = small_benchmark(dir, 8);
  auto tuning = [&](const std::string& extra) {
    write_text(dir.file("tune.yaml"),
               "kind: tuning\nname: small\nbenchmark: " + bench + "\ncases: 6\ncontroller_presets: " +
                   src("config/controllers/experiment.yaml") +
                   "\npreset: recommended\nparameters:\n  glide_path.k_t: [0.05, 6.0]\n"
                   "  turn_rate.k_psi: [0.05, 0.5]\npso: {particles: 2, iterations: 1, seed: 3}\n" + extra);
    return dir.file("tune.yaml");
  };
  // When it is tuned
  const CliResult r = run_cli({"tune", tuning(""), "--out", dir.file("t"), "--threads", "2", "--quiet"}, dir);
  // Then it writes the summary, the tuned values by key path, the convergence and run.json
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const std::string values = read_text(dir.file("t/tuned.yaml"));
  EXPECT_NE(values.find("glide_path.k_t: "), std::string::npos) << values;
  EXPECT_NE(values.find("turn_rate.k_psi: "), std::string::npos) << values;
  EXPECT_NE(read_text(dir.file("t/summary.md")).find("| tuned |"), std::string::npos);
  const std::string history = read_text(dir.file("t/history.csv"));
  EXPECT_EQ(std::count(history.begin(), history.end(), '\n'), 3);  // header, the initial swarm, one iteration
  EXPECT_NE(read_text(dir.file("t/run.json")).find("\"stop_reason\": \"completed\""), std::string::npos);
  // And a tuning file that names the test split exits 2 naming the key
  const CliResult bad = run_cli({"tune", tuning("split: test\n"), "--out", dir.file("t2"), "--quiet"}, dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("split"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("tune.yaml"), std::string::npos) << bad.err;
}
