// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/model/attitude.h"

#include <algorithm>

#include "glidetrack/util/constants.h"

namespace glidetrack {

namespace {
constexpr double kTwoPi = 2.0 * kPi;

// a + 2 pi k nearest to `near`.
double nearest_turn(double a, double near) { return a + kTwoPi * std::round((near - a) / kTwoPi); }
}  // namespace

Eigen::Vector4d quaternion_from_euler(double phi, double theta, double psi) {
  // q = q_z(psi) q_y(theta) q_x(phi), the ZYX sequence of R_IB.
  const double cf = std::cos(0.5 * phi), sf = std::sin(0.5 * phi);
  const double ct = std::cos(0.5 * theta), st = std::sin(0.5 * theta);
  const double cp = std::cos(0.5 * psi), sp = std::sin(0.5 * psi);
  Eigen::Vector4d q(cp * ct * cf + sp * st * sf,
                    cp * ct * sf - sp * st * cf,
                    cp * st * cf + sp * ct * sf,
                    sp * ct * cf - cp * st * sf);
  if (q[0] < 0.0) q = -q;
  return q;
}

Eigen::Matrix3d rotation_from_quaternion(const Eigen::Vector4d& q) {
  const double s = 2.0 / q.squaredNorm();
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double xx = s * x * x, yy = s * y * y, zz = s * z * z;
  const double xy = s * x * y, xz = s * x * z, yz = s * y * z;
  const double wx = s * w * x, wy = s * w * y, wz = s * w * z;
  Eigen::Matrix3d R;
  R << 1.0 - yy - zz, xy - wz,       xz + wy,
       xy + wz,       1.0 - xx - zz, yz - wx,
       xz - wy,       yz + wx,       1.0 - xx - yy;
  return R;
}

Eigen::Vector3d euler_from_rotation(const Eigen::Matrix3d& R) {
  // R_IB = Rz(psi) Ry(theta) Rx(phi): R(2,0) = -sin(theta), R(2,1:2) = cos(theta) (sin, cos)(phi),
  // R(0:1,0) = cos(theta) (cos, sin)(psi). theta from atan2 stays accurate near +-pi/2.
  const double theta = std::atan2(-R(2, 0), std::sqrt(R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0)));
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), theta, std::atan2(R(1, 0), R(0, 0)));
}

Eigen::Vector3d euler_near(const Eigen::Vector4d& q, const Eigen::Vector3d& near) {
  Eigen::Vector3d e = euler_from_rotation(rotation_from_quaternion(q));
  e[0] = nearest_turn(e[0], near[0]);
  e[2] = nearest_turn(e[2], near[2]);
  return e;
}

}  // namespace glidetrack
