// SPDX-License-Identifier: BSD-3-Clause
// Bounded Levenberg-Marquardt polish of the swarm's best point (docs/identification.md).
//
// A particle swarm explores the whole box but closes in on the minimum slowly: after 100
// iterations its best point typically still sits a few standard errors away from it. The
// cost is a sum of squared residuals, so a few Gauss-Newton steps from the swarm's best point
// reach the local minimum, where the identifiability analysis (which linearises there) is
// valid. Steps solve (G^T G + lambda diag(G^T G)) dp = -G^T r in parameters scaled by
// |start value| (Marquardt 1963), are clipped to the search box, and are kept only if they
// lower the cost; lambda shrinks by 3 after a kept step and grows by 4 after a rejected one.
#pragma once

#include <vector>

#include "glidetrack/identification/trajectory_cost.h"
#include "glidetrack/identification/parameter_choice.h"

namespace glidetrack {

struct RefinementSettings {
  int max_iterations = 20;        ///< Gauss-Newton iterations; 0 switches the polish off
  double relative_tolerance = 1e-9;  ///< stop when a step lowers J by less than this fraction
  double fd_relative_step = 1e-4;    ///< finite-difference step of the Jacobian, relative to |value|
};

/// Throws std::invalid_argument naming the first field out of range.
void validate(const RefinementSettings& s);

struct RefinementResult {
  VehicleParams vehicle;          ///< the polished vehicle (the start if no step was kept)
  double cost_before = 0.0;
  double cost_after = 0.0;
  int iterations = 0;             ///< Jacobians evaluated
  int accepted_steps = 0;
};

/// Polishes `start` over the chosen parameters within their ranges. Threads as in optimization/pso.h.
RefinementResult refine_levenberg_marquardt(const TrajectoryCost& cost, const VehicleParams& start,
                                            const std::vector<ParameterChoice>& parameters,
                                            const RefinementSettings& settings, int threads = 0);

}  // namespace glidetrack
