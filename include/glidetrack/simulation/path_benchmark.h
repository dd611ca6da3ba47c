// SPDX-License-Identifier: BSD-3-Clause
// The path-following benchmark (docs/guidance.md, "The path-following benchmark"): generated
// missions in currents, flown by every guidance law on a perturbed plant, ranked against a
// baseline law (ALOS). It shares the tracking benchmark's splits (seeds, train and test), its
// shards (parse_shard, shard_cases) and its plant draws (CaseDraws, draw_perturbation).
//
// A case, drawn from its own stream Rng::stream(split seed, case index):
//   - a mission of `legs` legs, each leg_length L long, turning by `turn` to either side from a
//     random first heading; a yo-yo between depth_min and depth_min + a drawn band height at a
//     drawn glide angle and speed; switch radius and progress window from the spec;
//   - a current of speed in [0, current_share U] (U the glide's horizontal speed) from a random
//     direction, with probability sheared_probability varying linearly with depth down to the
//     band's bottom, where it is a second draw of the same kind;
//   - a start offset from the first waypoint (up to `offset` L) and a heading error;
//   - the plant perturbed as the tracking benchmark's (draws.hydrodynamics etc.).
// Each law's case outcome is its MissionMetrics; the report compares each law with the
// baseline case by case (the ratio of RMS cross-track errors, the waypoints reached, the pump
// travel), overall and per current band: weak (|c| < U/6), moderate (< U/3), strong.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "glidetrack/guidance/path_follower.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/loop/simulation_settings.h"
#include "glidetrack/model/vehicle_params.h"
#include "glidetrack/simulation/benchmark_spec.h"
#include "glidetrack/simulation/mission_run.h"

namespace glidetrack {

/// The missions a case draws from. Distances in units of `length` [m], angles [rad].
struct MissionDraws {
  double length = 1.0;                       ///< L [m]
  int legs_min = 2, legs_max = 4;            ///< legs per mission
  double leg_min = 30.0, leg_max = 80.0;     ///< leg length [L]
  double turn_min = 0.5, turn_max = 2.6;     ///< turn at each waypoint [rad], either side
  double speed_min = 0.04, speed_max = 0.06; ///< water-relative speed of the glides [m/s]
  double glide_min = 0.65, glide_max = 0.85; ///< glide angle magnitude [rad]
  double depth_min = 0.2;                    ///< top of the band [m]
  double band_min = 1.0, band_max = 2.0;     ///< band height [m]
  double switch_radius = 0.5;                ///< [L]
  double progress_window = 600.0;            ///< [s]; 0: none
  double time_factor = 3.0;                  ///< time limit: this times the path length over U
  double offset = 3.0;                       ///< start up to this far from the first waypoint [L]
  double heading_error = 1.0;                ///< start heading off the first leg, up to [rad]
  double current_share = 0.5;                ///< current speed up to this share of U
  double sheared_probability = 0.5;          ///< share of cases whose current varies with depth
};

struct PathBenchmarkSpec {
  std::string file, name, description;
  VehicleParams vehicle;   ///< the laws' model, and the plant before perturbation
  SimulationSettings sim;  ///< step, control period and limits
  double initial_speed = 0.0;  ///< body-x speed at the start [m/s]
  std::vector<PathFollowerConfig> laws;
  std::string baseline = "alos";  ///< the law every other law is compared with
  SplitSettings train, test;
  MissionDraws missions;
  CaseDraws plant;  ///< the spreads of the plant's parameters (only those fields are used)
};

/// The seed and case count of `split`: spec.train or spec.test.
inline const SplitSettings& split_settings(const PathBenchmarkSpec& spec, Split split) {
  return split == Split::kTrain ? spec.train : spec.test;
}
inline SplitSettings& split_settings(PathBenchmarkSpec& spec, Split split) {
  return split == Split::kTrain ? spec.train : spec.test;
}

/// Reads a path benchmark file (config/benchmarks/paths_*.yaml, kind: path_benchmark,
/// docs/guidance.md); ConfigError naming the file, key path and line for any bad value.
PathBenchmarkSpec read_path_benchmark(const ConfigNode& root);

/// The current bands of the report.
enum class CurrentBand { kWeak, kModerate, kStrong };
inline constexpr int kCurrentBands = 3;
const char* to_string(CurrentBand band);  ///< "weak", "moderate", "strong"

/// One generated case: everything a run needs.
struct PathCase {
  long index = 0;
  std::string id;           ///< "<split>-<index, 6 digits>"
  std::string description;  ///< e.g. "3 legs 52-71 L, yo-yo 0.2-1.6 m at 41 deg, 0.048 m/s"
  Mission mission;
  CurrentModel current;
  double current_speed = 0.0;  ///< at the surface [m/s]
  double current_share = 0.0;  ///< the largest of surface and bottom speed over U
  CurrentBand band = CurrentBand::kWeak;
  VehicleParams plant;
  Vector12 x0 = Vector12::Zero();
};

/// Case `index` of a split; the same for given spec, split and index, whatever else runs.
PathCase generate_path_case(const PathBenchmarkSpec& spec, Split split, long index);

struct PathCaseResult {
  long index = 0;
  std::string id, description;
  CurrentBand band = CurrentBand::kWeak;
  double current_share = 0.0;
  bool feasible_a_priori = true;
  std::vector<MissionRunResult> runs;  ///< one per law, in spec order
};

/// Flies one case with every law.
PathCaseResult run_path_case(const PathBenchmarkSpec& spec, const PathCase& c);

/// Runs the cases `indices` of a split on `threads` threads; results in the order of indices
/// and independent of the thread count.
std::vector<PathCaseResult> run_path_benchmark(const PathBenchmarkSpec& spec, Split split,
                                               const std::vector<long>& indices, int threads,
                                               const std::function<void()>& on_case_done = {});

/// How one law compares with the baseline over a set of cases (those feasible a priori).
struct PathLawSummary {
  std::string law;
  long cases = 0;
  double median_rms_cross = 0.0;   ///< [m]
  double median_ratio = 0.0;       ///< of the per-case ratio rms_cross / baseline's
  double p90_ratio = 0.0;
  double better_share = 0.0;       ///< share of cases with a lower RMS cross-track than the baseline
  long reached = 0, baseline_reached = 0;  ///< waypoints reached, summed
  /// Pump travel summed over the cases both this law and the baseline completed [kg].
  double pump = 0.0, baseline_pump = 0.0;
  /// Turning-actuator travel (tail or rolling mass) over the same cases [rad].
  double turn = 0.0, baseline_turn = 0.0;
  long both_completed = 0;
  long non_finite = 0, euler_limit = 0, infeasible_flown = 0, completed = 0;
};

/// Per law, over all feasible cases (band < 0) or over one band.
std::vector<PathLawSummary> summarise(const PathBenchmarkSpec& spec, const std::vector<PathCaseResult>& results,
                                      int band = -1);

/// cases.csv: one row per case and law, every metric, the law, band and end also as numeric
/// codes (law_index, band_code, reason_code), so that read_path_cases() reads it back exactly.
std::string path_cases_csv(const PathBenchmarkSpec& spec, const std::vector<PathCaseResult>& results);
/// The results of a cases.csv written by path_cases_csv() for `spec` and `split` (a shard's, or
/// a whole split's), in case order. CsvError or ConfigError naming the file, row and column for
/// a bad value, a law index out of range or a case with the wrong number of laws.
std::vector<PathCaseResult> read_path_cases(const std::string& path, const PathBenchmarkSpec& spec, Split split);
/// report.md: the summaries overall and per band.
std::string path_report_md(const PathBenchmarkSpec& spec, Split split, const std::vector<PathCaseResult>& results);

}  // namespace glidetrack
