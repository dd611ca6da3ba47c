// SPDX-License-Identifier: BSD-3-Clause
// The benchmark's report of a split (docs/benchmark.md, "Output"): each controller ranked
// against the best of the others on the same case, summary.md and cases.csv.
#pragma once

#include <string>
#include <vector>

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

}  // namespace glidetrack
