// SPDX-License-Identifier: BSD-3-Clause
// glidetrack path-benchmark BENCHMARK --out DIR [--split train|test] [--shard I/N] [--seed S]
//                           [--cases N] [--threads N] [--quiet]
// glidetrack path-benchmark-merge DIR... --out DIR [--quiet]
// The path-following benchmark (simulation/path_benchmark.h, docs/guidance.md): every guidance
// law of the benchmark file on every generated mission of one split. It writes DIR/report.md
// (the laws against the baseline, overall and per current band), DIR/cases.csv (every metric of
// every case and law) and DIR/run.json. With --shard I/N it runs every N-th case only and
// writes DIR/shard.json beside its cases.csv; path-benchmark-merge combines the shard
// directories of a split into the same report.md and cases.csv, byte for byte, as one
// unsharded run. --cases N runs the split's first N cases only (a reduced split).
// Exit codes: 0 done (a law whose run turned non-finite is a result); 1 an output could not
// be written; 2 bad input; 130/143 on SIGINT/SIGTERM, with run.json saying so.
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_support.h"
#include "command_registry.h"
#include "data_dir.h"
#include "progress.h"
#include "run_record.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/io/json.h"
#include "glidetrack/io/input_files.h"
#include "glidetrack/io/sha256.h"
#include "glidetrack/simulation/benchmark_shards.h"
#include "glidetrack/simulation/path_benchmark.h"
#include "glidetrack/util/interrupt.h"
#include "glidetrack/util/parallel.h"

namespace glidetrack::app {

namespace {

struct PathBenchmarkOptions {
  std::string file, out, split = "test", shard;
  std::vector<std::string> shard_dirs;
  int threads = 0;
  long cases = 0;
  std::uint64_t seed = 0;
  CLI::Option* seed_option = nullptr;
  bool quiet = false;
};

void write_outputs(const PathBenchmarkSpec& spec, Split split, const std::vector<PathCaseResult>& results,
                   const std::filesystem::path& out, bool report) {
  write_text_file((out / "cases.csv").string(), path_cases_csv(spec, results));
  if (report) write_text_file((out / "report.md").string(), path_report_md(spec, split, results));
}

RunRecord path_record(const std::string& command, const std::string& file, const PathBenchmarkSpec& spec, Split split,
                      const std::filesystem::path& out, int threads) {
  RunRecord record(command, file, out);
  record.info().integrator = integrator_name(spec.sim.integrator);
  record.extra()["split"] = to_string(split);
  record.extra()["seed"] = split_settings(spec, split).seed;
  record.extra()["laws"] = spec.laws.size();
  record.extra()["baseline"] = spec.baseline;
  record.extra()["threads"] = threads;
  record.extra()["actuators"] = actuators_json(spec.sim.limits);
  return record;
}

template <typename Work>
int run_and_record(RunRecord& record, const std::string& what, Work&& work) {
  try {
    work();
  } catch (const Interrupted& e) {
    const std::string message = std::string(e.what()) + "; report.md and cases.csv not written";
    std::cerr << "error: " << what << ": " << message << "\n";
    return record.finish(exit_code_for_signal(e.signal()), StopReason::kInterrupted, message);
  } catch (const LogWriteError& e) {
    std::cerr << "error: " << what << ": " << e.what() << "\n";
    return record.finish(kExitFailure, StopReason::kWriteError, e.what());
  }
  return record.finish(kExitOk, StopReason::kCompleted);
}

int run_command(PathBenchmarkOptions opt) {
  opt.file = resolve_config(opt.file, "benchmarks", "path benchmark");
  const ConfigNode root = ConfigNode::load_file(opt.file);
  PathBenchmarkSpec spec = read_path_benchmark(root);
  const Split split = split_option(opt.split);
  const Shard shard = shard_option(opt.shard);
  SplitSettings& settings = split_settings(spec, split);
  if (opt.seed_option->count() > 0)
    seed_option(settings, split_settings(spec, split == Split::kTrain ? Split::kTest : Split::kTrain), split, opt.seed);
  if (opt.cases > 0) settings.cases = std::min(settings.cases, opt.cases);
  const std::filesystem::path out = prepare_output_dir(opt.out);
  const int threads = thread_count(opt.threads);
  RunRecord record = path_record("path-benchmark", opt.file, spec, split, out, threads);
  const std::vector<long> indices = shard_cases(settings.cases, shard);
  record.extra()["cases"] = indices.size();
  if (!opt.shard.empty()) record.extra()["shard"] = opt.shard;
  const bool sharded = !opt.shard.empty();
  return run_and_record(record, opt.file, [&] {
    ProgressLine progress("path-benchmark", "cases", indices.size(), opt.quiet);
    const std::vector<PathCaseResult> results =
        run_path_benchmark(spec, split, indices, threads, [&] { progress.tick(); });
    progress.finish();
    write_outputs(spec, split, results, out, !sharded);
    if (sharded) {
      Json j = Json::object();
      j["kind"] = "path_benchmark_shard";
      j["benchmark"] = opt.file;
      j["benchmark_sha256"] = sha256_file_hex(opt.file);
      j["split"] = to_string(split);
      j["seed"] = settings.seed;
      j["cases"] = settings.cases;
      j["shard"] = opt.shard;
      // Every input file the run read (the benchmark, the vehicle, the guidance and theirs):
      // the merge refuses shards of files that differ or have changed since.
      Json files = Json::array();
      for (const InputFile& f : recorded_input_files())
        files.push_back({{"path", std::filesystem::absolute(f.path).lexically_normal().string()}, {"sha256", f.sha256}});
      j["inputs"] = files;
      try {
        write_json_file(out / "shard.json", j);
      } catch (const std::runtime_error& e) {
        throw LogWriteError(e.what());
      }
    }
    if (!opt.quiet) {
      if (!sharded) std::cout << path_report_md(spec, split, results);
      std::cout << "\npath benchmark written to " << opt.out << " (" << indices.size() << " cases)\n";
    }
  });
}

int run_merge(const PathBenchmarkOptions& opt) {
  if (opt.shard_dirs.empty()) throw CLI::ValidationError("DIR", "expected at least one shard directory");
  std::string file, sha, split_name;
  std::uint64_t seed = 0;
  long cases = -1, count = -1;
  std::vector<long> seen;
  std::vector<std::pair<std::string, Shard>> shards;
  std::vector<std::pair<std::string, std::string>> inputs;  // path, SHA-256: the first shard's
  for (const std::string& dir : opt.shard_dirs) {
    const std::string path = (std::filesystem::path(dir) / "shard.json").string();
    const ConfigNode j = ConfigNode::load_file(path);
    j.allow_keys({"kind", "benchmark", "benchmark_sha256", "split", "seed", "cases", "shard", "inputs"});
    j.get_choice("kind", {"path_benchmark_shard"});
    const std::string f = j.get_string("benchmark"), h = j.get_string("benchmark_sha256");
    const std::string sp = j.get_choice("split", {"train", "test"});
    const auto sd = static_cast<std::uint64_t>(j.get_int("seed", 0, std::numeric_limits<long>::max()));
    const long n = j.get_int("cases", 1, kMaxBenchmarkCases);
    Shard s;
    try {
      s = parse_shard(j.get_string("shard"));
    } catch (const std::invalid_argument& e) {
      j.at("shard").fail(e.what());
    }
    std::vector<std::pair<std::string, std::string>> files;
    const ConfigNode list = j.at("inputs", "a list of input files {path, sha256}");
    if (!list.is_sequence()) list.fail("expected a list of input files {path, sha256}, got " + list.describe());
    for (const ConfigNode& e : list.elements()) {
      e.allow_keys({"path", "sha256"});
      files.emplace_back(e.get_string("path"), e.get_string("sha256"));
      e.finish();
    }
    j.finish();
    if (file.empty()) inputs = files;
    else if (files != inputs)
      throw ConfigError(path, 0, "inputs", "expected the same input files, with the same SHA-256, as " +
                                               opt.shard_dirs.front());
    if (file.empty()) {
      file = f, sha = h, split_name = sp, seed = sd, cases = n, count = s.count;
    } else if (f != file || h != sha || sp != split_name || sd != seed || n != cases || s.count != count) {
      throw ConfigError(path, 0, "benchmark", "expected a shard of the same benchmark file, split, seed, case count "
                                              "and shard count as " + opt.shard_dirs.front());
    }
    if (std::find(seen.begin(), seen.end(), s.number) != seen.end())
      throw ConfigError(path, 0, "shard", "expected each shard once, got shard " + std::to_string(s.number) + " again");
    seen.push_back(s.number);
    shards.emplace_back(dir, s);
  }
  if (static_cast<long>(seen.size()) != count)
    throw CLI::ValidationError("DIR", "expected all " + std::to_string(count) + " shards, got " +
                                          std::to_string(seen.size()));
  if (sha256_file_hex(file) != sha)
    throw ConfigError(opt.shard_dirs.front() + "/shard.json", 0, "benchmark_sha256",
                      "the benchmark file " + file + " as the shards ran it, but it has changed since");
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(inputs[i].first, ec) || sha256_file_hex(inputs[i].first) != inputs[i].second)
      throw ConfigError(opt.shard_dirs.front() + "/shard.json", 0, "inputs[" + std::to_string(i) + "].sha256",
                        "expected the input file " + inputs[i].first + " as the shards ran it, but it has changed since");
  }
  PathBenchmarkSpec spec = read_path_benchmark(ConfigNode::load_file(file));
  const Split split = split_from_string(split_name);
  split_settings(spec, split).seed = seed;
  std::vector<PathCaseResult> results;
  for (const auto& [dir, s] : shards) {
    const std::string path = (std::filesystem::path(dir) / "cases.csv").string();
    std::vector<PathCaseResult> part = read_path_cases(path, spec, split);
    const std::vector<long> expected = shard_cases(cases, s);
    std::vector<long> got;
    for (const PathCaseResult& c : part) got.push_back(c.index);
    if (got != expected) throw ConfigError(path, 0, "case", "expected the cases of shard " + std::to_string(s.number));
    for (PathCaseResult& c : part) results.push_back(std::move(c));
  }
  std::sort(results.begin(), results.end(),
            [](const PathCaseResult& a, const PathCaseResult& b) { return a.index < b.index; });
  const std::filesystem::path out = prepare_output_dir(opt.out);
  RunRecord record = path_record("path-benchmark-merge", file, spec, split, out, 1);
  record.extra()["cases"] = results.size();
  record.extra()["shards"] = shards.size();
  return run_and_record(record, file, [&] {
    write_outputs(spec, split, results, out, true);
    if (!opt.quiet) std::cout << "path benchmark of " << shards.size() << " shards written to " << opt.out << "\n";
  });
}

std::function<int()> setup(CLI::App& app) {
  auto opt = std::make_shared<PathBenchmarkOptions>();
  CLI::App* sub = app.add_subcommand(
      "path-benchmark", "Run the path-following benchmark: every guidance law on every mission of a split");
  sub->add_option("benchmark", opt->file, "Path benchmark file, or the name of a shipped one (e.g. paths_seawing)")
      ->required();
  sub->add_option("--out", opt->out, "Output directory")->required();
  sub->add_option("--split", opt->split, "The split to run: train or test");
  sub->add_option("--shard", opt->shard, "Run only shard I of N (every N-th case) and write DIR/shard.json")
      ->default_str("");
  sub->add_option("--cases", opt->cases, "Run only the split's first N cases (a reduced split)")
      ->check(CLI::PositiveNumber);
  add_threads_option(sub, opt->threads);
  opt->seed_option = add_seed_option(sub, opt->seed, "the split's cases (default: the file's seed of the split)");
  opt->seed_option->default_str("");
  add_quiet_flag(sub, opt->quiet);
  return [opt]() { return run_command(*opt); };
}

std::function<int()> setup_merge(CLI::App& app) {
  auto opt = std::make_shared<PathBenchmarkOptions>();
  CLI::App* sub =
      app.add_subcommand("path-benchmark-merge", "Combine the shard directories of a path benchmark split into its report");
  sub->add_option("dirs", opt->shard_dirs, "Shard directories (each holding shard.json and cases.csv)")->required();
  sub->add_option("--out", opt->out, "Output directory")->required();
  add_quiet_flag(sub, opt->quiet);
  return [opt]() { return run_merge(*opt); };
}

RegisterCommand reg("path-benchmark", setup);
RegisterCommand reg_merge("path-benchmark-merge", setup_merge);

}  // namespace
}  // namespace glidetrack::app
