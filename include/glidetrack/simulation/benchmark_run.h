// SPDX-License-Identifier: BSD-3-Clause
// Running the benchmark: each case is labelled feasible or not by the steady-glide check, then
// flown by every controller on the true state; cases run in parallel, and the results do not
// depend on the thread count.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "glidetrack/control/controller_config.h"
#include "glidetrack/simulation/benchmark_case.h"
#include "glidetrack/simulation/benchmark_spec.h"

namespace glidetrack {

/// The feasibility label of a case: the steady-glide check (references/feasibility.h) of its
/// reference with its plant over its duration.
struct FeasibilityLabel {
  bool feasible = false;      ///< flagged_share <= spec.max_flagged_share
  double flagged_share = 0.0; ///< share of the checked time with any issue, in [0, 1]
  std::string issue;          ///< the issue covering the most time ("none" if none)
};
FeasibilityLabel label_case(const BenchmarkSpec& spec, const BenchmarkCase& c);

/// How one controller did on one case.
struct ControllerOutcome {
  double e_rho = 0.0, e_z = 0.0, final_e_rho = 0.0, max_e_rho = 0.0;  ///< RMS and end values [m]
  bool completed = false;        ///< false: the state or command turned non-finite
  long euler_limit_samples = 0;  ///< control steps at the Euler-angle limit
  /// The turning actuator's (the tail, or the rolling mass of a vehicle without one) share of
  /// steps at a range limit, and its sum |d delta| (|d gamma|) per minute [rad/min].
  double tail_at_limit = 0.0;
  double tail_travel = 0.0;
  double rp1_travel = 0.0;       ///< sum |d rp1| per minute [m/min]
  double m0_travel = 0.0;        ///< sum |d m0| per minute [kg/min]
};

struct CaseResult {
  long index = 0;
  std::string id;
  ReferenceFamily family = ReferenceFamily::kStraight;
  std::string description;
  FeasibilityLabel label;
  double offset = 0.0, depth_offset = 0.0, heading_error = 0.0, current_speed = 0.0;
  std::vector<ControllerOutcome> outcomes;  ///< one per controller, in spec order
};

/// Flies one case with one controller (which need not be one of the spec's). With log_dir not
/// empty, writes log_dir/<controller>/log.csv (tracking_log_columns()).
ControllerOutcome fly_case(const BenchmarkSpec& spec, const BenchmarkCase& c, const ControllerSpec& controller,
                           const std::string& log_dir = "");

/// Runs one case with every controller. With log_dir not empty, writes
/// log_dir/<controller>/log.csv (tracking_log_columns()).
CaseResult run_case(const BenchmarkSpec& spec, const BenchmarkCase& c, const std::string& log_dir = "");

/// Runs the cases `indices` of a split on `threads` threads; results in the order of indices.
/// `on_case_done`, if given, is called after each case from the thread that ran it.
std::vector<CaseResult> run_benchmark(const BenchmarkSpec& spec, Split split, const std::vector<long>& indices,
                                      int threads, const std::function<void()>& on_case_done = {});

}  // namespace glidetrack
