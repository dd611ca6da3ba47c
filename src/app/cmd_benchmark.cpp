// SPDX-License-Identifier: BSD-3-Clause
// glidetrack benchmark BENCHMARK --out DIR [--split train|test] [--shard I/N] [--seed S]
//                      [--threads N] [--no-plots] [--quiet] [--max-log-size BYTES]
// glidetrack benchmark-merge DIR... --out DIR [--threads N] [--no-plots] [--quiet] [--max-log-size BYTES]
// The tracking benchmark (simulation/benchmark.h, docs/benchmark.md): every controller of the
// benchmark file on every generated case of one split. Without --shard it writes
// DIR/summary.md, DIR/cases.csv, the logs of the worst cases under DIR/worst/<case>/<controller>/,
// the figures DIR/ratio_cdf.png and DIR/worst_cases.png (scripts/plot_benchmark.py) and
// DIR/run.json. With --shard I/N it runs every N-th case only and writes DIR/shard.json;
// benchmark-merge combines the shard directories of a split into the same files, byte for
// byte, as one unsharded run (run.json aside, which records the run itself). On a terminal a
// progress line counts the cases.
// Exit codes: 0 done (a controller whose run turned non-finite is a result, reported as a
// failure); 1 plotting failed or an output could not be written; 2 bad input (worst-case logs
// that would exceed --max-log-size included); 130/143 on SIGINT/SIGTERM, with run.json saying so.
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_support.h"
#include "command_registry.h"
#include "data_dir.h"
#include "progress.h"
#include "run_record.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/io/scenario_file.h"
#include "glidetrack/io/input_files.h"
#include "glidetrack/io/sha256.h"
#include "glidetrack/simulation/benchmark.h"
#include "glidetrack/util/interrupt.h"
#include "glidetrack/util/parallel.h"

namespace glidetrack::app {

namespace {

struct BenchmarkOptions {
  std::string file;
  std::string out;
  std::string split = "test";
  std::string shard;
  std::vector<std::string> shard_dirs;
  int threads = 0;
  std::uint64_t seed = 0;
  CLI::Option* seed_option = nullptr;
  bool no_plots = false;
  bool quiet = false;
  std::uint64_t max_log_bytes = kDefaultMaxLogBytes;
};

// Refuses a report whose worst-case logs cannot fit before anything runs.
void require_worst_logs_fit(const ConfigNode& root, const BenchmarkSpec& spec, long cases, std::uint64_t limit) {
  const LogSet logs = worst_case_logs(spec, cases);
  require_log_fits(
      logs.count * logs.rows, logs.columns, limit, [&] { return root.at("report").at("worst_cases"); },
      std::to_string(static_cast<long>(logs.count)) + " worst-case logs of up to " +
          std::to_string(static_cast<long>(logs.rows)) + " rows of " + std::to_string(logs.columns) + " columns");
}

// The report of a whole split, from an unsharded run or merged shards, with a progress line
// over the worst cases it logs again. Returns the summary.
std::string write_report(const BenchmarkSpec& spec, Split split, const std::vector<CaseResult>& results,
                         const std::filesystem::path& out, int threads, bool quiet) {
  const std::vector<long> worst = worst_cases(spec, results);
  ProgressLine progress("benchmark", "worst-case logs", worst.size(), quiet);
  const std::string summary =
      write_benchmark_report(spec, split, results, worst, out, threads, [&] { progress.tick(); });
  progress.finish();
  return summary;
}

// run.json of a benchmark or a merge: the split, its seed, the controllers, threads and the
// vehicle's actuators.
RunRecord benchmark_record(const std::string& command, const std::string& file, const BenchmarkSpec& spec, Split split,
                           const std::filesystem::path& out, int threads) {
  RunRecord record(command, file, out);
  record.info().integrator = integrator_name(spec.sim.integrator);
  record.extra()["split"] = to_string(split);
  record.extra()["seed"] = split_settings(spec, split).seed;
  record.extra()["controllers"] = spec.controllers.size();
  record.extra()["threads"] = threads;
  record.extra()["actuators"] = actuators_json(spec.sim.limits);
  return record;
}

// Runs `work` (which writes the outputs), then the figures; records how it ended in run.json.
template <typename Work>
int run_and_record(RunRecord& record, const BenchmarkOptions& opt, const std::string& what, const std::string& not_written,
                   bool plot, Work&& work) {
  try {
    work();
  } catch (const Interrupted& e) {
    const std::string message = std::string(e.what()) + "; " + not_written + " not written";
    std::cerr << "error: " << what << ": " << message << "\n";
    return record.finish(exit_code_for_signal(e.signal()), StopReason::kInterrupted, message);
  } catch (const LogWriteError& e) {
    std::cerr << "error: " << what << ": " << e.what() << "\n";
    return record.finish(kExitFailure, StopReason::kWriteError, e.what());
  }
  int plot_status = 0;
  if (plot) plot_status = run_plot_script("plot_benchmark.py", opt.out, opt.quiet);
  record.extra()["plots"] = plot ? (plot_status == 0 ? "written" : "failed") : "skipped";
  return record.finish(plot_status == 0 ? kExitOk : kExitFailure, StopReason::kCompleted);
}

int run_benchmark_command(BenchmarkOptions opt) {
  opt.file = resolve_config(opt.file, "benchmarks", "benchmark");
  const ConfigNode root = ConfigNode::load_file(opt.file);
  BenchmarkSpec spec = read_benchmark(root);
  const Split split = split_option(opt.split);
  const Shard shard = shard_option(opt.shard);
  if (opt.seed_option->count() > 0)
    seed_option(split_settings(spec, split), split_settings(spec, split == Split::kTrain ? Split::kTest : Split::kTrain),
                split, opt.seed);
  const long cases = split_settings(spec, split).cases;
  if (opt.shard.empty()) require_worst_logs_fit(root, spec, cases, opt.max_log_bytes);
  const std::filesystem::path out = prepare_output_dir(opt.out);
  const int threads = thread_count(opt.threads);

  RunRecord record = benchmark_record("benchmark", opt.file, spec, split, out, threads);
  if (!opt.shard.empty()) record.extra()["shard"] = opt.shard;
  const std::vector<long> indices = shard_cases(cases, shard);
  record.extra()["cases"] = indices.size();
  const bool sharded = !opt.shard.empty();
  return run_and_record(
      record, opt, opt.file, sharded ? "shard.json" : "summary.md and cases.csv", !sharded && !opt.no_plots, [&] {
        ProgressLine progress("benchmark", "cases", indices.size(), opt.quiet);
        const std::vector<CaseResult> results =
            run_benchmark(spec, split, indices, threads, [&] { progress.tick(); });
        progress.finish();
        const double run_wall = record.elapsed();
        record.extra()["simulation_wall_time_s"] = run_wall;
        if (sharded) {
          try {
            write_json_file(out / "shard.json", shard_json(spec, sha256_file_hex(opt.file), split, shard, results,
                                                           recorded_input_files()));
          } catch (const std::runtime_error& e) {
            throw LogWriteError(e.what());
          }
          if (!opt.quiet)
            std::cout << "shard " << opt.shard << " of the " << to_string(split) << " split: " << indices.size()
                      << " cases written to " << (out / "shard.json").string() << " (" << run_wall
                      << " s simulation)\n";
        } else {
          const std::string summary = write_report(spec, split, results, out, threads, opt.quiet);
          if (!opt.quiet)
            std::cout << summary << "\nbenchmark written to " << opt.out << " (" << indices.size() << " cases, "
                      << run_wall << " s simulation)\n";
        }
      });
}

int run_merge_command(const BenchmarkOptions& opt) {
  std::vector<ShardFile> shards;
  for (const std::string& dir : opt.shard_dirs)
    shards.push_back(read_shard_json((std::filesystem::path(dir) / "shard.json").string()));
  if (shards.empty()) throw CLI::ValidationError("DIR", "expected at least one shard directory");
  const std::vector<CaseResult> results = merge_shards(shards);
  const ShardFile& first = shards.front();
  // The report needs the benchmark file the shards ran, unchanged.
  // The shard names the benchmark file; a device or a pipe there is refused at that key.
  std::string sha;
  try {
    sha = sha256_file_hex(first.benchmark_file);
  } catch (const ConfigError& e) {
    throw ConfigError(first.path, 0, "benchmark", e.expectation() + " ('" + first.benchmark_file + "')");
  }
  if (sha != first.benchmark_sha256)
    throw ConfigError(first.path, 0, "benchmark_sha256",
                      "the benchmark file " + first.benchmark_file + " as the shards ran it, but it has changed since");
  // So does every file it pulled in (the vehicle, the presets and theirs): a shard run on a
  // changed vehicle would merge into a report of another vehicle.
  for (std::size_t i = 0; i < first.inputs.size(); ++i) {
    const InputFile& f = first.inputs[i];
    std::error_code ec;
    if (!std::filesystem::is_regular_file(f.path, ec) || sha256_file_hex(f.path) != f.sha256)
      throw ConfigError(first.path, 0, "inputs[" + std::to_string(i) + "].sha256",
                        "expected the input file " + f.path + " as the shards ran it, but it has changed since");
  }
  const ConfigNode root = ConfigNode::load_file(first.benchmark_file);
  BenchmarkSpec spec = read_benchmark(root);
  split_settings(spec, first.split).seed = first.seed;  // the shards' seed, --seed included
  std::vector<std::string> names;
  for (const ControllerSpec& c : spec.controllers) names.push_back(c.name);
  if (names != first.controllers)
    throw ConfigError(first.path, 0, "controllers", "the controllers of " + first.benchmark_file);
  require_worst_logs_fit(root, spec, static_cast<long>(results.size()), opt.max_log_bytes);
  const std::filesystem::path out = prepare_output_dir(opt.out);
  const int threads = thread_count(opt.threads);

  RunRecord record = benchmark_record("benchmark-merge", first.benchmark_file, spec, first.split, out, threads);
  record.extra()["cases"] = results.size();
  record.extra()["shards"] = shards.size();
  return run_and_record(record, opt, first.benchmark_file, "summary.md and cases.csv", !opt.no_plots, [&] {
    const std::string summary = write_report(spec, first.split, results, out, threads, opt.quiet);
    if (!opt.quiet)
      std::cout << summary << "\nbenchmark of " << shards.size() << " shards written to " << opt.out << " ("
                << results.size() << " cases)\n";
  });
}

std::function<int()> setup(CLI::App& app) {
  auto opt = std::make_shared<BenchmarkOptions>();
  CLI::App* sub = app.add_subcommand("benchmark", "Run the tracking benchmark: every controller on every case of a split");
  sub->add_option("benchmark", opt->file, "Benchmark file, or the name of a shipped one (e.g. tracking)")->required();
  sub->add_option("--out", opt->out, "Output directory")->required();
  sub->add_option("--split", opt->split, "The split to run: train or test");
  sub->add_option("--shard", opt->shard, "Run only shard I of N (every N-th case) and write DIR/shard.json")
      ->default_str("");
  add_threads_option(sub, opt->threads);
  opt->seed_option = add_seed_option(sub, opt->seed, "the split's cases (default: the benchmark file's seed of the split)");
  opt->seed_option->default_str("");
  sub->add_flag("--no-plots", opt->no_plots, "Skip the figures");
  add_quiet_flag(sub, opt->quiet);
  add_max_log_size_option(sub, opt->max_log_bytes);
  return [opt]() { return run_benchmark_command(*opt); };
}

std::function<int()> setup_merge(CLI::App& app) {
  auto opt = std::make_shared<BenchmarkOptions>();
  CLI::App* sub = app.add_subcommand("benchmark-merge", "Combine the shard directories of a benchmark split into its report");
  sub->add_option("dirs", opt->shard_dirs, "Shard directories (each holding a shard.json)")->required();
  sub->add_option("--out", opt->out, "Output directory")->required();
  add_threads_option(sub, opt->threads);
  sub->add_flag("--no-plots", opt->no_plots, "Skip the figures");
  add_quiet_flag(sub, opt->quiet);
  add_max_log_size_option(sub, opt->max_log_bytes);
  return [opt]() { return run_merge_command(*opt); };
}

RegisterCommand reg("benchmark", setup);
RegisterCommand reg_merge("benchmark-merge", setup_merge);

}  // namespace
}  // namespace glidetrack::app
