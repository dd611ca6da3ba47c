// SPDX-License-Identifier: BSD-3-Clause
// How the actuators move: toward the command within their range, rate limit and lag (the
// limits are part of the vehicle, model/actuator_limits.h), and the actuator maps of Sec. 5.1.
// The actuator itself holds no state: the achieved input lives in the simulation,
// and actuator_step() moves it toward the command.
#pragma once

#include "glidetrack/model/actuator_limits.h"
#include "glidetrack/model/state.h"
#include "glidetrack/model/vehicle_params.h"

namespace glidetrack {

/// Clamps a value into a channel's range.
double clamp_to_range(const ChannelLimits& c, double value);

/// Moves one channel from `achieved` toward `command` over dt: by the first-order lag's share
/// 1 - exp(-dt / time_constant) of the way (all of it without a lag), at most rate*dt, and
/// never outside [min, max]. An unused channel stays at 0.
double channel_step(const ChannelLimits& c, double achieved, double command, double dt);

/// channel_step for every input.
Input actuator_step(const ActuatorLimits& limits, const Input& achieved, const Input& command, double dt);

/// Input clamped into the ranges (no rate limit); unused channels are 0.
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
