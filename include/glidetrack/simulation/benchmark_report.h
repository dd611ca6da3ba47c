// SPDX-License-Identifier: BSD-3-Clause
// The benchmark's report of a split (docs/benchmark.md, "Output"): each controller ranked
// against the best of the others on the same case, summary.md, cases.csv and the logs of the
// worst cases.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "glidetrack/io/csv_log.h"
#include "glidetrack/simulation/benchmark_run.h"
#include "glidetrack/simulation/benchmark_spec.h"

namespace glidetrack {

/// The q-quantile by nearest rank over the values, NaN left out (NaN if none is left): the
/// quantiles of every benchmark and tuning report.
double nearest_rank_quantile(std::vector<double> values, double q);

/// Ratio of each controller's RMS e_rho to the best of the others on the same case; a run that
/// did not complete counts as infinitely bad. NaN if every other run failed or there is none.
/// `among` restricts "the others" to those controller indices (empty: all).
std::vector<double> ratios_to_best_other(const CaseResult& r, const std::vector<int>& among = {});

/// Cases whose paths the report draws: for each controller, the spec.worst_cases feasible
/// cases with its largest ratio to the best other; indices in case order, each once.
std::vector<long> worst_cases(const BenchmarkSpec& spec, const std::vector<CaseResult>& results);

/// summary.md of a split: per controller the distribution of RMS e_rho, the ratio to the best
/// other controller (median, 90th percentile, worst), the win rate, failures and actuator use,
/// over the feasible cases and, separately, the infeasible ones.
std::string benchmark_summary(const BenchmarkSpec& spec, Split split, const std::vector<CaseResult>& results);

/// cases.csv: one row per case and controller.
std::string benchmark_cases_csv(const BenchmarkSpec& spec, Split split, const std::vector<CaseResult>& results);

/// The most logs the report of a split of `cases` cases writes: up to spec.worst_cases cases per
/// controller, each logged with every controller, each log of one row per control step of the
/// longest family drawn (tracking_log_columns()).
LogSet worst_case_logs(const BenchmarkSpec& spec, long cases);

/// Writes the report of a whole split to `out`: summary.md, cases.csv and the logs of the cases
/// `worst` (worst_cases()) under out/worst/<case id>/<controller>/log.csv, replacing any there.
/// The worst cases are run again on `threads` threads, for their paths: a case is the same run
/// wherever and whenever it is generated, so an unsharded run and merged shards give the same
/// bytes. `on_log_done`, if given, is called after each worst case, from the thread that ran it.
/// Returns the summary.
std::string write_benchmark_report(const BenchmarkSpec& spec, Split split, const std::vector<CaseResult>& results,
                                   const std::vector<long>& worst, const std::filesystem::path& out, int threads,
                                   const std::function<void()>& on_log_done = {});

}  // namespace glidetrack
