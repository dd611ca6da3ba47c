// SPDX-License-Identifier: BSD-3-Clause
// What every command shares: shipped configs are addressable by name, wherever the CLI is
// run from, and a name that is not shipped is refused with the closest one; an unknown
// command is named; --help shows the defaults; --out is a directory; --threads, --quiet and
// --seed mean the same everywhere; long commands (study, identify, benchmark) draw a progress
// line on a terminal only.
#include <gtest/gtest.h>

#include <regex>

#include "cli_run.h"
#include "glidetrack/io/json.h"
#include "glidetrack/version.h"

using namespace glidetrack::testing_cli;

TEST(CliConfigNames, AShippedScenarioRunsByNameFromAnyDirectory) {
  // Given a directory that holds no config, as the working directory
  TempDir dir;
  const CliResult r = run_cli_env("", {"simulate", "straight_glide", "--out", dir.file("out")}, dir);
  // Then the name is found among the shipped scenarios, and run.json names the file read
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_text(dir.file("out/run.json")).find("config/scenarios/straight_glide.yaml"), std::string::npos);
  // and ".yaml" may be given too
  EXPECT_EQ(run_cli({"simulate", "straight_glide.yaml", "--out", dir.file("out2")}, dir).exit_code, 0);
}

TEST(CliConfigNames, AMisspeltNameIsRefusedWithTheClosestShippedOne) {
  TempDir dir;
  const CliResult r = run_cli({"study", "paper_simulatoin", "--out", dir.file("out"), "--no-plots"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'paper_simulatoin' is neither a file nor the name of a shipped studies config"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("did you mean 'paper_simulation'?"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("paper_experiment"), std::string::npos) << r.err;  // the shipped ones are listed
}

TEST(CliConfigNames, AMissingPathIsNamed) {
  TempDir dir;
  const CliResult r = run_cli({"simulate", dir.file("nope/scenario.yaml"), "--out", dir.file("out")}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no such file: '" + dir.file("nope/scenario.yaml") + "'"), std::string::npos) << r.err;
  const CliResult v = run_cli({"feasibility", "--reference", "linear_glide", "--vehicle", "no_such_vehicle"}, dir);
  EXPECT_EQ(v.exit_code, 2);
  EXPECT_NE(v.err.find("--vehicle"), std::string::npos) << v.err;
  EXPECT_NE(v.err.find("miniglider"), std::string::npos) << v.err;
}

TEST(CliConfigNames, TheDataDirectoryCanBeSetAndIsCheckedWhenSet) {
  TempDir dir;
  // A folder without config/ and scripts/ is refused, naming the variable
  const std::string bad = "GLIDETRACK_DATA_DIR=" + shell_quote(dir.path()) + " ";
  const CliResult r = run_cli_env(bad, {"simulate", "straight_glide", "--out", dir.file("out")}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("GLIDETRACK_DATA_DIR=" + dir.path()), std::string::npos) << r.err;
  // and the source tree's share-like folder is accepted
  const std::string good = "GLIDETRACK_DATA_DIR=" + shell_quote(GLIDETRACK_SOURCE_DIR) + " ";
  EXPECT_EQ(run_cli_env(good, {"simulate", "straight_glide", "--out", dir.file("out")}, dir).exit_code, 0);
}

namespace {

std::string help_of(const std::string& command, const TempDir& dir) {
  const CliResult r = run_cli({command, "--help"}, dir);
  EXPECT_EQ(r.exit_code, 0) << command;
  return r.out;
}

// A short copy of the paper's simulation study (30 s), with absolute paths.
std::string short_simulation_study(const TempDir& dir) {
  std::string study = read_text(std::string(GLIDETRACK_SOURCE_DIR) + "/config/studies/paper_simulation.yaml");
  study = std::regex_replace(study, std::regex("\\.\\./"), std::string(GLIDETRACK_SOURCE_DIR) + "/config/");
  study = std::regex_replace(study, std::regex("duration: 600\\.0"), "duration: 30.0");
  write_text(dir.file("study.yaml"), study);
  return dir.file("study.yaml");
}

// Runs the CLI with stdout and stderr on a pseudo-terminal (util-linux `script`); returns
// what the terminal received.
std::string run_on_terminal(const std::vector<std::string>& args, const TempDir& dir) {
  std::string cmd = shell_quote(GLIDETRACK_CLI);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  const std::string typescript = dir.file("typescript.txt");
  const std::string line = "script -q -e -c " + shell_quote(cmd) + " " + shell_quote(typescript) + " >/dev/null 2>&1";
  EXPECT_EQ(std::system(line.c_str()), 0) << line;
  return read_text(typescript);
}

}  // namespace

TEST(CliCommands, AnUnknownCommandIsNamedWithTheClosestOne) {
  TempDir dir;
  const CliResult bogus = run_cli({"bogus"}, dir);
  EXPECT_EQ(bogus.exit_code, 2);
  EXPECT_NE(bogus.err.find("error: unknown command 'bogus'"), std::string::npos) << bogus.err;
  EXPECT_NE(bogus.err.find("study"), std::string::npos) << bogus.err;  // the commands are listed
  const CliResult typo = run_cli({"stduy", "paper_simulation"}, dir);
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.err.find("unknown command 'stduy'; did you mean 'study'?"), std::string::npos) << typo.err;
  const CliResult none = run_cli({}, dir);
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("give a command"), std::string::npos) << none.err;
}

TEST(CliCommands, VersionNamesVersionLicenceAndCommit) {
  TempDir dir;
  const CliResult r = run_cli({"--version"}, dir);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind(std::string("glidetrack ") + GLIDETRACK_VERSION_STRING + "\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("licence: BSD-3-Clause\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("commit: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("build: "), std::string::npos) << r.out;
}

TEST(CliCommands, HelpShowsTheDefaults) {
  TempDir dir;
  const std::string feas = help_of("feasibility", dir);
  EXPECT_TRUE(std::regex_search(feas, std::regex("--duration[^\n]*=600\\b"))) << feas;
  EXPECT_TRUE(std::regex_search(feas, std::regex("--step[^\n]*=0\\.5\\b"))) << feas;
  EXPECT_TRUE(std::regex_search(feas, std::regex("--vehicle[^\n]*=miniglider\\b"))) << feas;
  const std::string table = help_of("make-force-table", dir);
  EXPECT_TRUE(std::regex_search(table, std::regex("--points[^\n]*=[0-9]+\\b"))) << table;
  EXPECT_TRUE(std::regex_search(table, std::regex("--seed[^\n]*=1\\b"))) << table;
  EXPECT_TRUE(std::regex_search(help_of("study", dir), std::regex("--threads[^\n]*=0\\b")));
  EXPECT_TRUE(std::regex_search(help_of("sim-robot", dir), std::regex("--port[^\n]*=5005\\b")));
  // options whose default is "the file's" show no made-up number
  EXPECT_FALSE(std::regex_search(help_of("identify", dir), std::regex("--seed[^\n]*=0\\b")));
  EXPECT_FALSE(std::regex_search(help_of("glide", dir), std::regex("=nan\\b")));
}

TEST(CliCommands, OutIsADirectoryAndThreadsQuietSeedAreSpelledAlike) {
  TempDir dir;
  const std::vector<std::string> commands = {"benchmark", "benchmark-merge", "feasibility", "fit-coefficients",
                                             "glide",     "identify",        "make-force-table", "plot",
                                             "run-robot", "sim-robot",       "simulate",    "study",
                                             "tune"};
  for (const std::string& c : commands) {
    const std::string help = help_of(c, dir);
    std::smatch out;
    if (std::regex_search(help, out, std::regex("\n *--out[^\n]*"))) {
      EXPECT_NE(out.str().find("directory"), std::string::npos) << c << ": " << out.str();
    }
  }
  for (const char* c : {"study", "identify", "benchmark"}) {
    const std::string help = help_of(c, dir);
    for (const char* o : {"--threads", "--quiet", "--seed", "--max-log-size"})
      EXPECT_NE(help.find(o), std::string::npos) << c << " " << o;
  }
  EXPECT_NE(help_of("benchmark-merge", dir).find("--threads"), std::string::npos);
  for (const char* o : {"--threads", "--quiet"}) EXPECT_NE(help_of("tune", dir).find(o), std::string::npos) << o;
  for (const char* c : {"simulate", "make-force-table", "fit-coefficients", "feasibility", "plot", "run-robot", "sim-robot"})
    EXPECT_NE(help_of(c, dir).find("--quiet"), std::string::npos) << c;
  for (const char* c : {"make-force-table", "sim-robot"})
    EXPECT_NE(help_of(c, dir).find("--seed"), std::string::npos) << c;
  // make-force-table writes its table into the directory --out names
  ASSERT_EQ(run_cli({"make-force-table", "miniglider", "--out", dir.file("table"), "--quiet"}, dir).exit_code, 0);
  EXPECT_GT(read_text(dir.file("table/force_table.csv")).size(), 1000u);
}

TEST(CliCommands, QuietLeavesStdoutEmptyAndErrorsOnStderr) {
  TempDir dir;
  const CliResult sim = run_cli({"simulate", "straight_glide", "--out", dir.file("sim"), "--quiet"}, dir);
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  EXPECT_EQ(sim.out, "");
  EXPECT_EQ(sim.err, "");
  const CliResult feas = run_cli({"feasibility", "--reference", "eq21", "--duration", "420", "--quiet"}, dir);
  EXPECT_EQ(feas.exit_code, 1);
  EXPECT_EQ(feas.out, "");
  const CliResult bad = run_cli({"simulate", "no_such_scenario", "--out", dir.file("x"), "--quiet"}, dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("no_such_scenario"), std::string::npos);
}

TEST(CliCommands, SeedAppliesToExperimentStudiesOnly) {
  TempDir dir;
  const CliResult r =
      run_cli({"study", short_simulation_study(dir), "--out", dir.file("s"), "--seed", "3", "--no-plots"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--seed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no random numbers"), std::string::npos) << r.err;
}

TEST(CliCommands, AProgressLineIsDrawnInPlaceOnATerminalOnly) {
  TempDir dir;
  const std::string study = short_simulation_study(dir);
  // On a terminal: one line, rewritten with carriage returns, counting the runs
  const std::string tty = run_on_terminal({"study", study, "--out", dir.file("tty"), "--no-plots"}, dir);
  std::smatch first;
  ASSERT_TRUE(std::regex_search(tty, first, std::regex("\rstudy: 0/([0-9]+) runs, "))) << tty;
  const std::string all = first[1].str() + "/" + first[1].str() + " runs, ";
  EXPECT_NE(tty.find("\rstudy: " + all), std::string::npos) << tty;
  EXPECT_NE(tty.find(" elapsed"), std::string::npos) << tty;
  EXPECT_EQ(tty.find("study: " + all + "\n"), std::string::npos);  // never a line of its own
  // and with --quiet, or off a terminal, none at all
  const std::string quiet = run_on_terminal({"study", study, "--out", dir.file("q"), "--no-plots", "--quiet"}, dir);
  EXPECT_EQ(quiet.find("runs, "), std::string::npos) << quiet;
  const CliResult piped = run_cli({"study", study, "--out", dir.file("p"), "--no-plots"}, dir);
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.err.find("runs, "), std::string::npos) << piped.err;
  EXPECT_EQ(piped.err.find('\r'), std::string::npos);
  // identify counts iterations the same way
  const std::string ident = run_on_terminal(
      {"identify", std::string(GLIDETRACK_SOURCE_DIR) + "/tests/data/identification/quick_synthetic.yaml", "--out",
       dir.file("id"), "--no-plots"},
      dir);
  EXPECT_NE(ident.find("\ridentify: 5/5 iterations, "), std::string::npos) << ident;
  EXPECT_NE(ident.find("best cost "), std::string::npos) << ident;
  // and benchmark counts cases, then the worst cases it logs again
  std::string bench = read_text(std::string(GLIDETRACK_SOURCE_DIR) + "/config/benchmarks/tracking.yaml");
  bench = std::regex_replace(bench, std::regex("\\.\\./"), std::string(GLIDETRACK_SOURCE_DIR) + "/config/");
  bench = std::regex_replace(bench, std::regex("duration: (600|420)\\.0"), "duration: 30.0");
  bench = std::regex_replace(bench, std::regex("cases: 500"), "cases: 3");
  write_text(dir.file("bench.yaml"), bench);
  const std::string cases =
      run_on_terminal({"benchmark", dir.file("bench.yaml"), "--out", dir.file("bench"), "--no-plots"}, dir);
  EXPECT_NE(cases.find("\rbenchmark: 0/3 cases, "), std::string::npos) << cases;
  EXPECT_NE(cases.find("\rbenchmark: 3/3 cases, "), std::string::npos) << cases;
  EXPECT_NE(cases.find(" worst-case logs, "), std::string::npos) << cases;
}

TEST(CliCommands, SeedOverridesAnExperimentStudysSeedAndIsRecorded) {
  // Given a short experiment study (one trial of 20 s)
  TempDir dir;
  std::string study = read_text(std::string(GLIDETRACK_SOURCE_DIR) + "/config/studies/paper_experiment.yaml");
  study = std::regex_replace(study, std::regex("\\.\\./"), std::string(GLIDETRACK_SOURCE_DIR) + "/config/");
  study = std::regex_replace(study, std::regex("duration: 420\\.0"), "duration: 20.0");
  study = std::regex_replace(study, std::regex("trials: 10"), "trials: 1");
  write_text(dir.file("study.yaml"), study);
  auto run = [&](const std::string& out, const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"study", dir.file("study.yaml"), "--out", dir.file(out), "--no-plots", "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = run_cli(args, dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return read_text(dir.file(out + "/eq21/proposed/trial_0/log.csv"));
  };
  const std::string file_seed = run("a", {});
  const std::string same = run("b", {"--seed", "2021"});
  const std::string other = run("c", {"--seed", "7"});
  // Then --seed with the file's value changes nothing, another seed changes the noise
  EXPECT_EQ(file_seed, same);
  EXPECT_NE(file_seed, other);
  EXPECT_NE(read_text(dir.file("c/run.json")).find("\"seed\": 7,"), std::string::npos);
  EXPECT_NE(read_text(dir.file("a/run.json")).find("\"seed\": 2021,"), std::string::npos);
  // and run.json gives each trial's length: 20 s at the 10 Hz loop of Sec. 5.3, 201 cycles
  const glidetrack::Json json = glidetrack::Json::parse(read_text(dir.file("a/run.json")));
  ASSERT_EQ(json["run_results"].size(), 8u) << json.dump();  // 2 trajectories x 4 controllers x 1 trial
  for (const auto& r : json["run_results"]) {
    EXPECT_EQ(r["trial"].get<int>(), 0);
    EXPECT_EQ(r["control_steps"].get<long>(), 201) << r.dump();
    EXPECT_DOUBLE_EQ(r["t_end"].get<double>(), 20.0) << r.dump();
  }
  EXPECT_EQ(json["control_steps"].get<long>(), 8 * 201);
  EXPECT_DOUBLE_EQ(json["t_end"].get<double>(), 20.0);
}
