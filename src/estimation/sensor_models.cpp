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

constexpr double kHalfPi = kPi / 2;

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

bool finite3(const Eigen::Vector3d& v) { return v.allFinite(); }

// "expected <field> <condition>, got <value>" or empty.
std::string need(bool ok, const char* field, const char* condition, double value) {
  if (ok) return {};
  return std::string("expected ") + field + " " + condition + ", got " + num(value);
}

std::string need_non_negative(const char* field, double v) { return need(std::isfinite(v) && v >= 0.0, field, ">= 0", v); }
std::string need_positive(const char* field, double v) { return need(std::isfinite(v) && v > 0.0, field, "> 0", v); }
std::string need_latency(const char* field, double v) {
  return need(std::isfinite(v) && v >= 0.0 && v <= kMaxSensorLatency, field, "in [0, 1] s", v);
}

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

std::string check(const CameraParams& p) {
  std::string m;
  if (!(m = need_positive("rate", p.rate)).empty()) return m;
  if (!(m = need_latency("latency", p.latency)).empty()) return m;
  const PinholeIntrinsics& k = p.intrinsics;
  if (!(m = need_positive("intrinsics.fx", k.fx)).empty()) return m;
  if (!(m = need_positive("intrinsics.fy", k.fy)).empty()) return m;
  if (!(m = need(k.width >= 1, "intrinsics.width", ">= 1 px", k.width)).empty()) return m;
  if (!(m = need(k.height >= 1, "intrinsics.height", ">= 1 px", k.height)).empty()) return m;
  if (!(m = need(std::isfinite(k.cx) && k.cx >= 0.0 && k.cx <= k.width, "intrinsics.cx", "in [0, width]", k.cx)).empty())
    return m;
  if (!(m = need(std::isfinite(k.cy) && k.cy >= 0.0 && k.cy <= k.height, "intrinsics.cy", "in [0, height]", k.cy)).empty())
    return m;
  // A pinhole's field of view is below 180 deg by construction; a vanishing one sees nothing.
  const double hfov = k.horizontal_fov(), vfov = k.vertical_fov();
  if (!(hfov > 1e-6 && hfov < kPi)) return "expected a horizontal field of view in (0, 180) deg, got " + num(hfov * 180.0 / kPi) + " deg";
  if (!(vfov > 1e-6 && vfov < kPi)) return "expected a vertical field of view in (0, 180) deg, got " + num(vfov * 180.0 / kPi) + " deg";
  if (!finite3(p.p_BC)) return "expected a finite mount offset_B";
  if (!finite3(p.rpy_BC)) return "expected finite mount rpy";
  if (!(m = need_non_negative("min_range", p.min_range)).empty()) return m;
  if (!(m = need(std::isfinite(p.max_range) && p.max_range > p.min_range, "max_range", "> min_range", p.max_range)).empty())
    return m;
  if (!(m = need(std::isfinite(p.max_view_angle) && p.max_view_angle > 0.0 && p.max_view_angle < kHalfPi,
                 "max_view_angle", "in (0, pi/2) rad", p.max_view_angle)).empty())
    return m;
  if (!(m = need(std::isfinite(p.dropout_probability) && p.dropout_probability >= 0.0 && p.dropout_probability < 1.0,
                 "dropout_probability", "in [0, 1)", p.dropout_probability)).empty())
    return m;
  if (!(m = need_non_negative("noise.position_sigma0", p.position_sigma0)).empty()) return m;
  if (!(m = need_non_negative("noise.position_sigma_per_m", p.position_sigma_per_m)).empty()) return m;
  if (!(m = need_non_negative("noise.yaw_sigma0", p.yaw_sigma0)).empty()) return m;
  if (!(m = need_non_negative("noise.yaw_sigma_per_m", p.yaw_sigma_per_m)).empty()) return m;
  if (!finite3(p.position_bias)) return "expected a finite bias.position";
  if (!std::isfinite(p.yaw_bias)) return "expected a finite bias.yaw";
  return {};
}

std::string check(const ImuParams& p) {
  std::string m;
  if (!(m = need_positive("rate", p.rate)).empty()) return m;
  if (!(m = need_latency("latency", p.latency)).empty()) return m;
  if (!(m = need_non_negative("noise.roll_pitch_sigma", p.roll_pitch_sigma)).empty()) return m;
  if (!(m = need_non_negative("noise.yaw_sigma", p.yaw_sigma)).empty()) return m;
  if (!(m = need_non_negative("noise.gyro_sigma", p.gyro_sigma)).empty()) return m;
  if (!finite3(p.euler_bias)) return "expected a finite bias.euler";
  if (!finite3(p.gyro_bias)) return "expected a finite bias.gyro";
  return {};
}

std::string check(const PressureParams& p) {
  std::string m;
  if (!(m = need_positive("rate", p.rate)).empty()) return m;
  if (!(m = need_latency("latency", p.latency)).empty()) return m;
  if (!(m = need_non_negative("noise.depth_sigma", p.depth_sigma)).empty()) return m;
  if (!std::isfinite(p.depth_bias)) return "expected a finite bias.depth";
  return {};
}

void validate(const SensorConfig& c) {
  if (std::string m = check(c.camera); !m.empty()) throw std::invalid_argument("camera: " + m);
  if (std::string m = check(c.imu); !m.empty()) throw std::invalid_argument("imu: " + m);
  if (std::string m = check(c.pressure); !m.empty()) throw std::invalid_argument("pressure: " + m);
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
