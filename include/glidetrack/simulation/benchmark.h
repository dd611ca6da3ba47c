// SPDX-License-Identifier: BSD-3-Clause
// The tracking benchmark: closed-loop tracking cases generated from a seed, each a reference
// of one of several families in any heading and sense of turn, an initial offset and heading
// error, a perturbed plant and optionally a water current. Every controller flies every case
// on the true state; the report ranks each controller against the best of the others on the
// same case (docs/benchmark.md).
//
// Case k of a split is drawn from its own random stream Rng::stream(split seed, k), so it is
// the same case whatever the shard, the thread count or the number of cases around it.
// Results and files do not depend on the thread count, and a run split into shards and
// merged gives the same bytes as one run.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "glidetrack/control/controller_config.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/io/json.h"
#include "glidetrack/references/feasibility.h"
#include "glidetrack/simulation/plant.h"
#include "glidetrack/simulation/tracking.h"

namespace glidetrack {

/// The reference families a case draws from (docs/benchmark.md, "The case generator").
enum class ReferenceFamily { kStraight, kYoyo, kSawtooth, kHelix, kWaypoints, kFigureEight, kEllipse };
inline constexpr int kReferenceFamilies = 7;
/// "straight", "yoyo", "sawtooth", "helix", "waypoints", "figure_eight", "ellipse": the keys of
/// the benchmark file's `families` map.
const char* to_string(ReferenceFamily family);

/// Most cases in one split.
inline constexpr long kMaxBenchmarkCases = 10000000;

struct FamilySettings {
  double weight = 1.0;      ///< relative share of the cases, >= 0
  double duration = 600.0;  ///< run length [s], a whole number of control periods
};

struct SplitSettings {
  std::uint64_t seed = 0;
  long cases = 0;
};

/// How each case departs from the reference and the model. Factors are drawn uniformly in
/// [1 - r, 1 + r], one per parameter and case.
struct CaseDraws {
  double offset = 1.0;          ///< horizontal start distance from P_d(0), uniform in [0, offset] [m]
  double depth_offset = 0.3;    ///< start depth minus z_d(0), uniform in [-, +] [m]
  double heading_error = 1.0;   ///< start heading minus the reference's, uniform in [-, +] [rad]
  double hydrodynamics = 0.2;   ///< r for every coefficient of Eq. (4) (C_*, K_q*)
  double masses = 0.05;         ///< r for m1, m2, m3 and m_bar
  double inertias = 0.05;       ///< r for J1, J2, J3
  double m_w = 0.1;             ///< r for m_w
  double r_w3 = 0.1;            ///< r for r_w3
  double current_probability = 0.5;  ///< share of cases with a current, in [0, 1]
  double current_speed = 0.01;       ///< horizontal current speed, uniform in [0, this] [m/s]
};

struct BenchmarkSpec {
  std::string file;  ///< the benchmark file, as given
  std::string name, description;
  VehicleParams vehicle;     ///< the controllers' model, and the plant before perturbation
  SimulationSettings sim;    ///< step, control period and limits; sim.duration is the default duration
  Eigen::Vector3d initial_v_B = Eigen::Vector3d(0.05, 0.0, 0.0);  ///< body velocity at t = 0 [m/s]
  ErrorSettings metric_errors;
  std::vector<ControllerSpec> controllers;
  /// Controllers every other controller is also compared against (ratio to the better of
  /// them); empty for none.
  std::vector<std::string> baselines;
  SplitSettings train, test;
  std::array<FamilySettings, kReferenceFamilies> families;
  CaseDraws draws;
  FeasibilitySettings feasibility;   ///< dt and tolerances; t_end is each case's duration
  double max_flagged_share = 0.1;    ///< a case is feasible if at most this share of it is flagged
  int worst_cases = 3;               ///< worst feasible cases per controller whose paths are drawn
};

/// Reads a benchmark file (config/benchmarks/*.yaml, kind: benchmark). ConfigError naming the
/// file, key path and line for any bad value.
BenchmarkSpec read_benchmark(const ConfigNode& root);

enum class Split { kTrain, kTest };
const char* to_string(Split split);
/// "train" or "test"; std::invalid_argument otherwise.
Split split_from_string(const std::string& name);
const SplitSettings& split_settings(const BenchmarkSpec& spec, Split split);

/// One generated case: everything a run needs.
struct BenchmarkCase {
  long index = 0;
  std::string id;  ///< "<split>-<index, 6 digits>"
  ReferenceFamily family = ReferenceFamily::kStraight;
  std::string description;  ///< the drawn shape, e.g. "helix R 6.2 m, sink 0.021 m/s, left"
  std::shared_ptr<const Reference> reference;
  PlantPerturbation perturbation;
  VehicleParams plant;
  TrackingRunSettings run;  ///< duration of the family, current, start state, metric errors
  double offset = 0.0;         ///< horizontal start offset [m]
  double depth_offset = 0.0;   ///< [m]
  double heading_error = 0.0;  ///< [rad]
  double current_speed = 0.0;  ///< [m/s]
};

/// Case `index` of a split; the same for given spec, split and index, whatever else runs.
BenchmarkCase generate_case(const BenchmarkSpec& spec, Split split, long index);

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
  double tail_at_limit = 0.0;    ///< share of steps with delta at a range limit
  double tail_travel = 0.0;      ///< sum |d delta| per minute [rad/min]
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

/// Which cases of a split a shard runs: index k with k % count == number - 1.
struct Shard {
  long number = 1;  ///< 1-based
  long count = 1;
};
/// Reads "I/N" with 1 <= I <= N; std::invalid_argument otherwise.
Shard parse_shard(const std::string& text);
std::vector<long> shard_cases(long cases, const Shard& shard);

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

/// The partial results of a shard (shard.json): the benchmark file and its hash, the split and
/// the seed its cases were drawn from, the shard and every case result, numbers exact.
Json shard_json(const BenchmarkSpec& spec, const std::string& file_sha256, Split split, const Shard& shard,
                const std::vector<CaseResult>& results);

/// One shard.json read back.
struct ShardFile {
  std::string path;
  std::string benchmark_file, benchmark_sha256;
  Split split = Split::kTrain;
  std::uint64_t seed = 0;  ///< the split's seed the cases were drawn from
  Shard shard;
  long cases = 0;
  std::vector<std::string> controllers;
  std::vector<CaseResult> results;
};
/// Reads a shard.json written by shard_json(); ConfigError naming the file and key otherwise.
ShardFile read_shard_json(const std::string& path);

/// Combines the shards of one split into the results of every case, in case order. Throws
/// ConfigError naming a shard file if the shards come from different benchmark files,
/// splits, seeds, controllers or shard counts, if a shard appears twice or one is missing.
std::vector<CaseResult> merge_shards(const std::vector<ShardFile>& shards);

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
