// SPDX-License-Identifier: BSD-3-Clause
// State and input of the glider model (paper Eq. 1).
//   X = [x, y, z, phi, theta, psi, v1, v2, v3, w1, w2, w3]
// p_I: position of the body origin O in the inertial NED frame (z = depth) [m]
// euler: ZYX Euler angles (roll phi, pitch theta, yaw psi) of the body frame [rad]
// v_B: linear velocity of O expressed in the body frame (forward-right-down) [m/s]
// w_B: angular velocity expressed in the body frame [rad/s]
#pragma once

#include <Eigen/Core>

namespace glidetrack {

using Vector12 = Eigen::Matrix<double, 12, 1>;

/// The 12-element state, stored flat so integrators can use it directly.
struct State {
  Vector12 x = Vector12::Zero();

  auto p_I() { return x.segment<3>(0); }
  auto p_I() const { return x.segment<3>(0); }
  auto euler() { return x.segment<3>(3); }
  auto euler() const { return x.segment<3>(3); }
  auto v_B() { return x.segment<3>(6); }
  auto v_B() const { return x.segment<3>(6); }
  auto w_B() { return x.segment<3>(9); }
  auto w_B() const { return x.segment<3>(9); }

  double phi() const { return x[3]; }
  double theta() const { return x[4]; }
  double psi() const { return x[5]; }
};

/// Index of each state element, in the order of Eq. (1) and of the CSV log.
enum StateIndex : int { kX = 0, kY, kZ, kPhi, kTheta, kPsi, kV1, kV2, kV3, kW1, kW2, kW3 };

/// Names of the state elements as they appear in CSV headers.
inline constexpr const char* kStateNames[12] = {"x",   "y",  "z",  "phi", "theta", "psi",
                                                "v1",  "v2", "v3", "w1",  "w2",    "w3"};

/// The physical inputs (paper: u1 = m0, u2 = rp1, u3 = delta), and the rolling mass of gliders
/// that turn by rolling their movable mass. A vehicle uses those its actuators have
/// (model/vehicle_params.h); the others stay 0.
struct Input {
  double m0 = 0.0;     ///< net negative buoyancy [kg]; > 0 sinks
  double rp1 = 0.0;    ///< movable-mass shift along body x from its rest position [m]; > 0 forward, pitches nose down
  double delta = 0.0;  ///< tail angle about body z [rad]
  double gamma = 0.0;  ///< roll of the movable mass about body x [rad]; > 0 turns its offset to port (-y)
};

}  // namespace glidetrack
