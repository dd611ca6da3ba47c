// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/references/linear_glide.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "glidetrack/util/constants.h"

namespace glidetrack {

LinearGlide::LinearGlide(const LinearGlideParams& params, std::string name)
    : params_(params), name_(std::move(name)) {
  if (!params_.p0.allFinite() || !params_.velocity.allFinite() || !std::isfinite(params_.theta))
    throw std::invalid_argument("linear glide: constants must be finite");
  if (!(std::abs(params_.theta) < kPi / 2.0))
    throw std::invalid_argument("linear glide: |theta| must be < pi/2");
}

ReferenceSample LinearGlide::sample(double t) const {
  ReferenceSample s;
  s.P.head<3>() = params_.p0 + params_.velocity * t;
  s.P[3] = params_.theta;
  s.P_dot.head<3>() = params_.velocity;
  return s;
}

}  // namespace glidetrack
