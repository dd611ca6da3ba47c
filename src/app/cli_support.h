// SPDX-License-Identifier: BSD-3-Clause
// What every sub-command shares beyond the registry: strict option validators, output
// directories checked before a run starts, the log-size budget (--max-log-size), and the stop
// request from SIGINT/SIGTERM (docs/reliability.md).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "glidetrack/io/config_reader.h"
#include "glidetrack/simulation/benchmark_shards.h"
#include "glidetrack/simulation/benchmark_spec.h"

namespace glidetrack::app {

/// Default of --max-log-size: the most bytes of CSV logs one command may write.
inline constexpr std::uint64_t kDefaultMaxLogBytes = std::uint64_t{4} << 30;  // 4 GiB

/// Exit code of a run ended by a signal: 128 + the signal number (130 SIGINT, 143 SIGTERM).
inline int exit_code_for_signal(int sig) { return 128 + sig; }

/// SIGINT and SIGTERM store their number in g_interrupt_signal (util/interrupt.h) and cut
/// blocking waits short; SIGPIPE and SIGXFSZ are ignored, so a closed socket or a file-size
/// limit shows as a write error instead of killing the process.
void install_interrupt_handlers();

/// Option validators that read the whole text as a decimal number (no hex, no trailing text)
/// and reject NaN and infinities, naming the option: "--duration: expected a finite number > 0, got 'nan'".
CLI::Validator finite_number();
CLI::Validator finite_positive();
CLI::Validator finite_non_negative();
/// A finite number with |x| < bound.
CLI::Validator finite_below(double bound, const std::string& what);
/// A finite number in (lo, hi].
CLI::Validator number_in(double lo, double hi, const std::string& what);

/// Makes every integer option of `app` and its sub-commands (CLI11 type INT or UINT) take
/// decimal digits only: no 0x or 0b prefix, no leading 0 (CLI11 reads 010 as octal 8), no
/// sign on an unsigned option (-1 would wrap), and a value that fits its 64 bits (2^64 would
/// saturate). Anything else is refused at the option (exit 2).
void require_decimal_integers(CLI::App& app);

/// Creates the output directory `dir` (and its parents) before a run. CLI::ValidationError
/// (exit 2) naming the option if it is empty, a file, cannot be created or is not writable.
/// The benchmark commands' options: --split ("train" or "test") and --shard ("I/N"; empty for
/// the whole split). CLI::ValidationError at the option otherwise (exit 2).
Split split_option(const std::string& text);
Shard shard_option(const std::string& text);
/// Sets `settings`' seed from --seed (the other split's seed refused at --seed).
void seed_option(SplitSettings& settings, const SplitSettings& other, Split split, std::uint64_t seed);

std::filesystem::path prepare_output_dir(const std::string& dir, const std::string& option = "--out");

/// Checks that `path` can be created as a file: not empty, not a directory, its directory
/// exists (or is created) and is writable. CLI::ValidationError naming the option otherwise.
void check_output_file(const std::string& path, const std::string& option);

/// Adds --max-log-size BYTES (suffixes K, M, G, T: powers of 1024) to a command.
void add_max_log_size_option(CLI::App* cmd, std::uint64_t& bytes);

/// Refuses, before it starts, a run whose logs may not fit in `limit` bytes (--max-log-size):
/// `rows` rows in all, of `columns` values each, take up to CsvLog::max_bytes(rows, columns)
/// (io/csv_log.h). If they do not fit, ConfigError at the key that `at` returns (called only
/// then, so a command may load its file again to name the key): "expected a run whose logs fit
/// in --max-log-size = 4.0 GiB, got <the key's value>: <what>, up to 4.4 GiB (raise ...)", where
/// `what` describes the logs, e.g. "6000001 rows of 21 columns".
void require_log_fits(double rows, std::size_t columns, std::uint64_t limit, const std::function<ConfigNode()>& at,
                      const std::string& what);
/// As above, for a run that an option makes long: CLI::ValidationError naming `option`, with
/// `got` for what the option gave ("1e+09 s").
void require_log_fits(double rows, std::size_t columns, std::uint64_t limit, const std::string& option,
                      const std::string& got, const std::string& what);

}  // namespace glidetrack::app
