// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/estimation/velocity_observer.h"

#include <cmath>
#include <stdexcept>

#include "glidetrack/integration/rk4.h"
#include "glidetrack/model/kinematics.h"

namespace glidetrack {

std::string check(const VelocityObserverParams& p) { return check_params(p); }

VelocityObserver::VelocityObserver(const GliderModel& model, const VelocityObserverParams& params)
    : model_(model), params_(params) {
  if (std::string m = check(params_); !m.empty()) throw std::invalid_argument("velocity observer: " + m);
}

void VelocityObserver::reset(const Eigen::Vector3d& v_B, const Eigen::Vector3d& b_I) {
  s_.head<3>() = v_B;
  s_.tail<3>() = b_I;
}

Vector6 VelocityObserver::derivative(const Vector6& s, const ObserverInput& in, double z) const {
  Vector12 x = Vector12::Zero();
  x.segment<3>(kPhi) = in.euler;
  x.segment<3>(kV1) = s.head<3>();
  x.segment<3>(kW1) = in.w_B;
  Vector12 dx;
  model_.derivative(x, Input{in.m0, 0.0, in.delta}, dx);  // v_dot row of Eq. (2)
  const Eigen::Matrix3d R = rotation_ib(in.euler[0], in.euler[1], in.euler[2]);
  const double e_z = in.depth_valid ? z - s[5] : 0.0;
  Vector6 d;
  d.head<3>() = dx.segment<3>(kV1) + params_.K1.cwiseProduct(R.row(2).transpose() * e_z);
  d.tail<3>() = R * s.head<3>();
  d[5] += params_.K2[2] * e_z;
  return d;
}

bool VelocityObserver::step(const ObserverInput& in, double dt) {
  if (!(std::isfinite(dt) && dt > 0.0)) return false;
  if (!in.euler.allFinite() || !in.w_B.allFinite() || !std::isfinite(in.m0) || !std::isfinite(in.delta) ||
      (in.depth_valid && !(std::isfinite(in.z_start) && std::isfinite(in.z_end))))
    return false;
  Vector6 s = s_;
  const double z_rate = (in.z_end - in.z_start) / dt;
  rk4_step([&](const Vector6& xs, Vector6& dxs, double t) { dxs = derivative(xs, in, in.z_start + z_rate * t); }, s,
           0.0, dt);
  if (!s.allFinite()) return false;
  const double speed = s.head<3>().norm();
  if (speed > params_.max_speed) s.head<3>() *= params_.max_speed / speed;
  s_ = s;
  return true;
}

void VelocityObserver::set_planar_position(const Eigen::Vector2d& p_xy) {
  if (p_xy.allFinite()) s_.segment<2>(3) = p_xy;
}

}  // namespace glidetrack
