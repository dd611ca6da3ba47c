// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/control/controller.h"

#include <cmath>

namespace glidetrack {

namespace {

double bounded(const ChannelLimits& c, double command, double achieved) {
  const double v = std::isfinite(command) ? command : std::isfinite(achieved) ? achieved : 0.0;
  return clamp_to_range(c, v);
}

}  // namespace

Input bounded_command(const Input& command, const Input& achieved, const ActuatorLimits& limits) {
  return {bounded(limits.m0, command.m0, achieved.m0), bounded(limits.rp1, command.rp1, achieved.rp1),
          bounded(limits.delta, command.delta, achieved.delta), bounded(limits.gamma, command.gamma, achieved.gamma)};
}

}  // namespace glidetrack
