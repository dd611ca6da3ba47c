// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/references/sinusoidal.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "glidetrack/util/constants.h"

namespace glidetrack {

Eigen::Vector3d SinusoidAxis::evaluate(double t) const {
  const double a = omega * t + phase;
  const double c = std::cos(a);
  const double s = std::sin(a);
  const double w2 = omega * omega;
  return {offset + rate * t + cos_amplitude * c + sin_amplitude * s,
          rate + omega * (sin_amplitude * c - cos_amplitude * s),
          -w2 * (cos_amplitude * c + sin_amplitude * s)};
}

double SinusoidAxis::bound() const {
  if (rate != 0.0) return std::numeric_limits<double>::infinity();
  // A constant axis (omega = 0) is offset + a_c cos(phase) + a_s sin(phase).
  if (omega == 0.0) return std::abs(evaluate(0.0)[0]);
  return std::abs(offset) + std::hypot(cos_amplitude, sin_amplitude);
}

void validate(const SinusoidAxis& a, const std::string& what) {
  if (!(std::isfinite(a.offset) && std::isfinite(a.rate) && std::isfinite(a.cos_amplitude) &&
        std::isfinite(a.sin_amplitude) && std::isfinite(a.omega) && std::isfinite(a.phase)))
    throw std::invalid_argument(what + ": constants must be finite");
  if (a.omega < 0.0) throw std::invalid_argument(what + ": omega must be >= 0");
}

SinusoidalReference::SinusoidalReference(const SinusoidAxes& axes, std::string name)
    : axes_(axes), name_(std::move(name)) {
  static const char* const kAxis[4] = {"x", "y", "z", "theta"};
  for (int i = 0; i < 4; ++i) validate(axes_[i], std::string("sinusoidal reference axis ") + kAxis[i]);
  if (!(axes_[3].bound() < kPi / 2.0))
    throw std::invalid_argument(
        "sinusoidal reference: theta must stay inside (-pi/2, pi/2): rate 0 and |offset| + amplitude < pi/2");
}

ReferenceSample SinusoidalReference::sample(double t) const {
  ReferenceSample s;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d f = axes_[i].evaluate(t);
    s.P[i] = f[0];
    s.P_dot[i] = f[1];
    s.P_ddot[i] = f[2];
  }
  return s;
}

}  // namespace glidetrack
