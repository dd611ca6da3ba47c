// SPDX-License-Identifier: BSD-3-Clause
// Models of the onboard sensors of Sec. 5.1: the Raspberry Pi camera with AprilTag
// localisation, the LSM9DS1 IMU and the Bar30 pressure sensor. Each model is a parameter
// struct plus a pure function from the true state (already delayed by the sensor's latency)
// and a seeded Rng to one measurement; SensorSuite (sensor_suite.h) adds rates, latency and
// seeding. Units: SI, angles in rad; frames: inertial NED I, body B (forward-right-down).
//
// Camera model (docs/estimation.md):
//   * pinhole with intrinsics (fx, fy, cx, cy) [px] on a width x height image;
//   * mounted at p_BC in the body frame with mount angles rpy_BC (ZYX, the mount's x axis is the
//     optical axis; rpy_BC = 0 looks forward along body x); optical frame x right, y down,
//     z along the optical axis;
//   * a tag is detected when (1) its centre projects inside the image, (2) the camera-to-tag
//     distance d lies in [min_range, max_range], (3) the angle between the tag's face normal
//     and the line of sight from the tag to the camera is below max_view_angle, and (4) the
//     detection survives an independent dropout with probability dropout_probability;
//     occlusion by the robot or other tags is not modelled;
//   * each detection reports the robot pose (position of O and yaw) with independent Gaussian
//     errors per axis of standard deviation sigma_p(d) = position_sigma0 + position_sigma_per_m * d
//     and sigma_psi(d) = yaw_sigma0 + yaw_sigma_per_m * d, plus a constant bias.
// IMU: roll, pitch, yaw with Gaussian noise (roll_pitch_sigma, yaw_sigma) plus a constant bias
//   per angle; body rates with Gaussian noise gyro_sigma plus a constant bias per axis.
// Pressure sensor: depth with Gaussian noise depth_sigma plus a constant bias.
#pragma once

#include <Eigen/Core>
#include <string>

#include "glidetrack/estimation/measurements.h"
#include "glidetrack/estimation/tank.h"
#include "glidetrack/io/param_schema.h"
#include "glidetrack/model/state.h"
#include "glidetrack/util/random.h"

namespace glidetrack {

class ConfigNode;

/// Largest latency a sensor may have [s]: SensorSuite keeps 256 past states, so latencies up
/// to this need truth pushed at no more than 255 Hz.
inline constexpr double kMaxSensorLatency = 1.0;

// Each sensor setting's key in the sensor file, unit, range and meaning: the ParamSchema after
// its struct (docs/parameters.md).

/// Pinhole intrinsics; defaults are the calibration of the authors' field code (640 x 480).
struct PinholeIntrinsics {
  double fx = 608.14;
  double fy = 609.30;
  double cx = 322.16;
  double cy = 234.34;
  int width = 640;
  int height = 480;
  /// Full horizontal and vertical fields of view [rad] (55.5 deg x 43.0 deg for the defaults).
  double horizontal_fov() const;
  double vertical_fov() const;
};

template <>
struct ParamSchema<PinholeIntrinsics> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using K = PinholeIntrinsics;
    v.field(number("fx", &K::fx, "px", positive(), "focal length along the image x axis"));
    v.field(number("fy", &K::fy, "px", positive(), "focal length along the image y axis"));
    v.field(number("cx", &K::cx, "px", non_negative(), "principal point, at most width"));
    v.field(number("cy", &K::cy, "px", non_negative(), "principal point, at most height"));
    v.field(integer("width", &K::width, "px", in_closed(1.0, 100000.0), "image width"));
    v.field(integer("height", &K::height, "px", in_closed(1.0, 100000.0), "image height"));
    v.rule(
        "cx", "cx <= width", [](const K& k) { return k.cx <= k.width; },
        [](const K& k) {
          return "expected cx in [0, width = " + std::to_string(k.width) + "] px, got " + shortest_decimal(k.cx);
        });
    v.rule(
        "cy", "cy <= height", [](const K& k) { return k.cy <= k.height; },
        [](const K& k) {
          return "expected cy in [0, height = " + std::to_string(k.height) + "] px, got " + shortest_decimal(k.cy);
        });
    // A pinhole's field of view is below 180 deg by construction; a vanishing one sees nothing.
    v.rule(
        "", "a field of view above 0 each way",
        [](const K& k) { return k.horizontal_fov() > 1e-6 && k.vertical_fov() > 1e-6; },
        [](const K& k) {
          return "expected a field of view in (0, 180) deg, got " + shortest_decimal(k.horizontal_fov() * kDegPerRad) +
                 " x " + shortest_decimal(k.vertical_fov() * kDegPerRad) + " deg";
        });
  }

 private:
  static constexpr double kDegPerRad = 57.295779513082320876798;
};

struct CameraParams {
  double rate = 10.0;
  double latency = 0.1;
  PinholeIntrinsics intrinsics;
  Eigen::Vector3d p_BC{0.2, 0.0, 0.0};
  Eigen::Vector3d rpy_BC{0.0, 0.0, 0.0};
  double min_range = 0.1;
  double max_range = 4.0;
  double max_view_angle = 1.0471975511965976;  // 60 deg
  double dropout_probability = 0.1;
  double position_sigma0 = 0.01;
  double position_sigma_per_m = 0.015;
  double yaw_sigma0 = 0.0174532925199433;       // 1 deg
  double yaw_sigma_per_m = 0.0174532925199433;  // 1 deg per m
  Eigen::Vector3d position_bias{0.0, 0.0, 0.0};
  double yaw_bias = 0.0;

  double position_sigma(double range) const { return position_sigma0 + position_sigma_per_m * range; }
  double yaw_sigma(double range) const { return yaw_sigma0 + yaw_sigma_per_m * range; }
};

template <>
struct ParamSchema<CameraParams> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using P = CameraParams;
    v.field(number("rate", &P::rate, "Hz", positive(), "processed frames per second"));
    v.field(number("latency", &P::latency, "s", in_closed(0.0, kMaxSensorLatency),
                   "age of a frame's content when it arrives"));
    v.block(block("intrinsics", &P::intrinsics, "pinhole calibration"));
    v.field(vector3("mount.offset_B", "p_BC", &P::p_BC, "m", finite(), "camera centre in the body frame"));
    v.field(vector3("mount.rpy", "rpy_BC", &P::rpy_BC, "rad", finite(),
                    "ZYX mount angles relative to the body; 0 looks forward along body x"));
    v.field(number("min_range", &P::min_range, "m", non_negative(), "nearest camera-to-tag distance detected"));
    v.field(number("max_range", &P::max_range, "m", positive(),
                   "farthest camera-to-tag distance detected; above min_range"));
    v.field(number("max_view_angle", &P::max_view_angle, "rad", in_open(0.0, kHalfPi, "(0, pi/2)"),
                   "largest angle between the tag's normal and the line of sight"));
    v.field(number("dropout_probability", &P::dropout_probability, "1", in_closed_open(0.0, 1.0),
                   "each detection is lost independently with this probability"));
    v.field(number("noise.position_sigma0", "position_sigma0", &P::position_sigma0, "m", non_negative(),
                   "position sigma per axis at range 0: sigma(d) = sigma0 + per_m d"));
    v.field(number("noise.position_sigma_per_m", "position_sigma_per_m", &P::position_sigma_per_m, "m/m",
                   non_negative(), "growth of the position sigma with range"));
    v.field(number("noise.yaw_sigma0", "yaw_sigma0", &P::yaw_sigma0, "rad", non_negative(), "yaw sigma at range 0"));
    v.field(number("noise.yaw_sigma_per_m", "yaw_sigma_per_m", &P::yaw_sigma_per_m, "rad/m", non_negative(),
                   "growth of the yaw sigma with range"));
    v.field(
        vector3("bias.position", "position_bias", &P::position_bias, "m", finite(), "constant position bias, frame I"));
    v.field(number("bias.yaw", "yaw_bias", &P::yaw_bias, "rad", finite(), "constant yaw bias"));
    v.rule(
        "max_range", "max_range > min_range", [](const P& p) { return p.max_range > p.min_range; },
        [](const P& p) {
          return "expected max_range > min_range = " + shortest_decimal(p.min_range) + " m, got " +
                 shortest_decimal(p.max_range);
        });
  }

 private:
  static constexpr double kHalfPi = 1.57079632679489661923;
};

struct ImuParams {
  double rate = 50.0;
  double latency = 0.01;
  double roll_pitch_sigma = 0.0087266462599716;  // 0.5 deg
  double yaw_sigma = 0.0174532925199433;         // 1 deg
  double gyro_sigma = 0.005;
  Eigen::Vector3d euler_bias{0.0, 0.0, 0.0};
  Eigen::Vector3d gyro_bias{0.0, 0.0, 0.0};
};

template <>
struct ParamSchema<ImuParams> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using P = ImuParams;
    v.field(number("rate", &P::rate, "Hz", positive(), "samples per second"));
    v.field(number("latency", &P::latency, "s", in_closed(0.0, kMaxSensorLatency), "age of a sample when it arrives"));
    v.field(number("noise.roll_pitch_sigma", "roll_pitch_sigma", &P::roll_pitch_sigma, "rad", non_negative(),
                   "roll and pitch noise"));
    v.field(number("noise.yaw_sigma", "yaw_sigma", &P::yaw_sigma, "rad", non_negative(), "yaw noise"));
    v.field(number("noise.gyro_sigma", "gyro_sigma", &P::gyro_sigma, "rad/s", non_negative(), "body-rate noise"));
    v.field(vector3("bias.euler", "euler_bias", &P::euler_bias, "rad", finite(), "constant roll, pitch, yaw bias"));
    v.field(vector3("bias.gyro", "gyro_bias", &P::gyro_bias, "rad/s", finite(), "constant body-rate bias"));
  }
};

struct PressureParams {
  double rate = 20.0;
  double latency = 0.02;
  double depth_sigma = 0.002;
  double depth_bias = 0.0;
};

template <>
struct ParamSchema<PressureParams> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using P = PressureParams;
    v.field(number("rate", &P::rate, "Hz", positive(), "samples per second"));
    v.field(number("latency", &P::latency, "s", in_closed(0.0, kMaxSensorLatency), "age of a sample when it arrives"));
    v.field(number("noise.depth_sigma", "depth_sigma", &P::depth_sigma, "m", non_negative(), "depth noise"));
    v.field(number("bias.depth", "depth_bias", &P::depth_bias, "m", finite(), "constant depth bias"));
  }
};

struct SensorConfig {
  CameraParams camera;
  ImuParams imu;
  PressureParams pressure;

  /// The same configuration with every noise, bias and dropout set to zero (rates, latencies
  /// and geometry kept): for tests of the noise-free behaviour.
  SensorConfig noise_free() const;
};

/// A sensor file (config/sensors/default.yaml).
template <>
struct ParamSchema<SensorConfig> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using C = SensorConfig;
    v.block(block("camera", &C::camera, "the camera with AprilTag localisation (Raspberry Pi Camera V1)"));
    v.block(block("imu", &C::imu, "attitude and body rates (LSM9DS1)"));
    v.block(block("pressure", &C::pressure, "depth (BlueRobotics Bar30)"));
  }
};

/// Empty string if valid, else the first problem, "key: expected ..., got ...".
std::string check(const CameraParams& p);
std::string check(const ImuParams& p);
std::string check(const PressureParams& p);

/// Throws std::invalid_argument naming the sensor and the field of the first problem.
void validate(const SensorConfig& c);

/// Reads a sensor file (format: config/sensors/default.yaml). Throws ConfigError naming the
/// file, line and key of the first problem (missing or unknown key, negative or non-finite noise,
/// a camera that can see nothing, ...).
SensorConfig load_sensor_config(const std::string& path);
SensorConfig parse_sensor_config(const ConfigNode& root);

/// Pose of the camera's optical frame (x right, y down, z along the optical axis) in frame I.
struct CameraPose {
  Eigen::Vector3d p_IC = Eigen::Vector3d::Zero();      ///< optical centre [m]
  Eigen::Matrix3d R_IC = Eigen::Matrix3d::Identity();  ///< optical frame -> I
};
CameraPose camera_pose(const CameraParams& p, const Vector12& x);

/// Geometry of one tag as seen by the camera, before dropout and noise.
struct TagView {
  bool visible = false;   ///< all of conditions (1)-(3) above hold
  bool in_image = false;  ///< (1): centre in front of the camera and inside the image
  bool in_range = false;  ///< (2)
  bool facing = false;    ///< (3)
  double u = 0.0, v = 0.0;   ///< pixel coordinates of the centre [px] (valid when in front)
  double range = 0.0;        ///< [m]
  double view_angle = 0.0;   ///< angle between tag normal and line of sight [rad]
};
TagView view_tag(const CameraParams& p, const CameraPose& pose, const AprilTag& tag);

/// One camera frame from the (delayed) truth x, stamped t. Dropout draws come from `dropout`,
/// pose errors from `noise`, so the two can be varied independently. Allocates nothing.
void camera_frame(const CameraParams& p, const Tank& tank, const Vector12& x, double t, Rng& noise, Rng& dropout,
                  CameraFrame& out);

/// One IMU sample from the (delayed) truth x, stamped t. Allocates nothing.
void imu_sample(const ImuParams& p, const Vector12& x, double t, Rng& rng, ImuSample& out);

/// One depth sample from the (delayed) truth x, stamped t. Allocates nothing.
void depth_sample(const PressureParams& p, const Vector12& x, double t, Rng& rng, DepthSample& out);

}  // namespace glidetrack
