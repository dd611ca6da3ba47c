// SPDX-License-Identifier: BSD-3-Clause
// `glidetrack plot` draws whatever a command logged: a study, an experiment study, an
// identify run, a tracking benchmark, a mission, one tracking, trial or mission log, an
// open-loop log. Every
// example of the docs, of `glidetrack plot --help` and of the figure scripts' --help runs
// here, on short runs of the README's commands, and writes real figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

#include "cli_run.h"

using namespace glidetrack::testing_cli;
namespace fs = std::filesystem;

namespace {

const std::string kSource = GLIDETRACK_SOURCE_DIR;

std::string with_paths(std::string text) {
  return std::regex_replace(text, std::regex("\\.\\./"), kSource + "/config/");
}

// The runs the examples refer to (out/paper_simulation, out/paper_experiment,
// out/straight_glide, out/seawing_spiral, out/identify, out/seawing_square, and the robot run
// out/robot against the simulated robot out/sim), made once, short, in one directory
// with scripts/ linked to the sources so that `scripts/plot_study.py ...` examples run as written.
class PlotFixture : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    fs::create_symlink(kSource + "/scripts", dir_->file("scripts"));
    fs::create_directories(dir_->file("out"));
    std::string sim = with_paths(read_text(kSource + "/config/studies/paper_simulation.yaml"));
    sim = std::regex_replace(sim, std::regex("duration: 600\\.0"), "duration: 30.0");
    write_text(dir_->file("sim.yaml"), sim);
    std::string exp = with_paths(read_text(kSource + "/config/studies/paper_experiment.yaml"));
    exp = std::regex_replace(exp, std::regex("duration: 420\\.0"), "duration: 30.0");
    exp = std::regex_replace(exp, std::regex("trials: 10"), "trials: 2");
    write_text(dir_->file("exp.yaml"), exp);
    std::string bench = with_paths(read_text(kSource + "/config/benchmarks/tracking.yaml"));
    bench = std::regex_replace(bench, std::regex("duration: (600|420)\\.0"), "duration: 40.0");
    bench = std::regex_replace(bench, std::regex("cases: 500"), "cases: 4");
    write_text(dir_->file("bench.yaml"), bench);
    std::string mission = with_paths(read_text(kSource + "/config/missions/seawing_square.yaml"));
    mission = std::regex_replace(mission, std::regex("time_limit: 20000"), "time_limit: 600");
    write_text(dir_->file("mission.yaml"), mission);
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"study", dir_->file("sim.yaml"), "--out", "out/paper_simulation", "--no-plots"},
          std::vector<std::string>{"study", dir_->file("exp.yaml"), "--out", "out/paper_experiment", "--no-plots"},
          std::vector<std::string>{"simulate", "straight_glide", "--out", "out/straight_glide"},
          std::vector<std::string>{"simulate", "seawing_spiral", "--out", "out/seawing_spiral"},
          std::vector<std::string>{"benchmark", dir_->file("bench.yaml"), "--out", "out/bench_test", "--no-plots",
                                   "--quiet"},
          std::vector<std::string>{"identify", kSource + "/tests/data/identification/quick_synthetic.yaml", "--out",
                                   "out/identify", "--no-plots"},
          std::vector<std::string>{"mission", dir_->file("mission.yaml"), "--out", "out/seawing_square", "--no-plots",
                                   "--quiet"}}) {
      const CliResult r = run_cli_env("", args, *dir_);
      ASSERT_EQ(r.exit_code, 0) << args[0] << ": " << r.err;
    }
    // A robot run as docs/robot.md flies it (20 s of it): sim-robot on a stepped clock into
    // out/sim, run-robot into out/robot. The wait for the port is bounded (30 s).
    const std::string gt = shell_quote(GLIDETRACK_CLI);
    const CliResult robot = run_line(
        "{ " + gt + " sim-robot sim_tank --port 0 --port-file sim.port --out out/sim --quiet --lifetime 300 & }; " +
        "sim=$!; n=0; while [ ! -s sim.port ] && [ $n -lt 600 ]; do sleep 0.05; n=$((n+1)); done; " + gt +
        " run-robot run_eq21 --port \"$(cat sim.port)\" --duration 20 --out out/robot --quiet; rc=$?; "
        "kill $sim; wait $sim; exit $rc");
    ASSERT_EQ(robot.exit_code, 0) << "robot run: " << robot.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  // Runs a shell command line in the fixture directory; the figures it prints must exist.
  static CliResult run_line(const std::string& line) {
    const std::string out = dir_->file("line_out.txt"), err = dir_->file("line_err.txt");
    const std::string cmd = "cd " + shell_quote(dir_->path()) + " && " + line + " >" + shell_quote(out) + " 2>" +
                            shell_quote(err);
    const int status = std::system(cmd.c_str());
    CliResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_text(out);
    r.err = read_text(err);
    return r;
  }
  static std::vector<std::string> figures_printed(const CliResult& r) {
    std::vector<std::string> files;
    std::istringstream lines(r.out);
    for (std::string l; std::getline(lines, l);) {
      if (std::regex_search(l, std::regex("\\.(png|pdf|svg)$"))) files.push_back(l);
    }
    return files;
  }
  static void expect_figure(const std::string& path) {
    const std::string file = path[0] == '/' ? path : dir_->file(path);
    ASSERT_TRUE(fs::is_regular_file(file)) << file;
    const std::string bytes = read_text(file);
    EXPECT_GT(bytes.size(), 5000u) << file;
    const std::string ext = fs::path(file).extension().string();
    if (ext == ".png") {
      EXPECT_EQ(bytes.substr(1, 3), "PNG") << file;
    } else if (ext == ".pdf") {
      EXPECT_EQ(bytes.substr(0, 5), "%PDF-") << file;
    } else {
      EXPECT_NE(bytes.find("<svg"), std::string::npos) << file;
    }
  }
  static TempDir* dir_;
};
TempDir* PlotFixture::dir_ = nullptr;

// Example command lines in `text`: lines that start (after spaces, or "$ ") with
// "glidetrack plot", "./build/glidetrack plot" or "/usr/bin/python3 scripts/plot", with any
// trailing "# comment" removed.
std::vector<std::string> examples_in(const std::string& text) {
  std::vector<std::string> found;
  std::istringstream lines(text);
  const std::regex example("^\\s*(\\$ )?((\\./build/)?glidetrack plot |/usr/bin/python3 scripts/plot)");
  for (std::string l; std::getline(lines, l);) {
    if (!std::regex_search(l, example)) continue;
    l = std::regex_replace(l, std::regex("\\s+#.*$"), "");
    l = std::regex_replace(l, std::regex("^\\s*(\\$ )?"), "");
    found.push_back(l);
  }
  return found;
}

std::string runnable(std::string line) {
  line = std::regex_replace(line, std::regex("^(\\./build/)?glidetrack "), shell_quote(GLIDETRACK_CLI) + " ");
  return line;
}

}  // namespace

TEST_F(PlotFixture, EveryKindOfOutputIsPlotted) {
  struct Case {
    std::string path;
    std::vector<std::string> figures;
  };
  const std::vector<Case> cases = {
      {"out/paper_simulation", {"out/paper_simulation/linear.png", "out/paper_simulation/sawtooth.png"}},
      {"out/paper_experiment",
       {"out/paper_experiment/eq21.png", "out/paper_experiment/eq21_velocity.png", "out/paper_experiment/eq22.png"}},
      {"out/identify", {"out/identify/convergence.png", "out/identify/overlay_glide.png", "out/identify/overlay_spiral.png"}},
      {"out/straight_glide", {"out/straight_glide/log.png"}},
      {"out/seawing_spiral", {"out/seawing_spiral/log.png"}},  // no tail: the roll of the movable mass
      {"out/bench_test", {"out/bench_test/ratio_cdf.png", "out/bench_test/worst_cases.png"}},
      {"out/seawing_square", {"out/seawing_square/mission.png"}},  // every law of a mission
      {"out/seawing_square/ilos/log.csv", {"out/seawing_square/ilos/log.png"}},
      {"out/paper_simulation/linear/pid/log.csv", {"out/paper_simulation/linear/pid/log.png"}},
      {"out/paper_experiment/eq22/baseline/trial_1/log.csv",
       {"out/paper_experiment/eq22/baseline/trial_1/log.png", "out/paper_experiment/eq22/baseline/trial_1/log_velocity.png"}},
      {"out/robot", {"out/robot/log.png"}},  // the estimate only: no plant.csv beside it
      {"out/sim", {"out/sim/plant.png"}},    // the simulated robot's true state
  };
  for (const Case& c : cases) {
    const CliResult r = run_line(runnable("glidetrack plot " + c.path));
    ASSERT_EQ(r.exit_code, 0) << c.path << ": " << r.err;
    std::set<std::string> printed;
    for (const std::string& f : figures_printed(r)) printed.insert(fs::path(f).lexically_normal().string());
    for (const std::string& f : c.figures) {
      expect_figure(f);
      EXPECT_TRUE(printed.count(fs::path(dir_->file(f)).lexically_normal().string()) || printed.count(f))
          << c.path << " did not print " << f << ":\n" << r.out;
    }
  }
}

TEST_F(PlotFixture, PdfAndSvgGoWhereOutSays) {
  for (const char* format : {"pdf", "svg"}) {
    const std::string out = std::string("figures_") + format;
    const CliResult r = run_line(runnable("glidetrack plot out/straight_glide --format " + std::string(format) +
                                          " --out " + out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    expect_figure(out + "/log." + format);
  }
}

TEST_F(PlotFixture, NothingToPlotIsABadInput) {
  const CliResult missing = run_line(runnable("glidetrack plot out/no_such_run"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("out/no_such_run: no such file or directory"), std::string::npos) << missing.err;
  fs::create_directories(dir_->file("empty"));
  const CliResult empty = run_line(runnable("glidetrack plot empty"));
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.err.find("nothing to plot"), std::string::npos) << empty.err;
  write_text(dir_->file("table.csv"), "a,b\n1,2\n");
  const CliResult other = run_line(runnable("glidetrack plot table.csv"));
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("not a glidetrack log"), std::string::npos) << other.err;
  const CliResult bad_traj = run_line(runnable("glidetrack plot out/paper_simulation --trajectories nope"));
  EXPECT_EQ(bad_traj.exit_code, 2);
  EXPECT_NE(bad_traj.err.find("no logs for nope"), std::string::npos) << bad_traj.err;
  const CliResult bad_format = run_line(runnable("glidetrack plot out/straight_glide --format jpg"));
  EXPECT_EQ(bad_format.exit_code, 2);
  // one shard of a benchmark holds no report yet
  fs::create_directories(dir_->file("shard1"));
  write_text(dir_->file("shard1/shard.json"), "{}");
  const CliResult shard = run_line(runnable("glidetrack plot shard1"));
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_NE(shard.err.find("benchmark-merge"), std::string::npos) << shard.err;
}

TEST_F(PlotFixture, EveryExampleOfTheDocsAndTheHelpRuns) {
  // Given the examples of the README, docs/*.md, `glidetrack plot --help` and the figure
  // scripts' --help
  // (an example given in several places runs once)
  std::vector<std::string> examples;
  std::set<std::string> seen;
  auto add = [&](const std::string& text, const std::string& where) {
    for (const std::string& e : examples_in(text)) {
      if (seen.insert(e).second) examples.push_back(e + "\t" + where);
    }
  };
  add(read_text(kSource + "/README.md"), "README.md");
  for (const auto& entry : fs::directory_iterator(kSource + "/docs"))
    add(read_text(entry.path().string()), "docs/" + entry.path().filename().string());
  add(run_line(runnable("glidetrack plot --help")).out, "glidetrack plot --help");
  for (const char* script : {"plot.py", "plot_study.py", "plot_experiment.py", "plot_identification.py", "plot_simulate.py",
                             "plot_benchmark.py", "plot_mission.py", "plot_robot.py"})
    add(run_line(std::string("/usr/bin/python3 scripts/") + script + " --help").out, std::string(script) + " --help");
  // Then there are examples for each kind, and each one runs and writes its figures
  ASSERT_GE(examples.size(), 12u);
  for (const std::string& e : examples) {
    const std::string line = e.substr(0, e.find('\t')), where = e.substr(e.find('\t') + 1);
    const CliResult r = run_line(runnable(line));
    EXPECT_EQ(r.exit_code, 0) << where << ": " << line << "\n" << r.err;
    const std::vector<std::string> figures = figures_printed(r);
    EXPECT_FALSE(figures.empty()) << where << ": " << line << " printed no figure\n" << r.out;
    for (const std::string& f : figures) expect_figure(f);
  }
}

TEST_F(PlotFixture, ARobotRunIsDrawnAgainstTheTruthOfTheSimulatedRobot) {
  // Given the robot run and the simulated robot's plant log, with text kept as text in SVG
  // (matplotlibrc svg.fonttype: none) so that the figures can be read
  write_text(dir_->file("mplrc"), "svg.fonttype: none\n");
  // When the run is plotted with --truth
  const CliResult r = run_line("MATPLOTLIBRC=mplrc " + runnable("glidetrack plot out/robot --truth out/sim --format svg "
                                                                 "--out figures_robot"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Then it draws the estimate's figure and truth.svg
  expect_figure("figures_robot/log.svg");
  expect_figure("figures_robot/truth.svg");
  const std::vector<std::string> printed = figures_printed(r);
  EXPECT_EQ(printed.size(), 2u) << r.out;
  // And truth.svg says what it draws: the estimate against the true state, by panel
  const std::string svg = read_text(dir_->file("figures_robot/truth.svg"));
  for (const char* text : {"run-robot: proposed backstepping, reference Eq. (21): estimate against the simulated robot",
                           "(a) path, plan view", "(b) depth", "(c) pitch", "(d) heading", "(e) error of the estimate",
                           "estimate (log.csv)", "truth (plant.csv)", "AprilTag fixes", "reference"})
    EXPECT_NE(svg.find(text), std::string::npos) << text;
  EXPECT_EQ(svg.find("open loop"), std::string::npos);
  // And the truth drawn is the plant's, at the run's cycles: the figure's truth curves hold
  // sim-robot's x, y, z, theta and psi at every row's server time, and differ from the estimate
  const CliResult check = run_line(
      "/usr/bin/python3 -c \"import sys; sys.path.insert(0, 'scripts'); import numpy as np, plot_robot, plot_common; "
      "log = plot_common.read_log('out/robot/log.csv', plot_robot.ROBOT_COLUMNS); "
      "plant = plot_common.read_log('out/sim/plant.csv', plot_robot.PLANT_COLUMNS); "
      "true = plot_robot.truth_at(log, plant); "
      "fig = plot_robot.figure_robot('out/robot/log.csv', 'out/sim/plant.csv'); "
      "lines = [l for ax in fig.axes for l in ax.get_lines() if l.get_color() == 'black' and l.get_linewidth() == 1.0]; "
      "want = [true['y'], true['z'], true['theta'] * 180 / np.pi, np.unwrap(true['psi']) * 180 / np.pi]; "
      "drawn = [np.asarray(l.get_ydata(), float) for l in lines[:4]]; "
      "k = np.searchsorted(plant['t'], log['t_clock'] - 1e-9); "
      "at = np.abs(plant['t'][k] - log['t_clock']) < 1e-9; "
      "print('every row on a plant row', bool(at.all()), log['t'].size); "
      "print('x matches', bool(np.allclose(true['x'][at], plant['x'][k[at]], atol=1e-12))); "
      "print('drawn', all(d.size == w.size and np.allclose(d, w, atol=1e-9) for d, w in zip(drawn, want))); "
      "print('estimate differs', bool(np.max(np.abs(log['x'] - true['x'])) > 1e-4))\"");
  ASSERT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.out.find("every row on a plant row True 201"), std::string::npos) << check.out;  // t = 0..20 s
  EXPECT_NE(check.out.find("x matches True"), std::string::npos) << check.out;
  EXPECT_NE(check.out.find("drawn True"), std::string::npos) << check.out;
  EXPECT_NE(check.out.find("estimate differs True"), std::string::npos) << check.out;
}

TEST_F(PlotFixture, ThePlantOfTheSimulatedRobotIsTitledAsItsTrueStateInClosedLoop) {
  write_text(dir_->file("mplrc"), "svg.fonttype: none\n");
  const CliResult r =
      run_line("MATPLOTLIBRC=mplrc " + runnable("glidetrack plot out/sim --format svg --out figures_sim"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg = read_text(dir_->file("figures_sim/plant.svg"));
  EXPECT_NE(svg.find("true state (closed loop, commanded by its client)"), std::string::npos);
  EXPECT_EQ(svg.find("open loop"), std::string::npos);
}

TEST_F(PlotFixture, ATruthOfAnotherRunOrOfNoRobotRunIsABadInput) {
  // Given a plant log whose commands are not the run's (another run's), then plot refuses it
  const std::string plant = read_text(dir_->file("out/sim/plant.csv"));
  std::istringstream lines(plant);
  std::string header, line, other;
  std::getline(lines, header);
  other = header + "\n";
  std::vector<std::string> names;
  for (std::stringstream h(header); std::getline(h, line, ',');) names.push_back(line);
  const std::size_t pump = static_cast<std::size_t>(std::find(names.begin(), names.end(), "pump_pct_cmd") - names.begin());
  ASSERT_LT(pump, names.size());
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    for (std::stringstream c(line); std::getline(c, header, ',');) cells.push_back(header);
    cells[pump] = std::to_string(std::stod(cells[pump]) + 3.0);
    for (std::size_t i = 0; i < cells.size(); ++i) other += (i ? "," : "") + cells[i];
    other += "\n";
  }
  fs::create_directories(dir_->file("other_sim"));
  write_text(dir_->file("other_sim/plant.csv"), other);
  const CliResult wrong = run_line(runnable("glidetrack plot out/robot --truth other_sim --out figures_other"));
  EXPECT_EQ(wrong.exit_code, 2) << wrong.err;
  EXPECT_NE(wrong.err.find("the plant log of another run"), std::string::npos) << wrong.err;
  // And --truth of a log that is not a robot run, or of no file, is a bad input
  const CliResult not_robot = run_line(runnable("glidetrack plot out/straight_glide --truth out/sim"));
  EXPECT_EQ(not_robot.exit_code, 2);
  EXPECT_NE(not_robot.err.find("not a run-robot log"), std::string::npos) << not_robot.err;
  const CliResult missing = run_line(runnable("glidetrack plot out/robot --truth no_such_sim"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("--truth no_such_sim: no such file"), std::string::npos) << missing.err;
}
