// SPDX-License-Identifier: BSD-3-Clause
// Rotation matrices of the glider model (paper Sec. 2.1, Eqs. 2-3).
// Templated on the scalar so the control-error derivatives can be taken with
// dual numbers (include/glidetrack/util/dual.h).
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "glidetrack/util/constants.h"

namespace glidetrack {

/// R_IB: body -> inertial (NED) rotation for ZYX Euler angles (phi, theta, psi).
template <typename T>
Eigen::Matrix<T, 3, 3> rotation_ib(const T& phi, const T& theta, const T& psi) {
  using std::cos;
  using std::sin;
  const T cf = cos(phi), sf = sin(phi), ct = cos(theta), st = sin(theta), cp = cos(psi), sp = sin(psi);
  Eigen::Matrix<T, 3, 3> R;
  R << ct * cp, cp * st * sf - cf * sp, sf * sp + cf * cp * st,
       ct * sp, cf * cp + st * sf * sp, cf * st * sp - cp * sf,
       -st,     ct * sf,                ct * cf;
  return R;
}

/// S_omega: maps body angular velocity to Euler-angle rates (singular at theta = +-pi/2).
template <typename T>
Eigen::Matrix<T, 3, 3> euler_rate_matrix(const T& phi, const T& theta) {
  using std::cos;
  using std::sin;
  using std::tan;
  const T cf = cos(phi), sf = sin(phi), tt = tan(theta), ct = cos(theta);
  Eigen::Matrix<T, 3, 3> S;
  S << T(1.0), tt * sf, cf * tt,
       T(0.0), cf,      -sf,
       T(0.0), sf / ct, cf / ct;
  return S;
}

/// R_bv of Eq. (3): velocity frame -> body frame, from angle of attack alpha and sideslip beta.
template <typename T>
Eigen::Matrix<T, 3, 3> rotation_bv(const T& alpha, const T& beta) {
  using std::cos;
  using std::sin;
  const T ca = cos(alpha), sa = sin(alpha), cb = cos(beta), sb = sin(beta);
  Eigen::Matrix<T, 3, 3> R;
  R << ca * cb, -ca * sb, -sa,
       sb,      cb,       T(0.0),
       sa * cb, -sa * sb, ca;
  return R;
}

/// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * kPi);  // [-pi, pi]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

}  // namespace glidetrack
