// SPDX-License-Identifier: BSD-3-Clause
// Actuator range and rate limits (paper Sec. 4.1) and the actuator maps of Sec. 5.1.
// The actuator itself holds no state: the achieved input lives in the simulation,
// and actuator_step() moves it toward the command.
#pragma once

#include "glidetrack/model/state.h"
#include "glidetrack/model/vehicle_params.h"

namespace glidetrack {

/// Range and slew-rate limit of one input channel.
struct ChannelLimits {
  double min = 0.0;   ///< lower bound (SI unit of the channel)
  double max = 0.0;   ///< upper bound, > min
  double rate = 0.0;  ///< maximum |d/dt| (unit per second), > 0
};

/// Limits of the three inputs.
struct ActuatorLimits {
  ChannelLimits m0;     ///< [kg], [kg/s]
  ChannelLimits rp1;    ///< [m], [m/s]
  ChannelLimits delta;  ///< [rad], [rad/s]

  /// Sec. 4.1: m0 in [-27.9, 22.5] g at 1.72 g/s, rp1 in [-55.5, 44.5] mm at 12.5 mm/s,
  /// delta in [-1.92, 1.92] rad at 1.05 rad/s.
  static ActuatorLimits paper();
};

/// Throws std::invalid_argument unless every bound is finite, min < max and rate > 0.
void validate(const ActuatorLimits& limits);

/// Clamps a value into a channel's range.
double clamp_to_range(const ChannelLimits& c, double value);

/// Moves one channel from `achieved` toward `command` over dt: at most rate*dt, and never
/// outside [min, max].
double channel_step(const ChannelLimits& c, double achieved, double command, double dt);

/// channel_step for all three inputs.
Input actuator_step(const ActuatorLimits& limits, const Input& achieved, const Input& command, double dt);

/// Input clamped into the ranges (no rate limit).
Input clamp_to_range(const ActuatorLimits& limits, const Input& u);

/// The safe input (docs/robot.md, "Failsafe"): positive buoyancy to surface -- m0 at its
/// minimum, i.e. the most buoyant pump position -- with the movable mass and the tail centred
/// (rp1 = 0, delta = 0), each clamped into its range.
Input safe_input(const ActuatorLimits& limits);

/// Sec. 5.1 maps between normalised actuator positions mu in [0, 1] and physical inputs.
double m0_from_mu(const ActuatorMap& map, double mu);
double mu_from_m0(const ActuatorMap& map, double m0);
double rp1_from_mu(const ActuatorMap& map, double mu);
double mu_from_rp1(const ActuatorMap& map, double rp1);

}  // namespace glidetrack
