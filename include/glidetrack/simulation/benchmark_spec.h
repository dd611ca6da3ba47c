// SPDX-License-Identifier: BSD-3-Clause
// The benchmark file (config/benchmarks/*.yaml, kind: benchmark; docs/benchmark.md): the
// controllers and their model, the two splits and their seeds, the reference families and
// how each case departs from the reference and the model.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "glidetrack/control/controller_config.h"
#include "glidetrack/control/tracking_errors.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/model/vehicle_params.h"
#include "glidetrack/references/feasibility.h"
#include "glidetrack/loop/simulation_settings.h"
#include "glidetrack/util/constants.h"

namespace glidetrack {

/// The reference families a case draws from (docs/benchmark.md, "The case generator").
enum class ReferenceFamily { kStraight, kYoyo, kSawtooth, kHelix, kWaypoints, kFigureEight, kEllipse, kDive };
inline constexpr int kReferenceFamilies = 8;
/// "straight", "yoyo", "sawtooth", "helix", "waypoints", "figure_eight", "ellipse", "dive": the
/// keys of the benchmark file's `families` map.
const char* to_string(ReferenceFamily family);

/// Most cases in one split.
inline constexpr long kMaxBenchmarkCases = 10000000;

struct FamilySettings {
  double weight = 1.0;      ///< relative share of the cases, >= 0
  double duration = 600.0;  ///< run length [s], a whole number of control periods
};

/// The size of the drawn references (the benchmark file's `references`; docs/benchmark.md). The
/// defaults are the Miniglider's; an ocean glider scales the same shapes up.
struct ReferenceScale {
  double length = 1.0;  ///< factor on every distance and depth of the shapes, > 0
  double speed = 1.0;   ///< factor on every speed, > 0; periods scale by length / speed
  /// Glide angles of the flyable shapes [rad], magnitudes: descending and climbing.
  double descent_min = 36.0 * kRadPerDeg, descent_max = 55.0 * kRadPerDeg;
  double climb_min = 41.0 * kRadPerDeg, climb_max = 55.0 * kRadPerDeg;
  /// Depth change of each leg of a dive [m] (family dive), drawn uniformly.
  double dive_min = 50.0, dive_max = 200.0;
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
  double masses = 0.05;         ///< r for m1, m2, m3 and m_bar; a rigid body's added masses
  double inertias = 0.05;       ///< r for J1, J2, J3; a rigid body's hull_J1..3
  double m_w = 0.1;             ///< r for m_w (lumped vehicles only)
  double r_w3 = 0.1;            ///< r for r_w3; a rigid body's hull_com_z, its bottom-heaviness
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
  ReferenceScale scale;
  CaseDraws draws;
  FeasibilitySettings feasibility;   ///< dt and tolerances; t_end is each case's duration
  double max_flagged_share = 0.1;    ///< a case is feasible if at most this share of it is flagged
  int worst_cases = 3;               ///< worst feasible cases per controller whose paths are drawn
};

/// The `splits` map {train: {seed, cases}, test: {seed, cases}} of a benchmark file, seeds
/// distinct; ConfigError at the offending key.
void read_splits(const ConfigNode& splits, SplitSettings& train, SplitSettings& test);
/// A `perturbation` map {hydrodynamics, masses, inertias, m_w, r_w3} of spreads in [0, 0.9]
/// into `draws` (m_w 0 for a rigid body).
void read_plant_spreads(const ConfigNode& perturbation, CaseDraws& draws, const VehicleParams& vehicle);
/// A pair [min, max] of glide-angle magnitudes in degrees at `key` of `node`, read into radians.
void read_angle_range(const ConfigNode& node, const std::string& key, double& lo, double& hi);

/// Reads a benchmark file (config/benchmarks/*.yaml, kind: benchmark). ConfigError naming the
/// file, key path and line for any bad value.
BenchmarkSpec read_benchmark(const ConfigNode& root);

enum class Split { kTrain, kTest };
const char* to_string(Split split);
/// "train" or "test"; std::invalid_argument otherwise.
Split split_from_string(const std::string& name);
/// The seed and case count of `split`: spec.train or spec.test.
const SplitSettings& split_settings(const BenchmarkSpec& spec, Split split);
SplitSettings& split_settings(BenchmarkSpec& spec, Split split);
/// Draws the cases of `split` from `seed` instead of the file's. std::invalid_argument if it is
/// the other split's seed: the splits would then share every case.
void set_split_seed(BenchmarkSpec& spec, Split split, std::uint64_t seed);
/// The same for any benchmark's pair of splits: `settings` of split `split`, `other` the other's.
void set_split_seed(SplitSettings& settings, const SplitSettings& other, Split split, std::uint64_t seed);

}  // namespace glidetrack
