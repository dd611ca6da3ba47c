// SPDX-License-Identifier: BSD-3-Clause
// Identification run files (config/identification/*.yaml; every key in docs/identification.md).
//
//   vehicle: start_vehicle.yaml        # measured values + fitted coefficients: the start particle
//   truth_vehicle: miniglider.yaml     # optional: for synthetic studies, adds truth columns to the report
//   parameters:                        # any named field (model/vehicle_parameters.h) and its range
//     K_q2: {min: -30.0, max: -5.0}
//   logs:
//     - {name: glide, file: logs/glide.csv}                 # a log.csv, relative to this file
//     - {name: spiral, file: logs/spiral.csv, holdout: true} # replayed for the report, not fitted
//     - name: synthetic_glide                               # or simulated from a scenario file
//       synthetic: {scenario: glide.yaml, seed: 1,     # noise 0 on every channel: noise-free
//                   noise: {position: 0.05, orientation: 0.0174533, angular_rate: 0.01}}
//   cost:       {weights: {position: 400, orientation: 3282.8, angular_velocity: 10000}}
//   replay:     {max_step: 0.1, input_hold: midpoint, initial_state: measured,
//                initial_window: 5.0, initial_fit_degree: 1, estimate_initial_pose: true}
//   pso:        {particles: 100, max_iterations: 100, stagnation_iterations: 30,
//                stagnation_tolerance: 1e-6, seed: 1, threads: 0,
//                inertia: 0.72984, cognitive: 1.49618, social: 1.49618}
//   refinement: {max_iterations: 20, relative_tolerance: 1e-9}   # 0 iterations: swarm only
//   identifiability: {well_determined_rel_se: 0.02, sensitivity_change: 0.1,
//                     residual_variance: 1.0}   # optional; absent: estimated from the residuals
//
// cost, replay, pso, refinement and identifiability and each of their keys are optional; the defaults are
// those of the structs (CostWeights, ReplaySettings, PsoSettings, RefinementSettings,
// IdentifiabilitySettings).
// Errors are ConfigError naming file, line and key, e.g. a range whose min is not below its max,
// a start value outside its range, an unknown parameter name, or a duplicate log name.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "glidetrack/identification/identifiability.h"
#include "glidetrack/identification/local_refinement.h"
#include "glidetrack/optimization/pso.h"
#include "glidetrack/identification/synthetic_log.h"
#include "glidetrack/identification/trajectory_cost.h"
#include "glidetrack/io/scenario_file.h"

namespace glidetrack {

/// Where a log comes from.
struct LogSource {
  std::string name;       ///< unique, [A-Za-z0-9_-]+ (used in output file names)
  bool holdout = false;   ///< replayed and reported, but not part of the cost
  std::string file;       ///< resolved path of a log.csv; empty for a synthetic log
  std::optional<Scenario> scenario;  ///< set for a synthetic log
  SyntheticLogOptions synthetic;     ///< noise and seed of a synthetic log
};

struct IdentificationConfig {
  std::string file;          ///< the run file, as given
  std::string vehicle_file;  ///< resolved
  VehicleParams start;
  std::string truth_vehicle_file;  ///< resolved; empty when not given
  std::optional<VehicleParams> truth;
  std::vector<ParameterChoice> parameters;
  std::vector<LogSource> logs;
  CostWeights weights;
  ReplaySettings replay;
  PsoSettings pso;
  RefinementSettings refinement;
  IdentifiabilitySettings identifiability;
};

/// Reads and checks a run file and every vehicle and scenario file it names.
IdentificationConfig load_identification_config(const std::string& path);

/// The columns the run's logs must hold: position and body rates where their cost weight is
/// non-zero, and the steering inputs of the start vehicle (delta for a tail, gamma for a
/// rolling mass).
LogRequirements log_requirements(const IdentificationConfig& config);

}  // namespace glidetrack
