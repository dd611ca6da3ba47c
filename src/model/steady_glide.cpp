// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/model/steady_glide.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "glidetrack/model/kinematics.h"
#include "glidetrack/util/constants.h"
#include "glidetrack/util/format.h"

namespace glidetrack {

namespace {

constexpr double kHalfPi = kPi / 2;

// Planar state with phi = psi = 0, omega = 0 and beta = 0.
Vector12 planar_state(double theta, double v1, double v3) {
  Vector12 x = Vector12::Zero();
  x[kTheta] = theta;
  x[kV1] = v1;
  x[kV3] = v3;
  return x;
}

double max_accel(const Vector12& d) { return d.tail<6>().cwiseAbs().maxCoeff(); }

// The three non-trivial equilibrium equations in the vertical plane.
Eigen::Vector3d planar_residual(const GliderModel& model, const Vector12& x, const Input& u) {
  Vector12 d;
  model.derivative(x, u, d);
  return {d[kV1], d[kV3], d[kW2]};
}

// Newton iteration on three unknowns y, mapped to (state, input) by `map`, with a central
// difference Jacobian. Keeps the iterate with the smallest residual, so it cannot make a
// good starting point worse; stops when the residual no longer falls.
template <typename Map>
Eigen::Vector3d newton_polish(const GliderModel& model, Map&& map, Eigen::Vector3d y,
                              const Eigen::Vector3d& scale) {
  Vector12 x;
  Input u;
  auto residual = [&](const Eigen::Vector3d& yy) {
    map(yy, x, u);
    return planar_residual(model, x, u);
  };
  Eigen::Vector3d r = residual(y);
  double best = r.cwiseAbs().maxCoeff();
  for (int it = 0; it < 30 && best > 0.0; ++it) {
    Eigen::Matrix3d Jac;
    for (int j = 0; j < 3; ++j) {
      const double h = 1e-7 * scale[j];
      Eigen::Vector3d yp = y, ym = y;
      yp[j] += h;
      ym[j] -= h;
      Jac.col(j) = (residual(yp) - residual(ym)) / (2.0 * h);
    }
    const Eigen::Vector3d step = Jac.fullPivLu().solve(-r);
    if (!step.allFinite()) break;
    const Eigen::Vector3d y_new = y + step;
    const Eigen::Vector3d r_new = residual(y_new);
    const double norm_new = r_new.cwiseAbs().maxCoeff();
    if (!(norm_new < best)) break;
    y = y_new;
    r = r_new;
    best = norm_new;
  }
  return y;
}

// Largest real parts of the eigenvalues of d/dx of [phi, theta, v, w] at an equilibrium: of the
// whole matrix, and of its longitudinal block [theta, v1, v3, w2]. Yaw and position do not enter
// these derivatives and are left out (they are neutral).
struct Eigenvalues {
  double all, longitudinal;
};
Eigenvalues max_real_eigenvalues(const GliderModel& model, const Vector12& x0, const Input& u) {
  constexpr int kIdx[8] = {kPhi, kTheta, kV1, kV2, kV3, kW1, kW2, kW3};
  const double V = x0.segment<3>(kV1).norm();
  Eigen::Matrix<double, 8, 8> A;
  for (int j = 0; j < 8; ++j) {
    const bool is_velocity = kIdx[j] >= kV1 && kIdx[j] <= kV3;
    const double h = is_velocity ? 1e-6 * std::max(V, 1e-6) : 1e-7;
    Vector12 xp = x0, xm = x0, dp, dm;
    xp[kIdx[j]] += h;
    xm[kIdx[j]] -= h;
    model.derivative(xp, u, dp);
    model.derivative(xm, u, dm);
    for (int i = 0; i < 8; ++i) A(i, j) = (dp[kIdx[i]] - dm[kIdx[i]]) / (2.0 * h);
  }
  constexpr int kLon[4] = {1, 2, 4, 6};  // theta, v1, v3, w2 in kIdx
  Eigen::Matrix4d L;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) L(i, j) = A(kLon[i], kLon[j]);
  return {Eigen::EigenSolver<Eigen::Matrix<double, 8, 8>>(A, false).eigenvalues().real().maxCoeff(),
          Eigen::EigenSolver<Eigen::Matrix4d>(L, false).eigenvalues().real().maxCoeff()};
}

// Force balance for a trial alpha: speed and pitch of the straight glide that balances the
// net weight, if one exists (sign(C_L) = sign(m0), |theta| < pi/2).
struct TrialGlide {
  bool admissible = false;
  double V = 0.0, theta = 0.0;
};

TrialGlide force_balance(const VehicleParams& p, double m0, double alpha) {
  const HydroCoefficients& c = p.hydro;
  const double CD = c.C_D0 + c.C_D_alpha * alpha * alpha;
  const double CL = c.C_L0 + c.C_L_alpha * alpha;
  TrialGlide t;
  const double s = m0 > 0.0 ? 1.0 : -1.0;
  if (!(CL * s > 0.0)) return t;
  // D = -m0 g sin(gamma), L = m0 g cos(gamma).
  const double gamma = std::atan2(-CD * s, CL * s);
  t.theta = gamma + alpha;
  if (!(std::abs(t.theta) < kHalfPi)) return t;
  t.V = std::sqrt(std::abs(m0) * p.g / (0.5 * p.rho * p.S * std::hypot(CD, CL)));
  t.admissible = std::isfinite(t.V) && t.V > 0.0;
  return t;
}

// Fills the derived fields of a glide from its state (theta, v1, v3) and input.
SteadyGlide make_glide(const GliderModel& model, double theta, double v1, double v3, double m0, double rp1) {
  SteadyGlide g;
  g.theta = theta;
  g.v_B = Eigen::Vector3d(v1, 0.0, v3);
  g.V = std::hypot(v1, v3);
  g.alpha = std::atan2(v3, v1);
  g.glide_angle = theta - g.alpha;
  g.m0 = m0;
  g.rp1 = rp1;
  const Vector12 x = planar_state(theta, v1, v3);
  const Input u{m0, rp1, 0.0};
  Vector12 d;
  model.derivative(x, u, d);
  g.residual = max_accel(d);
  const Eigenvalues ev = max_real_eigenvalues(model, x, u);
  g.max_real_eigenvalue = ev.all;
  g.stable = ev.all < 0.0;
  g.max_real_eigenvalue_longitudinal = ev.longitudinal;
  g.stable_longitudinal = ev.longitudinal < 0.0;
  return g;
}

std::string check_bounds(const SteadyGlideBounds& b) {
  if (!(std::isfinite(b.alpha_max) && b.alpha_max > 0.0 && b.alpha_max < kHalfPi))
    return "alpha_max must be in (0, pi/2), got " + significant(b.alpha_max, 6, kInMessage);
  if (b.scan_points < 3) return "scan_points must be >= 3, got " + significant(b.scan_points, 6, kInMessage);
  return {};
}

SteadyGlideResult failure(std::string reason) {
  SteadyGlideResult r;
  r.reason = std::move(reason);
  return r;
}

}  // namespace

Vector12 SteadyGlide::state(const Eigen::Vector3d& p_I, double psi) const {
  Vector12 x = planar_state(theta, v_B[0], v_B[2]);
  x.segment<3>(kX) = p_I;
  x[kPsi] = psi;
  return x;
}

Eigen::Vector3d SteadyGlide::velocity_I(double psi) const { return rotation_ib(0.0, theta, psi) * v_B; }

SteadyGlideResult solve_steady_glide(const GliderModel& model, double m0, double rp1,
                                     const SteadyGlideBounds& bounds) {
  if (const std::string bad = check_bounds(bounds); !bad.empty()) return failure(bad);
  if (!std::isfinite(m0) || !std::isfinite(rp1)) return failure("m0 and rp1 must be finite");
  if (m0 == 0.0)
    return failure(
        "m0 = 0: with zero net weight no hydrodynamic force is needed, so the only equilibrium is "
        "rest (V = 0), not a glide");
  const VehicleParams& p = model.params();
  const Input u{m0, rp1, 0.0};

  // Pitch-moment balance (w2_dot of Eq. 2) along the force-balance family alpha -> (V, theta).
  auto pitch_balance = [&](double alpha, TrialGlide* trial) {
    *trial = force_balance(p, m0, alpha);
    if (!trial->admissible) return std::numeric_limits<double>::quiet_NaN();
    const Vector12 x = planar_state(trial->theta, trial->V * std::cos(alpha), trial->V * std::sin(alpha));
    Vector12 d;
    model.derivative(x, u, d);
    return d[kW2];
  };

  // Scan for brackets, refine each by bisection.
  const int n = bounds.scan_points;
  std::vector<double> roots;
  TrialGlide trial;
  double a_prev = -bounds.alpha_max;
  double f_prev = pitch_balance(a_prev, &trial);
  if (f_prev == 0.0) roots.push_back(a_prev);
  for (int i = 1; i < n; ++i) {
    const double a = -bounds.alpha_max + 2.0 * bounds.alpha_max * i / (n - 1);
    const double f = pitch_balance(a, &trial);
    if (f == 0.0) {
      roots.push_back(a);
    } else if (std::isfinite(f) && std::isfinite(f_prev) && f_prev != 0.0 && (f > 0.0) != (f_prev > 0.0)) {
      double lo = a_prev, hi = a, f_lo = f_prev;
      for (int it = 0; it < 200 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * std::abs(hi); ++it) {
        const double mid = 0.5 * (lo + hi);
        const double f_mid = pitch_balance(mid, &trial);
        if (!std::isfinite(f_mid)) break;
        if ((f_mid > 0.0) == (f_lo > 0.0)) {
          lo = mid;
          f_lo = f_mid;
        } else {
          hi = mid;
        }
      }
      roots.push_back(0.5 * (lo + hi));
    }
    a_prev = a;
    f_prev = f;
  }
  if (roots.empty())
    return failure(
        "no steady glide for m0 = " + significant(m0, 6, kInMessage) + " kg, rp1 = " + significant(rp1, 6, kInMessage) +
        " m: the pitch-moment balance has no root with |alpha| <= " + significant(bounds.alpha_max, 4, kInMessage) +
        " rad");

  std::vector<SteadyGlide> found;
  for (const double alpha : roots) {
    const TrialGlide t = force_balance(p, m0, alpha);
    // Polish (theta, v1, v3) on the model's own equations.
    const Eigen::Vector3d y0(t.theta, t.V * std::cos(alpha), t.V * std::sin(alpha));
    const Eigen::Vector3d scale(1.0, t.V, t.V);
    const Eigen::Vector3d y = newton_polish(
        model,
        [&](const Eigen::Vector3d& yy, Vector12& x, Input& uu) {
          x = planar_state(yy[0], yy[1], yy[2]);
          uu = u;
        },
        y0, scale);
    SteadyGlide g = make_glide(model, y[0], y[1], y[2], m0, rp1);
    if (std::abs(g.alpha) <= bounds.alpha_max && std::abs(g.theta) < kHalfPi && g.v_B[0] > 0.0) found.push_back(g);
  }
  if (found.empty())
    return failure("no steady glide for m0 = " + significant(m0, 6, kInMessage) +
                   " kg, rp1 = " + significant(rp1, 6, kInMessage) +
                   " m: the Newton polish left |alpha| <= " + significant(bounds.alpha_max, 4, kInMessage) + " rad");

  // Stable first, then the smallest |alpha| (see the header).
  const auto best = std::min_element(found.begin(), found.end(), [](const SteadyGlide& a, const SteadyGlide& b) {
    if (a.stable != b.stable) return a.stable;
    if (a.stable_longitudinal != b.stable_longitudinal) return a.stable_longitudinal;
    return std::abs(a.alpha) < std::abs(b.alpha);
  });
  SteadyGlideResult result;
  result.glide = *best;
  result.glide->n_equilibria = static_cast<int>(found.size());
  return result;
}

double steady_glide_alpha(const HydroCoefficients& c, double glide_angle, double alpha_max) {
  // D cos(gamma) + L sin(gamma) = 0 with D, L of Eq. (4) at delta = 0: a quadratic in alpha.
  const double cg = std::cos(glide_angle), sg = std::sin(glide_angle);
  const double qa = c.C_D_alpha * cg, qb = c.C_L_alpha * sg, qc = c.C_D0 * cg + c.C_L0 * sg;
  double roots[2];
  int n = 0;
  if (qa == 0.0) {
    if (qb != 0.0) roots[n++] = -qc / qb;
  } else {
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc >= 0.0) {
      // Stable form of the two roots.
      const double qq = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
      roots[n++] = qq / qa;
      if (qq != 0.0) roots[n++] = qc / qq;
    }
  }
  double alpha = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < n; ++i) {
    const double a = roots[i];
    if (std::abs(a) <= alpha_max && std::abs(glide_angle + a) < kHalfPi && !(std::abs(a) >= std::abs(alpha)))
      alpha = a;
  }
  return alpha;
}

double shallowest_glide_angle(const HydroCoefficients& c, double alpha_max) {
  // |gamma| below which no alpha in range balances drag and lift, for a descending glide
  // (gamma < 0; the ascending case mirrors it for C_L0 = 0). Near the vertical the root can
  // leave the domain |gamma + alpha| < pi/2, so a coarse scan from the steep side finds a glide
  // that exists, and a bisection then finds the boundary on its shallow side.
  constexpr int kScan = 64;
  double hi = -1.0;  // a |gamma| with a root
  for (int i = 1; i < kScan && hi < 0.0; ++i) {
    const double g = kHalfPi * (1.0 - static_cast<double>(i) / kScan);
    if (std::isfinite(steady_glide_alpha(c, -g, alpha_max))) hi = g;
  }
  if (hi < 0.0) return kHalfPi;
  double lo = 1e-6;
  if (std::isfinite(steady_glide_alpha(c, -lo, alpha_max))) return lo;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::isfinite(steady_glide_alpha(c, -mid, alpha_max)) ? hi : lo) = mid;
  }
  return hi;
}

SteadyGlideResult inverse_steady_glide(const GliderModel& model, double glide_angle, double V,
                                       const SteadyGlideBounds& bounds) {
  if (const std::string bad = check_bounds(bounds); !bad.empty()) return failure(bad);
  if (!std::isfinite(glide_angle) || !(std::abs(glide_angle) < kHalfPi))
    return failure("glide angle must be in (-pi/2, pi/2), got " + significant(glide_angle, 6, kInMessage) + " rad");
  if (!std::isfinite(V) || !(V > 0.0))
    return failure("speed V must be > 0, got " + significant(V, 6, kInMessage) + " m/s");
  if (glide_angle == 0.0)
    return failure("a level glide (glide angle 0) needs zero drag: no steady glide exists");
  const VehicleParams& p = model.params();
  const HydroCoefficients& c = p.hydro;

  const double alpha = steady_glide_alpha(c, glide_angle, bounds.alpha_max);
  if (!std::isfinite(alpha))
    return failure("no angle of attack with |alpha| <= " + significant(bounds.alpha_max, 4, kInMessage) +
                   " rad gives the glide angle " + significant(glide_angle, 6, kInMessage) +
                   " rad (tan(gamma) = -D/L has no root in range)");

  // m0 from the force balance (least squares on v1_dot = v3_dot = 0, affine in m0; Eq. 5) and
  // rp1 from the pitch balance (affine in rp1), both with the model's own input split.
  const double theta = glide_angle + alpha;
  const Vector12 x = planar_state(theta, V * std::cos(alpha), V * std::sin(alpha));
  const InputAffineAccel aff = model.input_affine(x);
  const Eigen::Vector2d b_m0(aff.B(0, 0), aff.B(2, 0));
  const Eigen::Vector2d f0(aff.drift[0], aff.drift[2]);
  const double m0 = -b_m0.dot(f0) / b_m0.squaredNorm();
  if (!(std::abs(aff.B(4, 1)) > 0.0)) return failure("the movable mass has no pitch authority at this attitude");
  const double rp1 = -aff.drift[4] / aff.B(4, 1);

  // Polish (alpha, m0, rp1) at fixed glide angle and speed.
  const Eigen::Vector3d y0(alpha, m0, rp1);
  const Eigen::Vector3d scale(1.0, std::max(std::abs(m0), 1e-6), std::max(std::abs(rp1), 1e-6));
  const Eigen::Vector3d y = newton_polish(
      model,
      [&](const Eigen::Vector3d& yy, Vector12& xx, Input& uu) {
        xx = planar_state(glide_angle + yy[0], V * std::cos(yy[0]), V * std::sin(yy[0]));
        uu = {yy[1], yy[2], 0.0};
      },
      y0, scale);
  SteadyGlideResult result;
  result.glide = make_glide(model, glide_angle + y[0], V * std::cos(y[0]), V * std::sin(y[0]), y[1], y[2]);
  return result;
}

namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

// The state of a steady turn y = (V, alpha, beta, phi, theta, turn_rate) at O, psi = 0.
Vector12 turn_state(const Vector6& y) {
  const double V = y[0], a = y[1], b = y[2], phi = y[3], th = y[4], r = y[5];
  Vector12 x = Vector12::Zero();
  x[kPhi] = phi;
  x[kTheta] = th;
  x.segment<3>(kV1) = V * Eigen::Vector3d(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b));
  x.segment<3>(kW1) = r * Eigen::Vector3d(-std::sin(th), std::sin(phi) * std::cos(th), std::cos(phi) * std::cos(th));
  return x;
}

Vector6 turn_residual(const GliderModel& model, const Vector6& y, const Input& u) {
  Vector12 d;
  model.derivative(turn_state(y), u, d);
  return d.tail<6>();
}

// Damped Newton iteration; returns the best iterate and its residual norm.
double newton_turn(const GliderModel& model, const Input& u, Vector6& y) {
  const Vector6 scale = (Vector6() << std::max(y[0], 1e-3), 1.0, 1.0, 1.0, 1.0, 1e-2).finished();
  Vector6 r = turn_residual(model, y, u);
  double best = r.cwiseAbs().maxCoeff();
  for (int it = 0; it < 60 && best > 1e-15; ++it) {
    Eigen::Matrix<double, 6, 6> J;
    for (int j = 0; j < 6; ++j) {
      const double h = 1e-7 * scale[j];
      Vector6 yp = y, ym = y;
      yp[j] += h;
      ym[j] -= h;
      J.col(j) = (turn_residual(model, yp, u) - turn_residual(model, ym, u)) / (2.0 * h);
    }
    const Vector6 step = J.fullPivLu().solve(-r);
    if (!step.allFinite()) break;
    bool improved = false;
    for (double lambda = 1.0; lambda > 1e-4; lambda *= 0.5) {
      const Vector6 y_new = y + lambda * step;
      const Vector6 r_new = turn_residual(model, y_new, u);
      const double n = r_new.cwiseAbs().maxCoeff();
      if (n < best) {
        y = y_new;
        r = r_new;
        best = n;
        improved = true;
        break;
      }
    }
    if (!improved) break;
  }
  return best;
}

}  // namespace

Vector12 SteadyTurn::state(const Eigen::Vector3d& p_I, double psi) const {
  Vector12 x = Vector12::Zero();
  x.segment<3>(kX) = p_I;
  x[kPhi] = phi;
  x[kTheta] = theta;
  x[kPsi] = psi;
  x.segment<3>(kV1) = v_B;
  x.segment<3>(kW1) = w_B;
  return x;
}

double SteadyTurn::radius() const {
  const Eigen::Vector3d v_I = rotation_ib(phi, theta, 0.0) * v_B;
  return turn_rate == 0.0 ? std::numeric_limits<double>::infinity() : v_I.head<2>().norm() / std::abs(turn_rate);
}

SteadyTurnResult solve_steady_turn(const GliderModel& model, const Input& u, int steps) {
  SteadyTurnResult out;
  if (steps < 1) {
    out.reason = "steps must be >= 1";
    return out;
  }
  const SteadyGlideResult straight = solve_steady_glide(model, u.m0, u.rp1);
  if (!straight) {
    out.reason = "no straight glide to start from: " + straight.reason;
    return out;
  }
  const SteadyGlide& g = *straight.glide;
  Vector6 y;
  y << g.V, g.alpha, 0.0, 0.0, g.theta, 0.0;
  double residual = 0.0;
  for (int k = 1; k <= steps; ++k) {
    Input uk = u;
    uk.delta = u.delta * k / steps;
    uk.gamma = u.gamma * k / steps;
    residual = newton_turn(model, uk, y);
  }
  const double tolerance = 1e-9 * std::max(1.0, g.V * g.V);
  if (!(residual < tolerance) || !y.allFinite() || !(y[0] > 0.0) || !(std::abs(y[4]) < kHalfPi)) {
    out.reason = "Newton's method found no steady turn (residual " + significant(residual, 3, kInMessage) + ")";
    return out;
  }
  SteadyTurn t;
  t.V = y[0];
  t.alpha = y[1];
  t.beta = y[2];
  t.phi = y[3];
  t.theta = y[4];
  t.turn_rate = y[5];
  const Vector12 x = turn_state(y);
  t.v_B = x.segment<3>(kV1);
  t.w_B = x.segment<3>(kW1);
  t.u = u;
  t.residual = residual;
  out.turn = t;
  return out;
}

std::string check_within_limits(const SteadyGlide& g, const ActuatorLimits& limits) {
  if (g.m0 < limits.m0.min || g.m0 > limits.m0.max)
    return "m0 = " + significant(1e3 * g.m0, 4, kInMessage) + " g is outside [" +
           significant(1e3 * limits.m0.min, 4, kInMessage) + ", " + significant(1e3 * limits.m0.max, 4, kInMessage) +
           "] g";
  if (g.rp1 < limits.rp1.min || g.rp1 > limits.rp1.max)
    return "rp1 = " + significant(1e3 * g.rp1, 4, kInMessage) + " mm is outside [" +
           significant(1e3 * limits.rp1.min, 4, kInMessage) + ", " + significant(1e3 * limits.rp1.max, 4, kInMessage) +
           "] mm";
  return {};
}

}  // namespace glidetrack
