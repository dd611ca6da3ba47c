// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/guidance/line_of_sight.h"

#include <algorithm>
#include <cmath>

#include "glidetrack/model/kinematics.h"

namespace glidetrack {

double projection(double theta_hat, double tau, double M, double eps) {
  if (std::abs(theta_hat) <= M || theta_hat * tau <= 0.0) return tau;
  const double M_hat = M + eps;
  const double c = std::min(1.0, (theta_hat * theta_hat - M * M) / (M_hat * M_hat - M * M));
  return (1.0 - c) * tau;
}

AdaptiveLos::AdaptiveLos(const LosGains& gains, double alpha0_descending, double alpha0_climbing,
                         const GlideBounds& bounds)
    : g_(gains), bounds_(bounds), alpha0_{alpha0_descending, alpha0_climbing} {
  reset();
}

void AdaptiveLos::reset() {
  beta_hat_ = 0.0;
  sense_ = GlideSenseSwitch{};
  alpha_hat_[0] = alpha0_[0];
  alpha_hat_[1] = alpha0_[1];
}

LosCommand AdaptiveLos::update(const PathErrors& e, double dt) {
  const double y = e.cross, z = e.vertical * std::cos(e.pi_v);
  LosCommand c;
  const double flight_path = e.pi_v + std::atan(z / g_.delta_v);
  const int sense = c.sense = sense_.update(flight_path, g_.inflection_margin);
  c.psi = wrap_angle(e.pi_h - beta_hat_ - std::atan(y / g_.delta_h));
  c.theta = bounds_.bound(flight_path, sense) + alpha_hat_[sense];
  const double M = g_.max_estimate, eps = g_.margin;
  beta_hat_ += dt * g_.gamma_h * g_.delta_h / std::hypot(g_.delta_h, y) * projection(beta_hat_, y, M, eps);
  double& a = alpha_hat_[sense];
  a += dt * g_.gamma_v * g_.delta_v / std::hypot(g_.delta_v, z) * projection(a, z, M, eps);
  return c;
}

IntegralLos::IntegralLos(const LosGains& gains, const GlideBounds& bounds) : g_(gains), bounds_(bounds) {}

void IntegralLos::reset() {
  y_int_ = z_int_[0] = z_int_[1] = 0.0;
  sense_ = GlideSenseSwitch{};
}

LosCommand IntegralLos::update(const PathErrors& e, double dt) {
  const double y = e.cross, z = e.vertical * std::cos(e.pi_v);
  const int sense = sense_.update(e.pi_v + std::atan(z / g_.delta_v), g_.inflection_margin);
  const double Dh = g_.delta_h, Dv = g_.delta_v, k = g_.kappa;
  double& zi = z_int_[sense];
  LosCommand c;
  c.sense = sense;
  const double ya = y + k * y_int_, za = z + k * zi;
  c.psi = wrap_angle(e.pi_h - std::atan(ya / Dh));
  c.theta = bounds_.bound(e.pi_v + std::atan(za / Dv), sense);
  y_int_ += dt * Dh * y / (Dh * Dh + ya * ya);
  zi += dt * Dv * z / (Dv * Dv + za * za);
  return c;
}

void AngleFilter::reset(double a) {
  a_ = a;
  r_ = 0.0;
}

void AngleFilter::update(double command, double dt) {
  const double w = g_.frequency, zeta = g_.damping;
  const int n = std::max(1, static_cast<int>(std::ceil(w * dt / 0.05)));
  const double h = dt / n;
  // The error is taken the short way round once per update; the filter state stays unwrapped.
  const double target = a_ + wrap_angle(command - a_);
  for (int i = 0; i < n; ++i) {
    r_ += h * (w * w * (target - a_) - 2.0 * zeta * w * r_);
    a_ += h * r_;
  }
}

}  // namespace glidetrack
