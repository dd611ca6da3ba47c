// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/identification/coefficient_fit.h"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "glidetrack/io/csv_log.h"
#include "glidetrack/util/format.h"

namespace glidetrack {

namespace {

// One coefficient of Eq. (20): where it lives, how it is named, and its regressor.
struct CoefficientSpec {
  const char* name;
  const char* symbol;
  const char* unit;
  int load;             // index into kLoads
  const char* variable; // the regressor in words, for messages
  double HydroCoefficients::*field;
  double (*regressor)(const ForceSample&);
};

struct LoadSpec {
  const char* name;
  const char* unit;
  double ForceSample::*value;
};

constexpr LoadSpec kLoads[6] = {{"D", "N", &ForceSample::D},     {"Fs", "N", &ForceSample::Fs},
                                {"L", "N", &ForceSample::L},     {"M1", "N m", &ForceSample::M1},
                                {"M2", "N m", &ForceSample::M2}, {"M3", "N m", &ForceSample::M3}};

double one(const ForceSample&) { return 1.0; }
double alpha(const ForceSample& s) { return s.alpha; }
double alpha_sq(const ForceSample& s) { return s.alpha * s.alpha; }
double beta(const ForceSample& s) { return s.beta; }
double delta(const ForceSample& s) { return s.delta; }
double delta_sq(const ForceSample& s) { return s.delta * s.delta; }

const CoefficientSpec kCoefficients[kFittedCoefficients] = {
    {"C_D0", "C_D0", "1", 0, "the constant term", &HydroCoefficients::C_D0, one},
    {"C_D_alpha", "C_D^alpha", "rad^-2", 0, "alpha^2", &HydroCoefficients::C_D_alpha, alpha_sq},
    {"C_D_delta", "C_D^delta", "rad^-2", 0, "delta^2", &HydroCoefficients::C_D_delta, delta_sq},
    {"C_Fs_beta", "C_Fs^beta", "rad^-1", 1, "beta", &HydroCoefficients::C_Fs_beta, beta},
    {"C_Fs_delta", "C_Fs^delta", "rad^-1", 1, "delta", &HydroCoefficients::C_Fs_delta, delta},
    {"C_L0", "C_L0", "1", 2, "the constant term", &HydroCoefficients::C_L0, one},
    {"C_L_alpha", "C_L^alpha", "rad^-1", 2, "alpha", &HydroCoefficients::C_L_alpha, alpha},
    {"C_MR_beta", "C_MR^beta", "m/rad", 3, "beta", &HydroCoefficients::C_MR_beta, beta},
    {"C_M0", "C_M0", "m", 4, "the constant term", &HydroCoefficients::C_M0, one},
    {"C_MP_alpha", "C_MP^alpha", "m/rad", 4, "alpha", &HydroCoefficients::C_MP_alpha, alpha},
    {"C_MY_beta", "C_MY^beta", "m/rad", 5, "beta", &HydroCoefficients::C_MY_beta, beta},
    {"C_MY_delta", "C_MY^delta", "m/rad", 5, "delta", &HydroCoefficients::C_MY_delta, delta},
};

}  // namespace

CoefficientFit fit_coefficients(const std::vector<ForceSample>& table, double rho, double S) {
  if (!(std::isfinite(rho) && rho > 0.0)) throw std::invalid_argument("coefficient fit: rho must be > 0");
  if (!(std::isfinite(S) && S > 0.0)) throw std::invalid_argument("coefficient fit: S must be > 0");
  const Eigen::Index n = static_cast<Eigen::Index>(table.size());
  CoefficientFit fit;
  for (int load = 0; load < 6; ++load) {
    std::vector<int> members;
    for (int c = 0; c < kFittedCoefficients; ++c)
      if (kCoefficients[c].load == load) members.push_back(c);
    const Eigen::Index p = static_cast<Eigen::Index>(members.size());
    const LoadSpec& ls = kLoads[load];
    if (n <= p)
      throw std::invalid_argument(std::string("coefficient fit: load ") + ls.name + " has " + std::to_string(n) +
                                  " rows for " + std::to_string(p) +
                                  " coefficients; at least one more row is needed to estimate errors");

    // Regressors in load units: every column is qS times the variable of Eq. (20).
    Eigen::MatrixXd X(n, p);
    Eigen::VectorXd y(n);
    for (Eigen::Index r = 0; r < n; ++r) {
      const ForceSample& s = table[static_cast<std::size_t>(r)];
      const double qS = 0.5 * rho * s.V * s.V * S;
      for (Eigen::Index j = 0; j < p; ++j) X(r, j) = qS * kCoefficients[members[static_cast<std::size_t>(j)]].regressor(s);
      y[r] = s.*(ls.value);
    }
    // Columns scaled to unit norm, so the rank test does not depend on units.
    Eigen::VectorXd scale(p);
    for (Eigen::Index j = 0; j < p; ++j) {
      scale[j] = X.col(j).norm();
      if (scale[j] == 0.0) {
        const CoefficientSpec& cs = kCoefficients[members[static_cast<std::size_t>(j)]];
        throw std::invalid_argument(std::string("coefficient fit: ") + cs.variable + " is zero in every row, so " +
                                    cs.symbol + " is not determined");
      }
    }
    const Eigen::MatrixXd Xs = X * scale.cwiseInverse().asDiagonal();
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Xs);
    qr.setThreshold(1e-10);
    if (qr.rank() < p) {
      std::string names, vars;
      for (Eigen::Index j = 0; j < p; ++j) {
        const CoefficientSpec& cs = kCoefficients[members[static_cast<std::size_t>(j)]];
        names += (j ? ", " : "") + std::string(cs.symbol);
        vars += (j ? ", " : "") + std::string(cs.variable);
      }
      throw std::invalid_argument(std::string("coefficient fit: the table cannot separate ") + names + " in load " +
                                  ls.name + ": over its rows the regressors " + vars +
                                  " (times the dynamic pressure) are linearly dependent; sweep the angles over "
                                  "more distinct values");
    }
    const Eigen::VectorXd theta_s = qr.solve(y);
    const Eigen::VectorXd theta = theta_s.cwiseQuotient(scale);
    const Eigen::VectorXd res = y - X * theta;
    const double rss = res.squaredNorm();
    const double dof = static_cast<double>(n - p);
    const double sigma2 = rss / dof;

    // (Xs^T Xs)^-1 = P R^-1 R^-T P^T, from the QR factor; then undo the column scaling.
    const Eigen::MatrixXd R = qr.matrixR().topLeftCorner(p, p).triangularView<Eigen::Upper>();
    const Eigen::MatrixXd Rinv =
        R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
    const Eigen::MatrixXd Ps = qr.colsPermutation() * (Rinv * Rinv.transpose()) * qr.colsPermutation().transpose();
    for (Eigen::Index j = 0; j < p; ++j) {
      const int c = members[static_cast<std::size_t>(j)];
      const CoefficientSpec& cs = kCoefficients[c];
      fit.coefficients.*(cs.field) = theta[j];
      CoefficientEstimate& e = fit.estimates[static_cast<std::size_t>(c)];
      e.name = cs.name;
      e.symbol = cs.symbol;
      e.unit = cs.unit;
      e.load = ls.name;
      e.value = theta[j];
      e.std_error = std::sqrt(sigma2 * Ps(j, j)) / scale[j];
    }
    LoadFitResidual& lr = fit.residuals[static_cast<std::size_t>(load)];
    lr.load = ls.name;
    lr.unit = ls.unit;
    lr.rows = static_cast<int>(n);
    lr.parameters = static_cast<int>(p);
    lr.rms = std::sqrt(rss / static_cast<double>(n));
    lr.max_abs = res.cwiseAbs().maxCoeff();
    lr.sigma = std::sqrt(sigma2);
    const double tss = (y.array() - y.mean()).square().sum();
    lr.r_squared = tss > 0.0 ? 1.0 - rss / tss : (rss == 0.0 ? 1.0 : 0.0);
  }
  // Loads of 1e300 N square to infinity: a fit that is not finite is refused, never written.
  for (const CoefficientEstimate& e : fit.estimates)
    if (!(std::isfinite(e.value) && std::isfinite(e.std_error)))
      throw std::invalid_argument("(top level): expected loads that give a finite fit, got " + e.symbol + " = " +
                                  shortest_decimal(e.value) + " (standard error " + shortest_decimal(e.std_error) +
                                  "): the loads or flow variables are too large to fit");
  for (const LoadFitResidual& r : fit.residuals)
    if (!(std::isfinite(r.rms) && std::isfinite(r.max_abs) && std::isfinite(r.r_squared)))
      throw std::invalid_argument("(top level): expected loads that give a finite fit, got a residual RMS of load " +
                                  r.load + " = " + shortest_decimal(r.rms) + " " + r.unit +
                                  ": the loads are too large to fit");
  return fit;
}

VehicleParams with_fitted_coefficients(const VehicleParams& vehicle, const CoefficientFit& fit) {
  VehicleParams out = vehicle;
  for (const CoefficientSpec& cs : kCoefficients) out.hydro.*(cs.field) = fit.coefficients.*(cs.field);
  return out;
}

std::string coefficient_fit_report(const CoefficientFit& fit, const std::string& source, double rho, double S) {
  std::ostringstream o;
  o << "# Hydrodynamic coefficient fit (Eq. 20)\n\n";
  o << "Table: `" << source << "`, " << fit.residuals[0].rows << " rows. Density rho = " << significant(rho, 6)
    << " kg/m^3, reference area S = " << significant(S, 6) << " m^2.\n\n";
  o << "Each load of Eq. (4) is fitted by ordinary least squares in load units (N, N m). "
       "The standard error of a coefficient is sqrt(s^2 [(X^T X)^-1]_jj), with s^2 the residual "
       "variance of its load's fit.\n\n";
  o << "| coefficient | unit | load | value | standard error | relative |\n";
  o << "|---|---|---|---|---|---|\n";
  for (const CoefficientEstimate& e : fit.estimates) {
    const double rel = e.value != 0.0 ? e.std_error / std::abs(e.value) : INFINITY;
    o << "| " << e.symbol << " | " << e.unit << " | " << e.load << " | " << significant(e.value, 10) << " | "
      << significant(e.std_error, 3) << " | " << significant(rel, 3) << " |\n";
  }
  o << "\n## Residuals\n\n";
  o << "| load | unit | rows | coefficients | RMS | max abs | s | R^2 |\n";
  o << "|---|---|---|---|---|---|---|---|\n";
  for (const LoadFitResidual& r : fit.residuals) {
    o << "| " << r.load << " | " << r.unit << " | " << r.rows << " | " << r.parameters << " | " << significant(r.rms, 4)
      << " | " << significant(r.max_abs, 4) << " | " << significant(r.sigma, 4) << " | " << fixed(r.r_squared, 8)
      << " |\n";
  }
  o << "\n## Not fitted: K_q1, K_q2, K_q3\n\n"
       "The damping coefficients K_q1..3 of Eq. (4) multiply the body rates omega_1..3. A static "
       "table (CFD of a fixed mesh, or a tow tank without a rotating rig) has zero body rates, so "
       "these terms contribute nothing to its loads and cannot be fitted from it. Identify them "
       "from logged trajectories with `glidetrack identify` (docs/identification.md).\n";
  return o.str();
}

void write_coefficient_csv(const CoefficientFit& fit, const std::string& path) {
  std::string text = "name,symbol,unit,load,value,std_error\n";
  // Values to 17 digits, which read back exactly.
  for (const CoefficientEstimate& e : fit.estimates)
    text += e.name + "," + e.symbol + "," + e.unit + "," + e.load + "," + significant(e.value, 17, kInMessage) + "," +
            significant(e.std_error, 17, kInMessage) + "\n";
  write_text_file(path, text);
}

}  // namespace glidetrack
