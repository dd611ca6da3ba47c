// SPDX-License-Identifier: BSD-3-Clause
// `glidetrack export`: a run's logs as MCAP. What the files hold is checked by Foxglove's own
// reader in tests/mcap (ctest -R mcap); here, the command's contract: where the file goes,
// what it says, bad input refused with exit 2 naming the file, the line and what was
// expected, and a file that cannot be written ending in exit 1.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_run.h"

using namespace glidetrack::testing_cli;

namespace {

const std::string kMagic("\x89MCAP0\r\n", 8);

void expect_bad_input(const CliResult& r, const std::vector<std::string>& fragments) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const std::string& f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << "missing '" << f << "' in " << r.err;
}

}  // namespace

TEST(CliExport, ASimulateRunBecomesOneFileBesideItsLog) {
  // Given a simulate run of 600 s (6001 rows)
  TempDir dir;
  ASSERT_EQ(run_cli({"simulate", "straight_glide", "--out", dir.file("sim"), "--quiet"}, dir).exit_code, 0);
  // When it is exported without --out
  const CliResult r = run_cli({"export", dir.file("sim"), "--format", "mcap"}, dir);
  // Then the file is named after the run, beside its log, and holds the state, its pose, the
  // command and the actuators, one message per row each, and the frame
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("24005 messages on 5 channels from 1 log"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("log time is Unix time (run.json start_unix_s plus t)"), std::string::npos) << r.out;
  const std::string bytes = read_text(dir.file("sim/sim.mcap"));
  ASSERT_GT(bytes.size(), 100000u);
  EXPECT_EQ(bytes.substr(0, 8), kMagic);
  EXPECT_EQ(bytes.substr(bytes.size() - 8), kMagic);
  // And a log file given alone goes to LOG.mcap, or to --out
  EXPECT_EQ(run_cli({"export", dir.file("sim/log.csv"), "--quiet"}, dir).exit_code, 0);
  EXPECT_TRUE(std::filesystem::is_regular_file(dir.file("sim/log.mcap")));
  EXPECT_EQ(run_cli({"export", dir.file("sim"), "--out", dir.file("a/b/run.mcap"), "--quiet"}, dir).exit_code, 0);
  EXPECT_EQ(read_text(dir.file("a/b/run.mcap")).size(), bytes.size());
}

TEST(CliExport, BadInputExits2NamingTheFileTheLineAndWhatWasExpected) {
  TempDir dir;
  expect_bad_input(run_cli({"export", dir.file("nothing")}, dir),
                   {"run: expected a run directory or a log file", "which does not exist"});
  std::filesystem::create_directories(dir.file("empty"));
  expect_bad_input(run_cli({"export", dir.file("empty")}, dir), {"which holds none"});
  write_text(dir.file("table.csv"), "alpha,beta\n0.1,0.2\n");
  expect_bad_input(run_cli({"export", dir.file("table.csv")}, dir),
                   {"table.csv:1: expected a glidetrack log with a column 't' (time [s]), got columns 'alpha,beta'"});
  std::filesystem::create_directories(dir.file("back"));
  write_text(dir.file("back/log.csv"), "t,x\n0,1\n-1,2\n");
  expect_bad_input(run_cli({"export", dir.file("back")}, dir), {"back/log.csv:3: column t: expected a time in [0, 1e9] s, got -1"});
  write_text(dir.file("back/log.csv"), "t,x\n0,1\n0.1,abc\n");
  expect_bad_input(run_cli({"export", dir.file("back")}, dir), {"back/log.csv:3: column x: expected a number, got 'abc'"});
  write_text(dir.file("back/log.csv"), "t,x\n0,1\n");
  write_text(dir.file("back/events.log"), "t=0.000 wall=0.001 start: connected\nconnected at last\n");
  expect_bad_input(run_cli({"export", dir.file("back")}, dir),
                   {"back/events.log:2: expected an event line 't=<seconds> wall=<seconds> <text>', got 'connected at last'"});
  std::filesystem::remove(dir.file("back/events.log"));
  write_text(dir.file("back/run.json"), R"({"command": "simulate", "start_unix_s": "yesterday"})");
  expect_bad_input(run_cli({"export", dir.file("back")}, dir),
                   {"back/run.json: start_unix_s: expected seconds since 1970-01-01T00:00:00Z", "got \"yesterday\""});
  write_text(dir.file("back/run.json"), R"({"command": "simulate", "start_time_utc": "22 Dec 2026"})");
  expect_bad_input(run_cli({"export", dir.file("back")}, dir), {"back/run.json: start_time_utc: expected an ISO 8601 UTC time"});
  write_text(dir.file("back/run.json"), "{\"command\": ");
  expect_bad_input(run_cli({"export", dir.file("back")}, dir), {"back/run.json: (top level): expected the JSON of a run.json"});
  std::filesystem::remove(dir.file("back/run.json"));
  expect_bad_input(run_cli({"export", dir.file("back"), "--out", dir.file("empty")}, dir),
                   {"--out: expected a file path", "which is a directory"});
  expect_bad_input(run_cli({"export", dir.file("back"), "--format", "ulog"}, dir), {"--format"});
  expect_bad_input(run_cli({"export", dir.file("back"), "--plant", dir.file("none.csv")}, dir),
                   {"--plant: expected sim-robot's plant.csv", "which is not a file"});
  std::filesystem::create_directories(dir.file("study/linear/pid"));
  std::filesystem::create_directories(dir.file("study/linear/proposed"));
  write_text(dir.file("study/linear/pid/log.csv"), "t,x\n0,1\n");
  write_text(dir.file("study/linear/proposed/log.csv"), "t,x\n0,1\n");
  expect_bad_input(run_cli({"export", dir.file("study"), "--plant", dir.file("back/log.csv")}, dir),
                   {"--plant: expected a single run's log beside it"});
  // Nothing was written for any of them.
  EXPECT_FALSE(std::filesystem::exists(dir.file("back/back.mcap")));
  // And the study itself is fine: two logs, each under its folder.
  const CliResult ok = run_cli({"export", dir.file("study")}, dir);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("2 messages on 2 channels from 2 logs"), std::string::npos) << ok.out;
}

TEST(CliExport, AFileThatCannotBeWrittenExits1) {
  // Given an output that is a link to /dev/full, when a run is exported, then the write error
  // names the file and the command exits 1.
  TempDir dir;
  std::filesystem::create_directories(dir.file("run"));
  write_text(dir.file("run/log.csv"), "t,x\n0,1\n");
  std::filesystem::create_symlink("/dev/full", dir.file("full.mcap"));
  const CliResult r = run_cli({"export", dir.file("run"), "--out", dir.file("full.mcap")}, dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write " + dir.file("full.mcap") + ": No space left on device"), std::string::npos) << r.err;
}
