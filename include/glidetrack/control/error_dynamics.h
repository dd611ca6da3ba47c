// SPDX-License-Identifier: BSD-3-Clause
// The error dynamics of the backstepping design (Sec. 3.1, Eqs. 10-11):
//   zeta = (de_z/dt, de_psi/dt, dxi/dt)
//   dzeta/dt = F * [m0, rp1, delta, delta^2] + f5          (Eq. 11, f_ij and f_i5)
// computed exactly from the model: the errors are differentiated along the model's
// own dynamics with nested dual numbers (second derivative along the kinematics) and
// a Jet (gradient along the input-affine accelerations of Eq. 5).
#pragma once

#include <Eigen/Core>

#include "glidetrack/control/tracking_errors.h"
#include "glidetrack/model/glider_model.h"
#include "glidetrack/references/reference.h"

namespace glidetrack {

/// Simplifications of the paper's Eq. (19) law (Sec. 4.1).
struct ErrorDynamicsOptions {
  bool assume_level = false;   ///< evaluate with phi = 0
  bool drop_eta_ddot = false;  ///< take d(zeta_2)/dt = -psi_ddot (eta_ddot = 0)
};

struct ErrorDynamics {
  TrackingErrors errors;
  Eigen::Vector3d zeta = Eigen::Vector3d::Zero();      ///< (de_z, de_psi, dxi)/dt
  Eigen::Matrix<double, 3, 4> F = Eigen::Matrix<double, 3, 4>::Zero();  ///< f_ij, columns m0, rp1, delta, delta^2
  Eigen::Vector3d f5 = Eigen::Vector3d::Zero();        ///< f_i5: dzeta/dt at zero input
  Eigen::Vector3d e_a = Eigen::Vector3d::Zero();       ///< (e_z, e_psi, xi)
  InputAffineAccel accel{};  ///< the model's Eq. (5) split at the state used

  /// dzeta/dt for the given inputs.
  Eigen::Vector3d zeta_dot(double m0, double rp1, double delta) const {
    return F * Eigen::Vector4d(m0, rp1, delta, delta * delta) + f5;
  }
};

/// Errors, zeta and the f_ij / f_i5 of Eq. (11) at state x and reference sample ref. For a rigid
/// body the model's split is taken at the inputs `at` (the achieved ones: its mass matrix and the
/// roll of its movable mass are theirs); the lumped model of the paper does not depend on them.
/// Allocates nothing.
ErrorDynamics error_dynamics(const GliderModel& model, const Vector12& x, const ReferenceSample& ref,
                             const ErrorSettings& settings, const ErrorDynamicsOptions& options = {},
                             const Input& at = {});

}  // namespace glidetrack
