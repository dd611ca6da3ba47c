// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/model/actuator_limits.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace glidetrack {

ActuatorLimits ActuatorLimits::paper() {
  ActuatorLimits l;
  l.m0 = {-27.9e-3, 22.5e-3, 1.72e-3};
  l.rp1 = {-55.5e-3, 44.5e-3, 12.5e-3};
  l.delta = {-1.92, 1.92, 1.05};
  return l;
}

namespace {
void validate_channel(const ChannelLimits& c, const char* name) {
  if (!c.used) return;
  if (!(std::isfinite(c.min) && std::isfinite(c.max)))
    throw std::invalid_argument(std::string(name) + " limits must be finite");
  if (!(c.min < c.max)) throw std::invalid_argument(std::string(name) + " limits need min < max");
  if (!(c.rate > 0.0)) throw std::invalid_argument(std::string(name) + " rate limit must be > 0");
  if (!(std::isfinite(c.time_constant) && c.time_constant >= 0.0))
    throw std::invalid_argument(std::string(name) + " time constant must be >= 0");
}
}  // namespace

void validate(const ActuatorLimits& limits) {
  validate_channel(limits.m0, "m0");
  validate_channel(limits.rp1, "rp1");
  validate_channel(limits.delta, "delta");
  validate_channel(limits.gamma, "gamma");
}

}  // namespace glidetrack
