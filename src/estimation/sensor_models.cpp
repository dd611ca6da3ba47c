// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/estimation/sensor_models.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "glidetrack/model/kinematics.h"
#include "glidetrack/util/constants.h"

namespace glidetrack {

namespace {

// Optical frame (x right, y down, z forward) in the mount frame (x forward, y right, z down).
Eigen::Matrix3d mount_to_optical() {
  Eigen::Matrix3d R;
  R << 0.0, 0.0, 1.0,
       1.0, 0.0, 0.0,
       0.0, 1.0, 0.0;
  return R;
}

}  // namespace

double PinholeIntrinsics::horizontal_fov() const {
  return std::atan2(cx, fx) + std::atan2(static_cast<double>(width) - cx, fx);
}

double PinholeIntrinsics::vertical_fov() const {
  return std::atan2(cy, fy) + std::atan2(static_cast<double>(height) - cy, fy);
}

SensorConfig SensorConfig::noise_free() const {
  SensorConfig c = *this;
  c.camera.dropout_probability = 0.0;
  c.camera.position_sigma0 = c.camera.position_sigma_per_m = 0.0;
  c.camera.yaw_sigma0 = c.camera.yaw_sigma_per_m = 0.0;
  c.camera.position_bias.setZero();
  c.camera.yaw_bias = 0.0;
  c.imu.roll_pitch_sigma = c.imu.yaw_sigma = c.imu.gyro_sigma = 0.0;
  c.imu.euler_bias.setZero();
  c.imu.gyro_bias.setZero();
  c.pressure.depth_sigma = 0.0;
  c.pressure.depth_bias = 0.0;
  return c;
}

std::string check(const CameraParams& p) { return check_params(p); }
std::string check(const ImuParams& p) { return check_params(p); }
std::string check(const PressureParams& p) { return check_params(p); }

void validate(const SensorConfig& c) {
  if (const std::string problem = check_params(c); !problem.empty()) throw std::invalid_argument("sensors: " + problem);
}

CameraPose camera_pose(const CameraParams& p, const Vector12& x) {
  const Eigen::Matrix3d R_IB = rotation_ib(x[kPhi], x[kTheta], x[kPsi]);
  const Eigen::Matrix3d R_BM = rotation_ib(p.rpy_BC[0], p.rpy_BC[1], p.rpy_BC[2]);
  CameraPose pose;
  pose.p_IC = x.segment<3>(kX) + R_IB * p.p_BC;
  pose.R_IC = R_IB * R_BM * mount_to_optical();
  return pose;
}

TagView view_tag(const CameraParams& p, const CameraPose& pose, const AprilTag& tag) {
  TagView view;
  const Eigen::Vector3d d_I = tag.p_I - pose.p_IC;  // camera -> tag
  view.range = d_I.norm();
  const Eigen::Vector3d d_C = pose.R_IC.transpose() * d_I;
  if (d_C.z() > 0.0) {
    const PinholeIntrinsics& k = p.intrinsics;
    view.u = k.fx * d_C.x() / d_C.z() + k.cx;
    view.v = k.fy * d_C.y() / d_C.z() + k.cy;
    view.in_image = view.u >= 0.0 && view.u < k.width && view.v >= 0.0 && view.v < k.height;
  }
  view.in_range = view.range >= p.min_range && view.range <= p.max_range;
  if (view.range > 0.0) {
    const double c = std::clamp(-tag.n_I.dot(d_I) / view.range, -1.0, 1.0);
    view.view_angle = std::acos(c);
    view.facing = view.view_angle < p.max_view_angle;
  }
  view.visible = view.in_image && view.in_range && view.facing;
  return view;
}

void camera_frame(const CameraParams& p, const Tank& tank, const Vector12& x, double t, Rng& noise, Rng& dropout,
                  CameraFrame& out) {
  out.valid = true;
  out.t = t;
  out.count = 0;
  const CameraPose pose = camera_pose(p, x);
  // Keep the nearest kMaxTagFixes detections, sorted by range (insertion into a fixed array).
  for (const AprilTag& tag : tank.tags) {
    const TagView view = view_tag(p, pose, tag);
    if (!view.visible) continue;
    if (dropout.uniform() < p.dropout_probability) continue;
    int pos = out.count;
    while (pos > 0 && out.fixes[pos - 1].range > view.range) --pos;
    if (pos >= kMaxTagFixes) continue;
    const int last = std::min(out.count, kMaxTagFixes - 1);
    for (int i = last; i > pos; --i) out.fixes[i] = out.fixes[i - 1];
    out.fixes[pos].tag_id = tag.id;
    out.fixes[pos].range = view.range;
    out.count = std::min(out.count + 1, kMaxTagFixes);
  }
  for (int i = 0; i < out.count; ++i) {
    TagFix& f = out.fixes[i];
    const double sp = p.position_sigma(f.range), sy = p.yaw_sigma(f.range);
    for (int a = 0; a < 3; ++a) f.p_I[a] = x[kX + a] + p.position_bias[a] + sp * noise.normal();
    f.psi = wrap_angle(x[kPsi] + p.yaw_bias + sy * noise.normal());
  }
}

void imu_sample(const ImuParams& p, const Vector12& x, double t, Rng& rng, ImuSample& out) {
  out.valid = true;
  out.t = t;
  const double sigma[3] = {p.roll_pitch_sigma, p.roll_pitch_sigma, p.yaw_sigma};
  for (int i = 0; i < 3; ++i) out.euler[i] = wrap_angle(x[kPhi + i] + p.euler_bias[i] + sigma[i] * rng.normal());
  for (int i = 0; i < 3; ++i) out.w_B[i] = x[kW1 + i] + p.gyro_bias[i] + p.gyro_sigma * rng.normal();
}

void depth_sample(const PressureParams& p, const Vector12& x, double t, Rng& rng, DepthSample& out) {
  out.valid = true;
  out.t = t;
  out.z = x[kZ] + p.depth_bias + p.depth_sigma * rng.normal();
}

}  // namespace glidetrack
