// SPDX-License-Identifier: BSD-3-Clause
// A benchmark split in shards: which cases a shard runs, its partial results (shard.json) and
// the merge of every shard of a split back into the results of one run, byte for byte
// (docs/benchmark.md, "Beyond one machine: shards").
#pragma once

#include <cstddef>

#include <cstdint>
#include <string>
#include <vector>

#include "glidetrack/io/input_files.h"
#include "glidetrack/io/json.h"
#include "glidetrack/simulation/benchmark_run.h"
#include "glidetrack/simulation/benchmark_spec.h"

namespace glidetrack {

/// Largest shard.json read [bytes] (docs/reliability.md, "Limits"): a case takes under 1 KiB,
/// so this holds a million cases, and the merge never reads an unbounded file.
inline constexpr std::size_t kMaxShardFileBytes = std::size_t{1} << 30;

/// Which cases of a split a shard runs: index k with k % count == number - 1.
struct Shard {
  long number = 1;  ///< 1-based
  long count = 1;
};
/// Reads "I/N" with 1 <= I <= N <= kMaxBenchmarkCases (what the merge accepts);
/// std::invalid_argument otherwise.
Shard parse_shard(const std::string& text);
std::vector<long> shard_cases(long cases, const Shard& shard);

/// The partial results of a shard (shard.json): the benchmark file and its hash, every input
/// file the run read with its hash (the benchmark, the vehicle, the presets and every file they
/// pull in: io/input_files.h), the split and the seed its cases were drawn from, the shard and
/// every case result, numbers exact.
Json shard_json(const BenchmarkSpec& spec, const std::string& file_sha256, Split split, const Shard& shard,
                const std::vector<CaseResult>& results, const std::vector<InputFile>& inputs = {});

/// One shard.json read back.
struct ShardFile {
  std::string path;
  std::string benchmark_file, benchmark_sha256;
  Split split = Split::kTrain;
  std::uint64_t seed = 0;  ///< the split's seed the cases were drawn from
  Shard shard;
  long cases = 0;
  std::vector<std::string> controllers;
  std::vector<InputFile> inputs;  ///< path (absolute) and SHA-256 of every input file
  std::vector<CaseResult> results;
};
/// Reads a shard.json written by shard_json(); ConfigError naming the file and key otherwise.
/// Every number is validated: an index in [0, cases) with the id the split gives it
/// ("test-000049"), RMS and end errors, travels and shares >= 0 (null, for a run that stopped
/// early, only where it did not complete), shares <= 1, a heading error in [-pi, pi].
ShardFile read_shard_json(const std::string& path);

/// Combines the shards of one split into the results of every case, in case order. Throws
/// ConfigError naming a shard file if the shards come from different benchmark files,
/// splits, seeds, controllers, input files or shard counts, if a shard appears twice or one is
/// missing.
std::vector<CaseResult> merge_shards(const std::vector<ShardFile>& shards);

}  // namespace glidetrack
