// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/actuators/actuators.h"

#include <algorithm>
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
  if (!(std::isfinite(c.min) && std::isfinite(c.max) && std::isfinite(c.rate)))
    throw std::invalid_argument(std::string(name) + " limits must be finite");
  if (!(c.min < c.max)) throw std::invalid_argument(std::string(name) + " limits need min < max");
  if (!(c.rate > 0.0)) throw std::invalid_argument(std::string(name) + " rate limit must be > 0");
}
}  // namespace

void validate(const ActuatorLimits& limits) {
  validate_channel(limits.m0, "m0");
  validate_channel(limits.rp1, "rp1");
  validate_channel(limits.delta, "delta");
}

double clamp_to_range(const ChannelLimits& c, double value) { return std::clamp(value, c.min, c.max); }

double channel_step(const ChannelLimits& c, double achieved, double command, double dt) {
  const double max_move = c.rate * dt;
  const double target = std::clamp(command, c.min, c.max);
  const double next = achieved + std::clamp(target - achieved, -max_move, max_move);
  return std::clamp(next, c.min, c.max);
}

Input actuator_step(const ActuatorLimits& limits, const Input& achieved, const Input& command, double dt) {
  return {channel_step(limits.m0, achieved.m0, command.m0, dt),
          channel_step(limits.rp1, achieved.rp1, command.rp1, dt),
          channel_step(limits.delta, achieved.delta, command.delta, dt)};
}

Input clamp_to_range(const ActuatorLimits& limits, const Input& u) {
  return {clamp_to_range(limits.m0, u.m0), clamp_to_range(limits.rp1, u.rp1),
          clamp_to_range(limits.delta, u.delta)};
}

Input safe_input(const ActuatorLimits& limits) {
  return clamp_to_range(limits, Input{limits.m0.min, 0.0, 0.0});
}

double m0_from_mu(const ActuatorMap& map, double mu) { return (mu - map.m0_c) * map.m0_s; }
double mu_from_m0(const ActuatorMap& map, double m0) { return m0 / map.m0_s + map.m0_c; }
double rp1_from_mu(const ActuatorMap& map, double mu) { return (mu - map.rp1_c) * map.rp1_s; }
double mu_from_rp1(const ActuatorMap& map, double rp1) { return rp1 / map.rp1_s + map.rp1_c; }

}  // namespace glidetrack
