// SPDX-License-Identifier: BSD-3-Clause
// Trajectory identification of Sec. 5.2: particle swarm optimisation (optimization/pso.h) of
// the chosen vehicle parameters against logged open-loop manoeuvres (trajectory_cost.h), a bounded
// Levenberg-Marquardt polish of the swarm's best point (local_refinement.h), and the
// identifiability analysis of the result (identifiability.h). One particle starts at the
// start vehicle (measured values and fitted coefficients); the others are uniform in the
// ranges. Held-out logs are replayed under the start and the identified vehicle for the
// report only; they never enter the cost.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "glidetrack/identification/identifiability.h"
#include "glidetrack/identification/identification_config.h"
#include "glidetrack/identification/local_refinement.h"
#include "glidetrack/optimization/pso.h"
#include "glidetrack/identification/trajectory_cost.h"

namespace glidetrack {

struct NamedLog {
  std::string name;
  bool holdout = false;
  FlightLog log;
};

struct IdentificationProblem {
  VehicleParams start;
  std::vector<ParameterChoice> parameters;  ///< each with min < max and the start value inside
  std::vector<NamedLog> logs;               ///< at least one that is not a holdout
  CostWeights weights;
  ReplaySettings replay;
  PsoSettings pso;
  RefinementSettings refinement;
  IdentifiabilitySettings identifiability;
};

/// The problem a run file sets (identification_config.h): its start vehicle, parameters, cost
/// weights and the settings of the replay, the swarm, the polish and the identifiability. Its
/// logs are left empty, for the caller to read or simulate.
IdentificationProblem identification_problem(const IdentificationConfig& config);

struct ParameterResult {
  ParameterChoice choice;
  std::string unit;
  double start = 0.0;
  double swarm = 0.0;       ///< the swarm's best value, before the polish
  double identified = 0.0;  ///< after the polish
  ParameterIdentifiability identifiability;  ///< at the identified vehicle, over the fit logs
};

struct LogResult {
  std::string name;
  bool holdout = false;
  long samples = 0;
  double cost_start = 0.0;        ///< J of this log alone under the start vehicle
  double cost_identified = 0.0;   ///< ... under the identified vehicle
  ReplayErrors errors_start;
  ReplayErrors errors_identified;
  std::vector<Vector12> simulated_start;       ///< replay under the start vehicle, one per sample
  std::vector<Vector12> simulated_identified;  ///< replay under the identified vehicle
};

struct IdentificationResult {
  VehicleParams identified;      ///< the swarm's best, polished
  VehicleParams swarm_best;      ///< the swarm's best
  PsoResult pso;
  RefinementResult refinement;
  double cost_start = 0.0;       ///< J over the fit logs at the start vehicle
  double cost_swarm = 0.0;       ///< ... at the swarm's best
  double cost_identified = 0.0;  ///< ... at the identified vehicle
  std::vector<ParameterResult> parameters;
  std::vector<LogResult> logs;   ///< in the order of problem.logs
  IdentifiabilityReport identifiability;
};

/// `base` with the chosen parameters set to x (in the order of `parameters`).
VehicleParams apply_parameters(const VehicleParams& base, const std::vector<ParameterChoice>& parameters,
                               const Eigen::VectorXd& x);

/// The lowest-cost point found with the swarm, its analysis and the per-log replays.
/// progress, if set, is called after every swarm iteration. Throws std::invalid_argument on an
/// inconsistent problem, DataError if a log lacks a column a non-zero weight needs.
IdentificationResult identify(const IdentificationProblem& problem,
                              const std::function<void(const PsoIteration&)>& progress = {});

}  // namespace glidetrack
