// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/actuators/actuators.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace glidetrack {

double clamp_to_range(const ChannelLimits& c, double value) { return c.used ? std::clamp(value, c.min, c.max) : 0.0; }

double channel_step(const ChannelLimits& c, double achieved, double command, double dt) {
  if (!c.used) return 0.0;
  const double max_move = c.rate * dt;
  const double target = std::clamp(command, c.min, c.max);
  double wanted = target - achieved;
  if (c.time_constant > 0.0) wanted *= -std::expm1(-dt / c.time_constant);
  const double next = achieved + std::clamp(wanted, -max_move, max_move);
  return std::clamp(next, c.min, c.max);
}

Input actuator_step(const ActuatorLimits& limits, const Input& achieved, const Input& command, double dt) {
  return {channel_step(limits.m0, achieved.m0, command.m0, dt),
          channel_step(limits.rp1, achieved.rp1, command.rp1, dt),
          channel_step(limits.delta, achieved.delta, command.delta, dt),
          channel_step(limits.gamma, achieved.gamma, command.gamma, dt)};
}

Input clamp_to_range(const ActuatorLimits& limits, const Input& u) {
  return {clamp_to_range(limits.m0, u.m0), clamp_to_range(limits.rp1, u.rp1),
          clamp_to_range(limits.delta, u.delta), clamp_to_range(limits.gamma, u.gamma)};
}

Input safe_input(const ActuatorLimits& limits) {
  return clamp_to_range(limits, Input{limits.m0.min, 0.0, 0.0});
}

double m0_from_mu(const ActuatorMap& map, double mu) { return (mu - map.m0_c) * map.m0_s; }
double mu_from_m0(const ActuatorMap& map, double m0) { return m0 / map.m0_s + map.m0_c; }
double rp1_from_mu(const ActuatorMap& map, double mu) { return (mu - map.rp1_c) * map.rp1_s; }
double mu_from_rp1(const ActuatorMap& map, double rp1) { return rp1 / map.rp1_s + map.rp1_c; }

}  // namespace glidetrack
