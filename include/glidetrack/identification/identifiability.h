// SPDX-License-Identifier: BSD-3-Clause
// Which parameters a set of logs can pin down (docs/identification.md).
//
// At the identified point p* the weighted residuals r(p) of TrajectoryCost are linearised,
// r(p* + dp) ~ r(p*) + G dp, with G taken by central differences (one pair of replays per
// parameter). With weights 1/sigma^2 the residuals are unit-variance noise when the model is
// right, and the Gauss-Newton information matrix F = G^T G gives the covariance of the
// least-squares estimate
//   Cov = s^2 F^-1,   s^2 = |r(p*)|^2 / (m - n)
// (m weighted residuals, n parameters; s^2 rescales for weights that are not exactly
// 1/sigma^2). Noise-free (synthetic) logs leave residuals at round-off, so s^2 from them would
// make every parameter look exact; IdentifiabilitySettings::residual_variance then fixes s^2,
// at 1 the errors the sensor noise of the weights' sigma would give. From it:
// - std_error: the marginal standard error sqrt(Cov_jj), which accounts for every other
//   parameter being estimated too. A parameter that trades off exactly against others (a
//   direction of F with zero curvature) gets an infinite standard error.
// - conditional_std_error: s / sqrt(F_jj), the error if every other parameter were known.
//   A large ratio std_error / conditional_std_error means the logs see the parameter but
//   cannot tell it apart from its most_correlated partner.
// - well_determined: relative standard error std_error / |p*_j| <= threshold (default 2 %).
// The cost change when a parameter alone moves by +-10 % is reported as a plain measure of
// how strongly the cost depends on it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "glidetrack/identification/trajectory_cost.h"

namespace glidetrack {

struct IdentifiabilitySettings {
  double well_determined_rel_se = 0.02;  ///< threshold on std_error / |value|, > 0
  double sensitivity_change = 0.10;      ///< relative move for the one-at-a-time cost change, > 0
  double fd_relative_step = 1e-4;        ///< finite-difference step relative to |value|, > 0
  /// s^2 of the covariance: 0 estimates it from the residuals, |r|^2 / (m - n); a value > 0
  /// fixes it (1: the weights are exactly 1/sigma^2 of the sensor noise, for noise-free logs).
  double residual_variance = 0.0;
};

/// Throws std::invalid_argument naming the first field out of range.
void validate(const IdentifiabilitySettings& s);

struct ParameterIdentifiability {
  double value = 0.0;
  double std_error = 0.0;              ///< marginal; +inf when not identifiable
  double conditional_std_error = 0.0;  ///< with all other parameters known
  double relative_std_error = 0.0;     ///< std_error / |value|
  double cost_minus = 0.0;             ///< J(value * (1 - change)) - J(p*), others fixed
  double cost_plus = 0.0;              ///< J(value * (1 + change)) - J(p*), others fixed
  int most_correlated = -1;            ///< index (into the chosen parameters) of the strongest partner
  double max_correlation = 0.0;        ///< its correlation coefficient (signed); NaN if not defined
  bool well_determined = false;
};

struct IdentifiabilityReport {
  std::vector<ParameterIdentifiability> parameters;  ///< in the order of `indices`
  double cost = 0.0;                 ///< J(p*)
  double residual_variance = 0.0;    ///< s^2 used: the estimate, or the fixed value of the settings
  double residual_variance_estimate = 0.0;  ///< |r|^2 / (m - n), whichever s^2 is used
  int rank = 0;                      ///< numerical rank of F (after scaling by |value|)
  Eigen::MatrixXd correlation;       ///< correlation matrix; NaN rows for non-identifiable parameters
};

/// Jacobian of TrajectoryCost::residuals with respect to the scaled parameters
/// p_j / scale_j (indices into model/vehicle_parameters.h), by central differences with steps
/// relative_step * scale_j; 2 replays per parameter on up to `threads` threads (0 = all cores).
Eigen::MatrixXd residual_jacobian(const TrajectoryCost& cost, const VehicleParams& at, const std::vector<int>& indices,
                                  const Eigen::VectorXd& scale, double relative_step, int threads = 0);

/// Analyses `cost` at `at` for the vehicle parameters with the given indices
/// (model/vehicle_parameters.h). Runs 4 replays per parameter, on up to `threads` threads
/// (0 = hardware concurrency). Parameters whose value is 0 are scaled by 1 instead of |value|.
IdentifiabilityReport analyse_identifiability(const TrajectoryCost& cost, const VehicleParams& at,
                                              const std::vector<int>& indices,
                                              const IdentifiabilitySettings& settings, int threads = 0);

}  // namespace glidetrack
