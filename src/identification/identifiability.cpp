// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/identification/identifiability.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "glidetrack/model/vehicle_parameters.h"
#include "glidetrack/util/parallel.h"

namespace glidetrack {

void validate(const IdentifiabilitySettings& s) {
  if (!(std::isfinite(s.well_determined_rel_se) && s.well_determined_rel_se > 0.0))
    throw std::invalid_argument("identifiability: well_determined_rel_se must be > 0");
  if (!(std::isfinite(s.sensitivity_change) && s.sensitivity_change > 0.0 && s.sensitivity_change < 1.0))
    throw std::invalid_argument("identifiability: sensitivity_change must be in (0, 1)");
  if (!(std::isfinite(s.fd_relative_step) && s.fd_relative_step > 0.0 && s.fd_relative_step < 0.1))
    throw std::invalid_argument("identifiability: fd_relative_step must be in (0, 0.1)");
  if (!(std::isfinite(s.residual_variance) && s.residual_variance >= 0.0))
    throw std::invalid_argument("identifiability: residual_variance must be >= 0 (0: estimated)");
}

Eigen::MatrixXd residual_jacobian(const TrajectoryCost& cost, const VehicleParams& at, const std::vector<int>& indices,
                                  const Eigen::VectorXd& scale, double relative_step, int threads) {
  const int n = static_cast<int>(indices.size());
  Eigen::MatrixXd G(cost.residual_size(), n);
  parallel_for(indices.size(), threads, [&](std::size_t col) {
    const Eigen::Index j = static_cast<Eigen::Index>(col);
    const int idx = indices[col];
    const double h = relative_step * scale[j];
    VehicleParams p = at, q = at;
    vehicle_parameter(p, idx) += h;
    vehicle_parameter(q, idx) -= h;
    Eigen::VectorXd rp, rm;
    cost.residuals(p, rp);
    cost.residuals(q, rm);
    G.col(j) = (rp - rm) * (scale[j] / (2.0 * h));
  });
  return G;
}

IdentifiabilityReport analyse_identifiability(const TrajectoryCost& cost, const VehicleParams& at,
                                              const std::vector<int>& indices,
                                              const IdentifiabilitySettings& settings, int threads) {
  validate(settings);
  const int n = static_cast<int>(indices.size());
  if (n == 0) throw std::invalid_argument("identifiability: no parameters chosen");
  const Eigen::Index m = cost.residual_size();
  Eigen::VectorXd scale(n);
  for (int j = 0; j < n; ++j) {
    const double v = vehicle_parameter(at, indices[static_cast<std::size_t>(j)]);
    scale[j] = v != 0.0 ? std::abs(v) : 1.0;
  }
  const Eigen::MatrixXd G = residual_jacobian(cost, at, indices, scale, settings.fd_relative_step, threads);
  std::vector<double> moved_cost(static_cast<std::size_t>(2 * n));
  parallel_for(moved_cost.size(), threads, [&](std::size_t job) {
    VehicleParams p = at;
    vehicle_parameter(p, indices[job / 2]) *=
        job % 2 == 0 ? 1.0 - settings.sensitivity_change : 1.0 + settings.sensitivity_change;
    moved_cost[job] = cost(p);
  });

  Eigen::VectorXd r0;
  cost.residuals(at, r0);
  IdentifiabilityReport rep;
  rep.cost = r0.squaredNorm() / static_cast<double>(cost.samples());
  // Residual entries of zero-weight groups are identically zero; they are not data.
  Eigen::Index used = 0;
  for (Eigen::Index i = 0; i < m; ++i)
    if (r0[i] != 0.0 || G.row(i).squaredNorm() > 0.0) ++used;
  rep.residual_variance_estimate = r0.squaredNorm() / static_cast<double>(std::max<Eigen::Index>(used - n, 1));
  rep.residual_variance =
      settings.residual_variance > 0.0 ? settings.residual_variance : rep.residual_variance_estimate;

  // Scaled information matrix and its eigen-decomposition: directions of (numerically) zero
  // curvature are not identifiable, and every parameter taking part in them gets an infinite
  // standard error.
  const Eigen::MatrixXd F = G.transpose() * G;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(F);
  const Eigen::VectorXd lambda = eig.eigenvalues();
  const Eigen::MatrixXd V = eig.eigenvectors();
  const double lmax = lambda.maxCoeff();
  const double floor = 1e-10 * lmax;
  Eigen::MatrixXd Finv = Eigen::MatrixXd::Zero(n, n);
  std::vector<bool> infinite(static_cast<std::size_t>(n), false);
  rep.rank = 0;
  for (int k = 0; k < n; ++k) {
    if (lambda[k] > floor && lmax > 0.0) {
      Finv += V.col(k) * V.col(k).transpose() / lambda[k];
      ++rep.rank;
    } else {
      for (int j = 0; j < n; ++j)
        if (std::abs(V(j, k)) > 1e-3) infinite[static_cast<std::size_t>(j)] = true;
    }
  }
  const Eigen::MatrixXd cov = rep.residual_variance * Finv;  // in units of scale
  const double nan = std::numeric_limits<double>::quiet_NaN();
  rep.correlation = Eigen::MatrixXd::Constant(n, n, nan);
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k)
      if (!infinite[static_cast<std::size_t>(j)] && !infinite[static_cast<std::size_t>(k)])
        rep.correlation(j, k) = cov(j, k) / std::sqrt(cov(j, j) * cov(k, k));

  for (int j = 0; j < n; ++j) {
    ParameterIdentifiability p;
    p.value = vehicle_parameter(at, indices[static_cast<std::size_t>(j)]);
    const bool inf = infinite[static_cast<std::size_t>(j)];
    p.std_error = inf ? std::numeric_limits<double>::infinity() : std::sqrt(cov(j, j)) * scale[j];
    p.conditional_std_error =
        F(j, j) > 0.0 ? std::sqrt(rep.residual_variance / F(j, j)) * scale[j] : std::numeric_limits<double>::infinity();
    p.relative_std_error = p.value != 0.0 ? p.std_error / std::abs(p.value) : std::numeric_limits<double>::infinity();
    p.cost_minus = moved_cost[static_cast<std::size_t>(2 * j)] - rep.cost;
    p.cost_plus = moved_cost[static_cast<std::size_t>(2 * j + 1)] - rep.cost;
    double best = -1.0;
    p.max_correlation = nan;
    for (int k = 0; k < n; ++k) {
      if (k == j) continue;
      // For a non-identifiable parameter the partner is the one sharing its null direction.
      double c = rep.correlation(j, k);
      if (inf) {
        c = 0.0;
        for (int e = 0; e < n; ++e)
          if (!(lambda[e] > floor)) c = std::max(c, std::abs(V(j, e) * V(k, e)));
        if (std::abs(c) > best) {
          best = std::abs(c);
          p.most_correlated = k;
        }
        continue;
      }
      if (std::isfinite(c) && std::abs(c) > best) {
        best = std::abs(c);
        p.most_correlated = k;
        p.max_correlation = c;
      }
    }
    p.well_determined = std::isfinite(p.relative_std_error) && p.relative_std_error <= settings.well_determined_rel_se;
    rep.parameters.push_back(p);
  }
  return rep;
}

}  // namespace glidetrack
