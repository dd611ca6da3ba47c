// SPDX-License-Identifier: BSD-3-Clause
// Steering by a wanted yaw rate: the heading loop of the turn-rate channel (backstepping.h) and
// of the path-following autopilot (guidance/autopilot.h). The lateral mode is the fast
// subsystem and the heading the slow one, so a wanted yaw rate psi_dot_d is held by the
// actuator position of the steady lateral response that gives it (lateral_response.h):
//   actuator = r_max tanh(psi_dot_d / r_max) / G,
// G the steady yaw rate per rad of actuator at the present state, and r_max the steady rate a
// share (the budget) of the actuator's range holds; then a first-order filter keeps estimate
// noise off the servo. A tail uses the response of the present state; a rolling mass that of
// the same glide wings level with the mass centred, floored at a quarter of the model's steady
// gain in that sense of the glide (a secant through gamma = 0: at a large roll the incremental
// gain may change its sign while the roll still turns the glider the same way).
// Allocates nothing.
#pragma once

#include "glidetrack/control/lateral_response.h"
#include "glidetrack/model/actuator_limits.h"
#include "glidetrack/model/glider_model.h"

namespace glidetrack {

class TurnSteering {
 public:
  /// The steering of a vehicle with these actuators (the tail if it has one, else the rolling
  /// mass; std::invalid_argument with neither). Keeps a reference to `model`.
  TurnSteering(const GliderModel& model, const ActuatorLimits& limits);

  /// Updates the steady yaw-rate gain G at state x with the actuators at `achieved`; where the
  /// lateral mode has no steady state (briefly, e.g. through a pitch reversal) the last one
  /// stands in. Returns false if the glider has no authority (|G| <= 1e-9).
  bool update_gain(const Vector12& x, const Input& achieved);

  /// The actuator position [rad] that holds the yaw rate `wanted` [rad/s], bounded smoothly by
  /// the steady rate that `budget` (in (0, 1]) of the range holds, then filtered with time
  /// constant `filter` [s] (0: none) over `period` [s]. Call after update_gain().
  double command(double wanted, double budget, double filter, double period, const Input& achieved);

  /// The command when the glider is too slow to steer: centred, and the filter restarts.
  double centred() {
    filter_ready_ = false;
    return 0.0;
  }

  /// Clears the gain and the filter before a new run.
  void reset();

  /// Starts afresh if the gain or the filter turned non-finite.
  void drop_if_non_finite();

  TurnActuator actuator() const { return actuator_; }
  const ChannelLimits& channel() const { return channel_; }
  double gain() const { return G_; }

 private:
  const GliderModel* model_;
  TurnActuator actuator_;
  ChannelLimits channel_;
  RollTurnGains roll_gain_;  // rolling mass: steady yaw rate per rad and m/s, diving and climbing
  double G_ = 0.0;
  bool filter_ready_ = false;
  double filtered_ = 0.0;
};

}  // namespace glidetrack
