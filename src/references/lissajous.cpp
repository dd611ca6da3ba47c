// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/references/lissajous.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "glidetrack/util/constants.h"

namespace glidetrack {

LissajousReference::LissajousReference(const LissajousParams& params, std::string name)
    : params_(params), name_(std::move(name)) {
  if (!params_.centre.allFinite() || !params_.amplitude.allFinite() || !std::isfinite(params_.omega) ||
      !std::isfinite(params_.phase))
    throw std::invalid_argument("lissajous reference: constants must be finite");
  if (params_.omega < 0.0) throw std::invalid_argument("lissajous reference: omega must be >= 0");
  validate(params_.z, "lissajous reference axis z");
  validate(params_.theta, "lissajous reference axis theta");
  if (!(params_.theta.bound() < kPi / 2.0))
    throw std::invalid_argument(
        "lissajous reference: theta must stay inside (-pi/2, pi/2): rate 0 and |offset| + amplitude < pi/2");
}

ReferenceSample LissajousReference::sample(double t) const {
  const double w = params_.omega;
  const double a = w * t + params_.phase;
  const double ca = std::cos(a), sa = std::sin(a);
  // y = y0 + A_y cos(a) sin(a) = y0 + (A_y / 2) sin(2a).
  const double c2 = std::cos(2.0 * a), s2 = std::sin(2.0 * a);
  const double Ax = params_.amplitude[0], Ay = params_.amplitude[1];
  ReferenceSample s;
  s.P[0] = params_.centre[0] + Ax * ca;
  s.P_dot[0] = -Ax * w * sa;
  s.P_ddot[0] = -Ax * w * w * ca;
  s.P[1] = params_.centre[1] + Ay * ca * sa;
  s.P_dot[1] = Ay * w * c2;
  s.P_ddot[1] = -2.0 * Ay * w * w * s2;
  const Eigen::Vector3d z = params_.z.evaluate(t);
  const Eigen::Vector3d th = params_.theta.evaluate(t);
  s.P[2] = z[0];
  s.P_dot[2] = z[1];
  s.P_ddot[2] = z[2];
  s.P[3] = th[0];
  s.P_dot[3] = th[1];
  s.P_ddot[3] = th[2];
  return s;
}

}  // namespace glidetrack
