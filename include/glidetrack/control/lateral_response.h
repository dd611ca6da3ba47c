// SPDX-License-Identifier: BSD-3-Clause
// The lateral-directional response of the glider to its turning actuator at the present state:
// the linearisation of Eq. (2) in (v2, w1, w3, phi) about the state, and the steady yaw rate a
// held actuator gives. The tail steers through side force -> sideslip -> weathervane moment
// (docs/control.md); a rolling movable mass through its weight's roll moment -> bank -> the
// lift's side component. Their steady effect on the yaw rate is what a heading loop slower than
// the lateral mode can use; its sign follows the flight (a rolled glider turns the other way
// climbing than diving).
#pragma once

#include <Eigen/Core>

#include "glidetrack/model/actuator_limits.h"
#include "glidetrack/model/glider_model.h"

namespace glidetrack {

/// The input a glider turns with.
enum class TurnActuator {
  kTail,         ///< delta, the gliding robotic fish
  kRollingMass,  ///< gamma, the movable mass rolled about body x (ocean gliders)
};

/// The turning actuator of a vehicle with these actuators: the tail if it has one, else the
/// rolling mass. Throws std::invalid_argument if it has neither.
TurnActuator turn_actuator(const ActuatorLimits& limits);

/// The achieved position of the turning actuator in u [rad].
inline double turn_input(const Input& u, TurnActuator a) { return a == TurnActuator::kTail ? u.delta : u.gamma; }

struct LateralResponse {
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();  ///< d(v2_dot, w1_dot, w3_dot, phi_dot)/d(v2, w1, w3, phi)
  /// d(v2_dot, w1_dot, w3_dot, phi_dot)/d(actuator) at the present actuator position
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  /// Steady change of (v2, w1, w3, phi) per rad of actuator: -A^-1 b [m/s, rad/s, rad/s, rad per rad].
  Eigen::Vector4d steady = Eigen::Vector4d::Zero();
  /// Steady yaw rate psi_dot per rad of actuator [rad/s per rad]; 0 if the lateral mode has no
  /// steady state (A singular or not stable).
  double psi_rate_gain = 0.0;
  bool stable = false;  ///< every eigenvalue of A has a negative real part
  /// Decay rate of the slowest lateral mode, min(-Re(lambda(A))) [1/s] (<= 0 if not stable).
  double slowest_decay = 0.0;
};

/// The steady yaw rate per rad of roll of the movable mass and per m/s of speed on the model's
/// steady glides at -30 deg (descending) and +30 deg (climbing), taken at 0.3 m/s (the gain
/// scales with the speed) [rad/s per rad and m/s]. std::invalid_argument if the model has no
/// such glide or its roll does not turn it there.
struct RollTurnGains {
  double descending = 0.0, climbing = 0.0;
};
RollTurnGains roll_turn_gains(const GliderModel& model);

/// Lateral response at state x (Euler-angle state of Eq. 1) with inputs u to the actuator `a`.
/// Allocates nothing.
LateralResponse lateral_response(const GliderModel& model, const Vector12& x, const Input& u,
                                 TurnActuator a = TurnActuator::kTail);

}  // namespace glidetrack
