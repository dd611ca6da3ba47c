// SPDX-License-Identifier: BSD-3-Clause
// glidetrack plot DIR_OR_LOG [--format png|pdf|svg] [--out DIR] [--trajectories A,B]
//                            [--controllers A,B|all] [--trial K] [--show-limits] [--truth PLANT] [--quiet]
// Draws whatever a command logged (scripts/plot.py decides from the files): a study, an
// experiment study, an identify run, a tracking benchmark, one tracking or trial log, or an
// open-loop log (simulate, sim-robot's plant), a robot run (with sim-robot's plant.csv: the
// estimate against the truth). Exit codes: 0 figures written; 1 a log cannot be read or plotting
// failed; 2 bad input (no such path, nothing to plot, unknown trajectory or trial).
#include <filesystem>
#include <iostream>
#include <system_error>

#include "cli_support.h"
#include "command_registry.h"
#include "data_dir.h"

namespace glidetrack::app {
namespace {

struct PlotOptions {
  std::string path;
  std::string format = "png";
  std::string out;
  CLI::Option* out_option = nullptr;
  std::string trajectories;
  std::string controllers;
  int trial = 0;
  std::string truth;
  bool show_limits = false;
  bool quiet = false;
};

constexpr const char* kExamples = R"(Examples, after the README's runs:
  glidetrack plot out/paper_simulation                        # Figs. 4-5 of the study
  glidetrack plot out/paper_simulation --trajectories linear --format pdf
  glidetrack plot out/paper_simulation/sawtooth/pid/log.csv   # one run of the study
  glidetrack plot out/paper_experiment --trial 1              # Figs. 8, 9, 11
  glidetrack plot out/straight_glide                          # a simulate run
  glidetrack plot out/seawing_spiral --show-limits            # Seawing, with its actuator ranges
  glidetrack plot out/identify --out out/figures
  glidetrack plot out/bench_test --format pdf                 # a tracking benchmark
  glidetrack plot out/robot --truth out/sim                   # a robot run against sim-robot's truth
Figures go next to what they plot (or into --out); each file written is printed.)";

// What a path that is neither a regular file nor a directory is, for the message; empty for a
// regular file, a directory or nothing at all (which the script reports as missing).
std::string special_file_kind(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  switch (fs::status(path, ec).type()) {
    case fs::file_type::fifo: return "a named pipe";
    case fs::file_type::socket: return "a socket";
    case fs::file_type::block: return "a block device";
    case fs::file_type::character: return "a character device";
    default: return "";
  }
}

int run_plot(const PlotOptions& opt) {
  // A pipe or a device is never a log: refuse it here, before a script would block reading it.
  if (const std::string kind = special_file_kind(opt.path); !kind.empty())
    throw CLI::ValidationError("path", "expected a log file or a directory, got '" + opt.path + "', which is " + kind);
  if (!opt.truth.empty())
    if (const std::string kind = special_file_kind(opt.truth); !kind.empty())
      throw CLI::ValidationError("--truth", "expected a plant.csv or its directory, got '" + opt.truth + "', which is " +
                                                kind);
  std::vector<std::string> args = {opt.path, "--format", opt.format, "--trial", std::to_string(opt.trial)};
  if (opt.out_option->count() > 0) {
    prepare_output_dir(opt.out);  // a file, an empty path or an unwritable place: exit 2 before plotting
    args.insert(args.end(), {"--out", opt.out});
  }
  if (!opt.trajectories.empty()) args.insert(args.end(), {"--trajectories", opt.trajectories});
  if (!opt.controllers.empty()) args.insert(args.end(), {"--controllers", opt.controllers});
  if (opt.show_limits) args.emplace_back("--show-limits");
  if (!opt.truth.empty()) args.insert(args.end(), {"--truth", opt.truth});
  const int status = run_python_script("plot.py", args, opt.quiet);
  if (status == 0) return kExitOk;
  return status == kExitBadInput ? kExitBadInput : kExitFailure;
}

std::function<int()> setup(CLI::App& app) {
  auto opt = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "Plot a study, an experiment, an identify run, a benchmark, or one log (simulate, tracking, run-robot)");
  cmd->add_option("path", opt->path, "a directory written by a glidetrack command, or one log.csv")->required();
  cmd->add_option("--format", opt->format, "figure format")->check(CLI::IsMember({"png", "pdf", "svg"}));
  opt->out_option = cmd->add_option("--out", opt->out, "directory for the figures (default: next to what is plotted)");
  cmd->add_option("--trajectories", opt->trajectories, "studies: comma-separated trajectories (default: all)");
  cmd->add_option("--controllers", opt->controllers,
                  "simulation studies: controllers to overlay, or 'all' (default: proposed,baseline,pid)");
  cmd->add_option("--trial", opt->trial, "experiment studies: the trial drawn")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--show-limits", opt->show_limits, "draw the actuator ranges the run.json records on the inputs");
  cmd->add_option("--truth", opt->truth,
                  "robot runs: sim-robot's plant.csv (or its directory) to draw the estimate against, as truth.png "
                  "(default: a plant.csv beside the log)");
  add_quiet_flag(cmd, opt->quiet)->description("do not list the figures written (errors still on stderr)");
  cmd->footer(kExamples);
  return [opt] { return run_plot(*opt); };
}

static RegisterCommand reg("plot", setup);

}  // namespace
}  // namespace glidetrack::app
