// SPDX-License-Identifier: BSD-3-Clause
// The horizontal water current seen by a glider that knows its position and its velocity
// through the water (docs/control.md, "Current observer"): a first-order low-pass filter, of
// time constant tau, on the ground velocity from successive positions minus the water-relative
// velocity R v, bounded in magnitude. The recommended design steers its course with it, and the
// path-following law measures the course over ground with it (docs/guidance.md).
#pragma once

#include <Eigen/Core>

#include "glidetrack/model/state.h"

namespace glidetrack {

struct CurrentEstimate {
  Eigen::Vector2d current = Eigen::Vector2d::Zero();        ///< observed current [m/s, NED]
  Eigen::Vector2d last_position = Eigen::Vector2d::Zero();  ///< [m]
  double last_period = 0.0;  ///< time since last_position [s]; 0 before the first update
};

/// One update at state x, dt [s] after the previous one (the period the next update will
/// follow): the filter takes the ground velocity over the last period. A non-finite result
/// restarts it at zero. Allocates nothing.
void observe_current(double time_constant, double max_speed, const Vector12& x, double dt, CurrentEstimate& e);

}  // namespace glidetrack
