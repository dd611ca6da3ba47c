// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/control/current_observer.h"

#include <cmath>

#include "glidetrack/model/kinematics.h"

namespace glidetrack {

void observe_current(double time_constant, double max_speed, const Vector12& x, double dt, CurrentEstimate& s) {
  const Eigen::Vector2d p = x.head<2>();
  if (s.last_period > 0.0) {
    const Eigen::Vector2d ground = (p - s.last_position) / s.last_period;
    const Eigen::Vector2d water = (rotation_ib(x[kPhi], x[kTheta], x[kPsi]) * x.segment<3>(kV1)).head<2>();
    Eigen::Vector2d c = s.current + (1.0 - std::exp(-s.last_period / time_constant)) * (ground - water - s.current);
    if (!c.allFinite()) c.setZero();
    if (c.norm() > max_speed) c *= max_speed / c.norm();
    s.current = c;
  }
  s.last_position = p;
  s.last_period = std::isfinite(dt) && dt > 0.0 ? dt : 0.0;
}

}  // namespace glidetrack
