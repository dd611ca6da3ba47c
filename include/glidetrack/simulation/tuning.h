// SPDX-License-Identifier: BSD-3-Clause
// Gain tuning on the tracking benchmark's train split (docs/benchmark.md, "Tuning a
// controller"): particle swarm optimisation (optimization/pso.h) of chosen parameters of one
// controller preset, each within a box, minimising a weighted sum of the median and the 90th
// percentile of its RMS e_rho ratio to the benchmark's baselines and of the share of cases it
// loses, over the feasible cases among the first N of the train split. The test split is never
// flown, so a report of the test split stays an honest one of cases the gains have not seen.
//
// The baselines fly each case once; a candidate flies every case, on one thread per particle.
// The result depends on the tuning file only, never on the thread count.
#pragma once

#include <string>
#include <vector>

#include "glidetrack/optimization/pso.h"
#include "glidetrack/simulation/benchmark.h"

namespace glidetrack {

/// One tuned parameter: a key path inside the preset (e.g. "glide_path.k_t") and its box.
struct TunedParameter {
  std::string path;
  double lower = 0.0, upper = 0.0;
};

/// Weights of the tuning objective.
struct TuningObjective {
  double median = 1.0;  ///< weight of the median ratio
  double p90 = 1.0;     ///< weight of the 90th-percentile ratio
  double losses = 1.0;  ///< weight of the share of cases with a ratio >= 1
};

struct TuningSpec {
  std::string file;
  std::string name, description;
  BenchmarkSpec benchmark;  ///< its baselines are the controllers the candidate is ranked against
  long cases = 0;           ///< the first this many cases of the train split; the feasible ones count
  ControllerSpec preset;    ///< the starting point; the tuned parameters replace its values
  std::vector<TunedParameter> parameters;
  TuningObjective objective;
  PsoSettings pso;
};

/// The tunable parameter names of a preset: the key path of every real-valued setting its
/// type's ParamSchema declares, in reading order, but those of a block the preset does not read
/// (sideslip.* unless yaw: sideslip, turn_rate.* unless yaw: turn_rate). For backstepping "c",
/// "gains.k_z", ..., "integral.*", "glide_path.*" (the sink-rate governor included),
/// "current_observer.*", "regularisation.*"; for pid "yaw.kp", ..., "depth.kd", "regularisation.*".
std::vector<std::string> tunable_parameters(const ControllerSpec& spec);
/// The value a path names; std::invalid_argument if the preset's type has no such parameter.
double& tunable_parameter(ControllerSpec& spec, const std::string& path);

/// Reads a tuning file (config/tuning/*.yaml, kind: tuning). ConfigError naming the file, key
/// path and line for any bad value, a parameter the preset's type does not have, a box that
/// does not hold the preset's own value, or a split other than train.
TuningSpec read_tuning(const ConfigNode& root);

/// The preset with the parameters set to `values` (in the order of spec.parameters), checked
/// as a preset file's would be; std::invalid_argument for values the law refuses.
ControllerSpec tuned_preset(const TuningSpec& spec, const Eigen::VectorXd& values);

/// How a controller ranks on the tuning cases.
struct TuningScore {
  double cost = 0.0;
  double median = 0.0, p90 = 0.0, worst = 0.0;  ///< of the ratio to the best baseline
  double wins = 0.0;                            ///< share of cases with a ratio < 1
  long cases = 0;                               ///< feasible cases with a finite baseline
  long failed = 0;                              ///< runs that did not complete
};

struct TuningResult {
  Eigen::VectorXd start, best;  ///< parameter values of the preset and of the best candidate
  TuningScore start_score, best_score;
  PsoResult pso;
  long feasible_cases = 0;  ///< of the first spec.cases of the train split
};

/// Runs the tuning on `threads` threads. `progress`, if set, is called after every iteration.
TuningResult tune_controller(const TuningSpec& spec, int threads,
                             const std::function<void(const PsoIteration&)>& progress = {});

/// summary.md of a tuning: the cases, the objective, every parameter's box, start and best
/// value, and the score of the preset and of the best candidate on the tuning cases.
std::string tuning_summary(const TuningSpec& spec, const TuningResult& result);
/// tuned.yaml: the best values as a map from parameter path to value, exact.
std::string tuning_values_yaml(const TuningSpec& spec, const TuningResult& result);
/// history.csv: the swarm's convergence, one row per iteration.
std::string tuning_history_csv(const TuningResult& result);

}  // namespace glidetrack
