// SPDX-License-Identifier: BSD-3-Clause
// The actuators a vehicle has, each with its range, rate limit and lag (paper Sec. 4.1 for the
// Miniglider; the vehicle file's `actuators` for any vehicle, docs/vehicles.md). The inputs are
// those of model/state.h: the net buoyancy m0, the movable-mass shift rp1, the tail delta and the
// roll gamma of the movable mass.
#pragma once

namespace glidetrack {

/// Range, slew-rate limit and lag of one input channel.
struct ChannelLimits {
  double min = 0.0;   ///< lower bound (SI unit of the channel)
  double max = 0.0;   ///< upper bound, > min
  double rate = 0.0;  ///< maximum |d/dt| (unit per second), > 0; infinite for none
  /// Time constant of a first-order lag toward the command [s], >= 0; 0 for none (the channel
  /// moves at its rate limit straight to the command).
  double time_constant = 0.0;
  /// False for an actuator the vehicle does not have: its input is held at 0.
  bool used = true;
};

/// Limits of the inputs: the tail for the gliding robotic fish, the rolling mass for gliders
/// that turn by rolling their movable mass.
struct ActuatorLimits {
  ChannelLimits m0;     ///< [kg], [kg/s]
  ChannelLimits rp1;    ///< [m], [m/s]
  ChannelLimits delta;  ///< [rad], [rad/s]
  ChannelLimits gamma{0.0, 0.0, 0.0, 0.0, false};  ///< [rad], [rad/s]; unused unless set

  /// Sec. 4.1: m0 in [-27.9, 22.5] g at 1.72 g/s, rp1 in [-55.5, 44.5] mm at 12.5 mm/s,
  /// delta in [-1.92, 1.92] rad at 1.05 rad/s; no rolling mass.
  static ActuatorLimits paper();
};

/// Throws std::invalid_argument unless every used channel has finite bounds with min < max, a
/// rate limit > 0 (possibly infinite) and a time constant >= 0.
void validate(const ActuatorLimits& limits);

}  // namespace glidetrack
