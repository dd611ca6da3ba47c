// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/references/waypoints.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "glidetrack/util/constants.h"

namespace glidetrack {

namespace {

constexpr double kHalfPi = kPi / 2;

// Second derivatives M_i of the interpolating cubic spline at the knots, for all four
// components at once: the tridiagonal system of the C2 conditions, solved by the Thomas
// algorithm. Natural ends fix M_0 = M_n = 0; clamped ends fix the end slopes.
std::vector<Eigen::Vector4d> knot_second_derivatives(const std::vector<Waypoint>& p, const SplineEndConditions& ends) {
  const std::size_t n = p.size() - 1;  // segments
  std::vector<double> h(n);
  for (std::size_t i = 0; i < n; ++i) h[i] = p[i + 1].t - p[i].t;
  auto slope = [&](std::size_t i) -> Eigen::Vector4d { return (p[i + 1].P - p[i].P) / h[i]; };

  // Row i: lower[i] M_{i-1} + diag[i] M_i + upper[i] M_{i+1} = rhs[i].
  std::vector<double> lower(n + 1, 0.0), diag(n + 1, 0.0), upper(n + 1, 0.0);
  std::vector<Eigen::Vector4d> rhs(n + 1, Eigen::Vector4d::Zero());
  for (std::size_t i = 1; i < n; ++i) {
    lower[i] = h[i - 1];
    diag[i] = 2.0 * (h[i - 1] + h[i]);
    upper[i] = h[i];
    rhs[i] = 6.0 * (slope(i) - slope(i - 1));
  }
  if (ends.kind == SplineEnd::kNatural) {
    diag[0] = 1.0;
    diag[n] = 1.0;
  } else {
    diag[0] = 2.0 * h[0];
    upper[0] = h[0];
    rhs[0] = 6.0 * (slope(0) - ends.start_velocity);
    lower[n] = h[n - 1];
    diag[n] = 2.0 * h[n - 1];
    rhs[n] = 6.0 * (ends.end_velocity - slope(n - 1));
  }
  // Forward elimination, then back substitution. The matrix is strictly diagonally dominant.
  for (std::size_t i = 1; i <= n; ++i) {
    const double m = lower[i] / diag[i - 1];
    diag[i] -= m * upper[i - 1];
    rhs[i] -= m * rhs[i - 1];
  }
  std::vector<Eigen::Vector4d> M(n + 1);
  M[n] = rhs[n] / diag[n];
  for (std::size_t i = n; i-- > 0;) M[i] = (rhs[i] - upper[i] * M[i + 1]) / diag[i];
  return M;
}

// max |c0 + c1 s + c2 s^2 + c3 s^3| over s in [0, h]: the ends and the roots of the derivative.
double max_abs_cubic(double c0, double c1, double c2, double c3, double h) {
  auto f = [&](double s) { return c0 + s * (c1 + s * (c2 + s * c3)); };
  double best = std::max(std::abs(f(0.0)), std::abs(f(h)));
  auto consider = [&](double s) {
    if (s > 0.0 && s < h) best = std::max(best, std::abs(f(s)));
  };
  // f'(s) = c1 + 2 c2 s + 3 c3 s^2. The roots come from the stable form q = -(b + sign(b) r) / 2,
  // s1 = q / a, s2 = c / q: the textbook (-b +- r) / 2a loses the root near -c/b to
  // cancellation when a is tiny (a segment that is almost a parabola).
  const double a = 3.0 * c3, b = 2.0 * c2, c = c1;
  if (a == 0.0) {
    if (b != 0.0) consider(-c / b);
  } else {
    const double disc = b * b - 4.0 * a * c;
    if (disc >= 0.0) {
      const double r = std::sqrt(disc);
      const double q = -0.5 * (b + std::copysign(r, b));
      if (q != 0.0) {
        consider(q / a);
        consider(c / q);
      } else {
        consider(0.0);  // b = c = 0: the double root at s = 0
      }
    }
  }
  return best;
}

}  // namespace

WaypointReference::WaypointReference(std::vector<Waypoint> points, const SplineEndConditions& ends, std::string name)
    : points_(std::move(points)), ends_(ends), name_(std::move(name)) {
  if (points_.size() < 2)
    throw std::invalid_argument("waypoint reference: needs at least 2 points, got " + std::to_string(points_.size()));
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!std::isfinite(points_[i].t) || !points_[i].P.allFinite())
      throw std::invalid_argument("waypoint reference: point " + std::to_string(i) + " is not finite");
    if (!(std::abs(points_[i].P[3]) < kHalfPi))
      throw std::invalid_argument("waypoint reference: point " + std::to_string(i) + " has |theta| >= pi/2");
    if (i > 0 && !(points_[i].t > points_[i - 1].t))
      throw std::invalid_argument("waypoint reference: times must be strictly increasing (point " +
                                  std::to_string(i) + ")");
  }
  if (!ends_.start_velocity.allFinite() || !ends_.end_velocity.allFinite())
    throw std::invalid_argument("waypoint reference: end velocities must be finite");

  const std::vector<Eigen::Vector4d> M = knot_second_derivatives(points_, ends_);
  const std::size_t n = points_.size() - 1;
  times_.resize(n + 1);
  coeffs_.resize(n);
  for (std::size_t i = 0; i <= n; ++i) times_[i] = points_[i].t;
  for (std::size_t i = 0; i < n; ++i) {
    const double h = times_[i + 1] - times_[i];
    const Eigen::Vector4d& y0 = points_[i].P;
    const Eigen::Vector4d& y1 = points_[i + 1].P;
    Eigen::Matrix4d c;
    c.col(0) = y0;
    c.col(1) = (y1 - y0) / h - h * (2.0 * M[i] + M[i + 1]) / 6.0;
    c.col(2) = M[i] / 2.0;
    c.col(3) = (M[i + 1] - M[i]) / (6.0 * h);
    coeffs_[i] = c;
    max_abs_theta_ = std::max(max_abs_theta_, max_abs_cubic(c(3, 0), c(3, 1), c(3, 2), c(3, 3), h));
  }
  if (!(max_abs_theta_ < kHalfPi))
    throw std::invalid_argument("waypoint reference: |theta_d| reaches " + std::to_string(max_abs_theta_) +
                                " rad >= pi/2 between waypoints");
}

ReferenceSample WaypointReference::sample(double t) const {
  ReferenceSample s;
  if (t < times_.front()) {
    s.P = points_.front().P;
    return s;
  }
  if (t > times_.back()) {
    s.P = points_.back().P;
    return s;
  }
  // Segment i with times_[i] <= t < times_[i+1]; t == t_n belongs to the last segment.
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const std::size_t i =
      std::min(static_cast<std::size_t>(std::distance(times_.begin(), it)) - 1, coeffs_.size() - 1);
  const double x = t - times_[i];
  const Eigen::Matrix4d& c = coeffs_[i];
  s.P = c.col(0) + x * (c.col(1) + x * (c.col(2) + x * c.col(3)));
  s.P_dot = c.col(1) + x * (2.0 * c.col(2) + 3.0 * x * c.col(3));
  s.P_ddot = 2.0 * c.col(2) + 6.0 * x * c.col(3);
  return s;
}

}  // namespace glidetrack
