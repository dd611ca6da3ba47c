// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/identification/identification.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "glidetrack/identification/flight_log.h"
#include "glidetrack/identification/parameter_choice.h"
#include "glidetrack/util/format.h"

namespace glidetrack {

VehicleParams apply_parameters(const VehicleParams& base, const std::vector<ParameterChoice>& parameters,
                               const Eigen::VectorXd& x) {
  VehicleParams p = base;
  for (std::size_t j = 0; j < parameters.size(); ++j)
    vehicle_parameter(p, parameters[j].index) = x[static_cast<Eigen::Index>(j)];
  return p;
}

IdentificationProblem identification_problem(const IdentificationConfig& config) {
  IdentificationProblem problem;
  problem.start = config.start;
  problem.parameters = config.parameters;
  problem.weights = config.weights;
  problem.replay = config.replay;
  problem.pso = config.pso;
  problem.refinement = config.refinement;
  problem.identifiability = config.identifiability;
  return problem;
}

IdentificationResult identify(const IdentificationProblem& problem,
                              const std::function<void(const PsoIteration&)>& progress) {
  const std::size_t n = problem.parameters.size();
  if (n == 0) throw std::invalid_argument("identify: no parameters chosen");
  Eigen::VectorXd lower(static_cast<Eigen::Index>(n)), upper(static_cast<Eigen::Index>(n)),
      start(static_cast<Eigen::Index>(n));
  std::vector<int> indices;
  for (std::size_t j = 0; j < n; ++j) {
    const ParameterChoice& c = problem.parameters[j];
    const Eigen::Index e = static_cast<Eigen::Index>(j);
    lower[e] = c.min;
    upper[e] = c.max;
    start[e] = vehicle_parameter(problem.start, c.index);
    indices.push_back(c.index);
    if (!(c.min < c.max)) throw std::invalid_argument("identify: " + c.name + ": min must be below max");
    if (!(start[e] >= c.min && start[e] <= c.max))
      throw std::invalid_argument("identify: " + c.name + ": start value outside its range");
  }
  std::vector<FlightLog> fit_logs;
  for (const NamedLog& l : problem.logs)
    if (!l.holdout) fit_logs.push_back(l.log);
  if (fit_logs.empty()) throw std::invalid_argument("identify: every log is a holdout; nothing to fit");
  const TrajectoryCost cost(fit_logs, problem.weights, problem.replay);

  const PsoCost pso_cost = [&](const Eigen::VectorXd& x) {
    try {
      return cost(apply_parameters(problem.start, problem.parameters, x));
    } catch (const std::invalid_argument&) {  // a non-physical vehicle
      return std::numeric_limits<double>::infinity();
    }
  };
  IdentificationResult r;
  r.pso = minimize_pso(pso_cost, lower, upper, {start}, problem.pso, progress);
  r.swarm_best = apply_parameters(problem.start, problem.parameters, r.pso.best);
  r.refinement = refine_levenberg_marquardt(cost, r.swarm_best, problem.parameters, problem.refinement,
                                            problem.pso.threads);
  r.identified = r.refinement.vehicle;
  r.cost_start = cost(problem.start);
  r.cost_swarm = cost(r.swarm_best);
  r.cost_identified = cost(r.identified);
  // A cost that is not finite ranks nothing: no vehicle is identified from it.
  for (const double c : {r.cost_start, r.cost_swarm, r.cost_identified})
    if (!std::isfinite(c))
      throw DataError("the identification cost is not finite (start " + shortest_decimal(r.cost_start) + ", swarm " +
                      shortest_decimal(r.cost_swarm) + ", identified " + shortest_decimal(r.cost_identified) +
                      "): the logs cannot rank vehicles; no vehicle file written");
  r.identifiability =
      analyse_identifiability(cost, r.identified, indices, problem.identifiability, problem.pso.threads);

  const std::vector<VehicleParameterInfo>& info = identifiable_parameters();
  for (std::size_t j = 0; j < n; ++j) {
    ParameterResult pr;
    pr.choice = problem.parameters[j];
    pr.unit = info[static_cast<std::size_t>(pr.choice.index)].unit;
    pr.start = start[static_cast<Eigen::Index>(j)];
    pr.swarm = r.pso.best[static_cast<Eigen::Index>(j)];
    pr.identified = vehicle_parameter(r.identified, pr.choice.index);
    pr.identifiability = r.identifiability.parameters[j];
    r.parameters.push_back(pr);
  }
  for (const NamedLog& l : problem.logs) {
    const TrajectoryCost one({l.log}, problem.weights, problem.replay);
    LogResult lr;
    lr.name = l.name;
    lr.holdout = l.holdout;
    lr.samples = static_cast<long>(l.log.size());
    lr.cost_start = one(problem.start);
    lr.cost_identified = one(r.identified);
    lr.errors_start = one.errors(problem.start, 0);
    lr.errors_identified = one.errors(r.identified, 0);
    lr.simulated_start = one.simulate(problem.start, 0);
    lr.simulated_identified = one.simulate(r.identified, 0);
    r.logs.push_back(std::move(lr));
  }
  return r;
}

}  // namespace glidetrack
