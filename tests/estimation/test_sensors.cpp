// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>

#include "glidetrack/estimation/sensor_models.h"
#include "glidetrack/estimation/sensor_suite.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/util/constants.h"
#include "pipeline_fixture.h"

using namespace glidetrack;
using glidetrack::test::default_sensors;
using glidetrack::test::kDeg;
using glidetrack::test::paper_tank;
using glidetrack::test::source_path;

namespace {

Vector12 pose(double x, double y, double z, double psi, double theta = 0.0) {
  Vector12 s = Vector12::Zero();
  s[kX] = x;
  s[kY] = y;
  s[kZ] = z;
  s[kTheta] = theta;
  s[kPsi] = psi;
  return s;
}

const AprilTag& tag_by_id(const Tank& tank, int id) {
  for (const AprilTag& t : tank.tags)
    if (t.id == id) return t;
  throw std::runtime_error("no tag " + std::to_string(id));
}

// Tag 4 of the paper tank sits at (2.3, 0, 0.6), the middle of the x_max wall.
constexpr int kTagAhead = 4;

struct Stats {
  double mean = 0.0, stddev = 0.0;
};
template <typename F>
Stats sample_stats(int n, F&& f) {
  double s = 0.0, s2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double v = f();
    s += v;
    s2 += v * v;
  }
  const double mean = s / n;
  return {mean, std::sqrt(std::max(0.0, s2 / n - mean * mean))};
}

}  // namespace

TEST(Camera, DefaultIntrinsicsGiveTheFieldOfViewOfThePiCamera) {
  const PinholeIntrinsics k;
  EXPECT_NEAR(k.horizontal_fov() / kDeg, 55.5, 0.1);
  EXPECT_NEAR(k.vertical_fov() / kDeg, 43.0, 0.1);
}

TEST(Camera, ATagStraightAheadProjectsOntoThePrincipalPoint) {
  // Given the robot level at the tag's depth, on the tank axis, facing the x_max wall
  const Tank tank = paper_tank();
  const CameraParams cam;
  const CameraPose p = camera_pose(cam, pose(0.0, 0.0, 0.6, 0.0));
  // When the tag ahead is viewed
  const TagView v = view_tag(cam, p, tag_by_id(tank, kTagAhead));
  // Then it is visible at the principal point, 2.1 m from the camera 0.2 m forward of O, face on
  EXPECT_TRUE(v.visible);
  EXPECT_NEAR(v.u, cam.intrinsics.cx, 1e-9);
  EXPECT_NEAR(v.v, cam.intrinsics.cy, 1e-9);
  EXPECT_NEAR(v.range, 2.1, 1e-12);
  EXPECT_NEAR(v.view_angle, 0.0, 1e-7);
}

TEST(Camera, ImageAxesFollowTheBodyRightAndDown) {
  // A tag to the right of the optical axis lands right of cx; one below lands below cy.
  const Tank tank = paper_tank();
  const CameraParams cam;
  const TagView right = view_tag(cam, camera_pose(cam, pose(0.0, -0.3, 0.6, 0.0)), tag_by_id(tank, kTagAhead));
  EXPECT_GT(right.u, cam.intrinsics.cx + 50.0);  // the robot moved left, so the tag is to its right
  const TagView below = view_tag(cam, camera_pose(cam, pose(0.0, 0.0, 0.45, 0.0)), tag_by_id(tank, kTagAhead));
  EXPECT_GT(below.v, cam.intrinsics.cy + 30.0);
}

TEST(Camera, SeesNothingBehindOutOfRangeOrAtAGrazingAngle) {
  const Tank tank = paper_tank();
  CameraParams cam;
  // Facing away from the tag
  EXPECT_FALSE(view_tag(cam, camera_pose(cam, pose(0.0, 0.0, 0.6, kPi)), tag_by_id(tank, kTagAhead)).in_image);
  // Beyond max_range
  cam.max_range = 1.5;
  const TagView far = view_tag(cam, camera_pose(cam, pose(0.0, 0.0, 0.6, 0.0)), tag_by_id(tank, kTagAhead));
  EXPECT_TRUE(far.in_image);
  EXPECT_FALSE(far.in_range);
  EXPECT_FALSE(far.visible);
  // Tag 9 at (1.725, 1.55, 0.3) on the y_max wall, seen almost edge-on from along that wall
  cam = CameraParams{};
  const TagView grazing = view_tag(cam, camera_pose(cam, pose(-1.0, 1.4, 0.3, 0.0)), tag_by_id(tank, 9));
  EXPECT_TRUE(grazing.in_image);
  EXPECT_TRUE(grazing.in_range);
  EXPECT_GT(grazing.view_angle, 80.0 * kDeg);
  EXPECT_FALSE(grazing.facing);
  EXPECT_FALSE(grazing.visible);
}

TEST(Camera, AMountPitchedDownNinetyDegreesSeesNoWallTag) {
  const Tank tank = paper_tank();
  CameraParams cam;
  cam.rpy_BC << 0.0, -90.0 * kDeg, 0.0;  // pitched down by 90 deg: the optical axis points to the floor
  Rng noise(1), drop(2);
  CameraFrame f;
  camera_frame(cam, tank, pose(0.0, 0.0, 0.6, 0.0), 0.0, noise, drop, f);
  EXPECT_TRUE(f.valid);
  EXPECT_EQ(f.count, 0);
}

TEST(Camera, KeepsTheNearestFixesSortedByRange) {
  const Tank tank = paper_tank();
  CameraParams cam = default_sensors().noise_free().camera;
  cam.max_view_angle = 89.0 * kDeg;
  Rng noise(1), drop(2);
  CameraFrame f;
  camera_frame(cam, tank, pose(-1.0, 0.0, 0.6, 0.0), 0.0, noise, drop, f);
  ASSERT_GE(f.count, 3);
  for (int i = 1; i < f.count; ++i) EXPECT_LE(f.fixes[i - 1].range, f.fixes[i].range);
  // Noise-free fixes report the true pose
  for (int i = 0; i < f.count; ++i) {
    EXPECT_LT((f.fixes[i].p_I - Eigen::Vector3d(-1.0, 0.0, 0.6)).norm(), 1e-15);
    EXPECT_EQ(f.fixes[i].psi, 0.0);
  }
}

TEST(Camera, PositionAndYawNoiseGrowWithRangeAsSigma0PlusKd) {
  // Given the default noise model and the robot at two distances from the tag ahead
  const Tank tank = paper_tank();
  CameraParams cam;
  cam.dropout_probability = 0.0;
  cam.max_view_angle = 5.0 * kDeg;  // only the tag on the axis
  Rng noise(11), drop(12);
  for (double x : {1.1, -0.9}) {
    const Vector12 s = pose(x, 0.0, 0.6, 0.0);
    const double d = 2.3 - (x + 0.2);
    CameraFrame f;
    // When many frames are taken
    const Stats ex = sample_stats(20000, [&] {
      camera_frame(cam, tank, s, 0.0, noise, drop, f);
      EXPECT_EQ(f.count, 1);
      return f.fixes[0].p_I.x() - x;
    });
    const Stats ey = sample_stats(20000, [&] {
      camera_frame(cam, tank, s, 0.0, noise, drop, f);
      return f.fixes[0].psi;
    });
    // Then the spreads match sigma0 + k d within 3 %, and the errors are unbiased
    EXPECT_NEAR(ex.stddev, cam.position_sigma0 + cam.position_sigma_per_m * d, 0.03 * cam.position_sigma(d)) << d;
    EXPECT_NEAR(ey.stddev, cam.yaw_sigma0 + cam.yaw_sigma_per_m * d, 0.03 * cam.yaw_sigma(d)) << d;
    EXPECT_NEAR(ex.mean, 0.0, 4.0 * cam.position_sigma(d) / std::sqrt(20000.0));
  }
}

TEST(Camera, DropoutRemovesTheConfiguredFractionAndBiasShiftsTheMean) {
  const Tank tank = paper_tank();
  CameraParams cam;
  cam.dropout_probability = 0.3;
  cam.max_view_angle = 5.0 * kDeg;
  cam.position_bias << 0.05, -0.02, 0.01;
  cam.yaw_bias = 2.0 * kDeg;
  Rng noise(3), drop(4);
  CameraFrame f;
  int seen = 0;
  const int n = 20000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double yaw_sum = 0.0;
  for (int i = 0; i < n; ++i) {
    camera_frame(cam, tank, pose(0.0, 0.0, 0.6, 0.0), 0.0, noise, drop, f);
    if (f.count == 1) {
      ++seen;
      sum += f.fixes[0].p_I - Eigen::Vector3d(0.0, 0.0, 0.6);
      yaw_sum += f.fixes[0].psi;
    }
  }
  EXPECT_NEAR(static_cast<double>(seen) / n, 0.7, 0.015);
  EXPECT_LT((sum / seen - cam.position_bias).norm(), 0.002);
  EXPECT_NEAR(yaw_sum / seen, cam.yaw_bias, 0.002);
}

TEST(Imu, ReportsTheTrueAttitudeWithItsBiasAndNoise) {
  ImuParams p;
  p.euler_bias << 0.01, -0.02, 0.05;
  p.gyro_bias << 0.001, 0.002, -0.003;
  Rng rng(5);
  Vector12 s = pose(0, 0, 0.5, 1.0, -0.3);
  s[kPhi] = 0.1;
  s.segment<3>(kW1) << 0.01, -0.02, 0.03;
  ImuSample m;
  const int n = 20000;
  Eigen::Vector3d e_sum = Eigen::Vector3d::Zero(), e2 = Eigen::Vector3d::Zero(), w_sum = Eigen::Vector3d::Zero();
  double w2 = 0.0;
  for (int i = 0; i < n; ++i) {
    imu_sample(p, s, 0.0, rng, m);
    const Eigen::Vector3d e = m.euler - s.segment<3>(kPhi) - p.euler_bias;
    e_sum += e;
    e2 += e.cwiseProduct(e);
    const Eigen::Vector3d w = m.w_B - s.segment<3>(kW1) - p.gyro_bias;
    w_sum += w;
    w2 += w.squaredNorm();
  }
  EXPECT_LT((e_sum / n).norm(), 5e-4);
  EXPECT_LT((w_sum / n).norm(), 2e-4);
  EXPECT_NEAR(std::sqrt(e2[0] / n), p.roll_pitch_sigma, 0.03 * p.roll_pitch_sigma);
  EXPECT_NEAR(std::sqrt(e2[2] / n), p.yaw_sigma, 0.03 * p.yaw_sigma);
  EXPECT_NEAR(std::sqrt(w2 / (3 * n)), p.gyro_sigma, 0.03 * p.gyro_sigma);
}

TEST(Imu, YawIsWrappedIntoMinusPiPi) {
  ImuParams p;
  p.yaw_sigma = 0.0;
  p.euler_bias << 0.0, 0.0, 0.2;
  Rng rng(5);
  ImuSample m;
  imu_sample(p, pose(0, 0, 0, 3.1), 0.0, rng, m);
  EXPECT_NEAR(m.euler[2], 3.3 - 2.0 * kPi, 1e-12);
}

TEST(Pressure, ReportsDepthWithBiasAndNoise) {
  PressureParams p;
  p.depth_bias = 0.01;
  Rng rng(6);
  DepthSample m;
  const Stats s = sample_stats(20000, [&] {
    depth_sample(p, pose(0, 0, 0.7, 0), 0.0, rng, m);
    return m.z - 0.7;
  });
  EXPECT_NEAR(s.mean, 0.01, 1e-4);
  EXPECT_NEAR(s.stddev, p.depth_sigma, 0.03 * p.depth_sigma);
}

TEST(SensorSuite, EachStreamDeliversAtItsOwnRate) {
  // Given the default rates (camera 10 Hz, IMU 50 Hz, pressure 20 Hz) and calls at 100 Hz for 10 s
  SensorSuite suite(default_sensors(), paper_tank(), 1);
  int n_cam = 0, n_imu = 0, n_depth = 0;
  for (int k = 0; k <= 1000; ++k) {
    const MeasurementBundle& y = suite.sample(0.01 * k, pose(0, 0, 0.6, 0));
    n_cam += y.camera.valid;
    n_imu += y.imu.valid;
    n_depth += y.depth.valid;
  }
  // Then each delivers rate * 10 s samples plus the one at t = 0
  EXPECT_EQ(n_cam, 101);
  EXPECT_EQ(n_imu, 501);
  EXPECT_EQ(n_depth, 201);
}

TEST(SensorSuite, AStreamFasterThanTheCallsDeliversItsNewestSample) {
  SensorSuite suite(default_sensors(), paper_tank(), 1);
  for (int k = 0; k <= 50; ++k) {
    const MeasurementBundle& y = suite.sample(0.1 * k, pose(0, 0, 0.6, 0));
    ASSERT_TRUE(y.imu.valid);
    EXPECT_NEAR(y.imu.t, 0.1 * k, 1e-12);
  }
}

TEST(SensorSuite, AMeasurementStampedTReflectsTheTruthAtTMinusLatency) {
  // Given noise-free sensors and a robot sinking at 0.1 m/s and turning at 0.2 rad/s
  SensorConfig c = default_sensors().noise_free();
  c.pressure.latency = 0.25;
  c.imu.latency = 0.13;
  SensorSuite suite(c, paper_tank(), 1);
  for (int k = 0; k <= 300; ++k) {
    const double t = 0.01 * k;
    const MeasurementBundle& y = suite.sample(t, pose(0, 0, 0.1 + 0.1 * t, wrap_angle(3.0 + 0.2 * t)));
    // Then depth and yaw are those of t - latency (interpolated exactly, across the yaw wrap)
    if (y.depth.valid && y.depth.t >= 0.25) {
      EXPECT_NEAR(y.depth.z, 0.1 + 0.1 * (y.depth.t - 0.25), 1e-12);
    }
    if (y.imu.valid && y.imu.t >= 0.13) {
      EXPECT_NEAR(wrap_angle(y.imu.euler[2] - (3.0 + 0.2 * (y.imu.t - 0.13))), 0.0, 1e-9);
    }
  }
  // And the first samples, older than the history, used the oldest state
  EXPECT_GT(suite.history_clamped(), 0);
}

TEST(SensorSuite, SameSeedGivesIdenticalMeasurementsAndOtherSeedsDiffer) {
  SensorSuite a(default_sensors(), paper_tank(), 42), b(default_sensors(), paper_tank(), 42),
      c(default_sensors(), paper_tank(), 43);
  bool any_difference = false;
  for (int k = 0; k <= 200; ++k) {
    const Vector12 s = pose(-1.0 + 0.005 * k, 0.1, 0.6, 0.05);
    const MeasurementBundle ya = a.sample(0.05 * k, s), yb = b.sample(0.05 * k, s), yc = c.sample(0.05 * k, s);
    ASSERT_EQ(ya.camera.count, yb.camera.count);
    for (int i = 0; i < ya.camera.count; ++i) {
      EXPECT_EQ(ya.camera.fixes[i].p_I, yb.camera.fixes[i].p_I);
      EXPECT_EQ(ya.camera.fixes[i].psi, yb.camera.fixes[i].psi);
    }
    EXPECT_EQ(ya.imu.euler, yb.imu.euler);
    EXPECT_EQ(ya.depth.z, yb.depth.z);
    if (ya.depth.valid && ya.depth.z != yc.depth.z) any_difference = true;
  }
  EXPECT_TRUE(any_difference);
}

TEST(SensorSuite, ChangingTheCameraLeavesTheImuStreamUntouched) {
  SensorConfig c1 = default_sensors(), c2 = default_sensors();
  c2.camera.dropout_probability = 0.5;
  c2.camera.position_sigma0 = 0.1;
  SensorSuite a(c1, paper_tank(), 9), b(c2, paper_tank(), 9);
  for (int k = 0; k <= 100; ++k) {
    const Vector12 s = pose(0.0, 0.0, 0.6, 0.0);
    const MeasurementBundle ya = a.sample(0.1 * k, s), yb = b.sample(0.1 * k, s);
    EXPECT_EQ(ya.imu.euler, yb.imu.euler);
    EXPECT_EQ(ya.imu.w_B, yb.imu.w_B);
    EXPECT_EQ(ya.depth.z, yb.depth.z);
  }
}

TEST(SensorSuite, ResetReplaysTheSameRun) {
  SensorSuite a(default_sensors(), paper_tank(), 5);
  std::vector<double> first;
  for (int k = 0; k <= 50; ++k) first.push_back(a.sample(0.1 * k, pose(0, 0, 0.6, 0)).depth.z);
  a.reset(5);
  for (int k = 0; k <= 50; ++k) EXPECT_EQ(a.sample(0.1 * k, pose(0, 0, 0.6, 0)).depth.z, first[k]);
}

// ---- configuration ----

namespace {

std::string default_text() {
  std::FILE* f = std::fopen(source_path("config/sensors/default.yaml").c_str(), "rb");
  std::string s;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) s.append(buf, n);
  std::fclose(f);
  return s;
}

// The default file with the first occurrence of `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string s = default_text();
  const std::size_t at = s.find(from);
  if (at == std::string::npos) throw std::runtime_error("no '" + from + "' in default.yaml");
  return s.replace(at, from.size(), to);
}

std::string config_error_key(const std::string& text) {
  try {
    parse_sensor_config(ConfigNode::parse(text, "sensors.yaml"));
  } catch (const ConfigError& e) {
    return e.key_path();
  }
  return "(no error)";
}

}  // namespace

TEST(SensorConfigFile, DefaultFileEqualsTheCodeDefaults) {
  const SensorConfig f = default_sensors(), d;
  EXPECT_EQ(f.camera.rate, d.camera.rate);
  EXPECT_EQ(f.camera.latency, d.camera.latency);
  EXPECT_EQ(f.camera.intrinsics.fx, d.camera.intrinsics.fx);
  EXPECT_EQ(f.camera.intrinsics.fy, d.camera.intrinsics.fy);
  EXPECT_EQ(f.camera.intrinsics.cx, d.camera.intrinsics.cx);
  EXPECT_EQ(f.camera.intrinsics.cy, d.camera.intrinsics.cy);
  EXPECT_EQ(f.camera.intrinsics.width, d.camera.intrinsics.width);
  EXPECT_EQ(f.camera.intrinsics.height, d.camera.intrinsics.height);
  EXPECT_EQ(f.camera.p_BC, d.camera.p_BC);
  EXPECT_EQ(f.camera.rpy_BC, d.camera.rpy_BC);
  EXPECT_EQ(f.camera.min_range, d.camera.min_range);
  EXPECT_EQ(f.camera.max_range, d.camera.max_range);
  EXPECT_EQ(f.camera.max_view_angle, d.camera.max_view_angle);
  EXPECT_EQ(f.camera.dropout_probability, d.camera.dropout_probability);
  EXPECT_EQ(f.camera.position_sigma0, d.camera.position_sigma0);
  EXPECT_EQ(f.camera.position_sigma_per_m, d.camera.position_sigma_per_m);
  EXPECT_EQ(f.camera.yaw_sigma0, d.camera.yaw_sigma0);
  EXPECT_EQ(f.camera.yaw_sigma_per_m, d.camera.yaw_sigma_per_m);
  EXPECT_EQ(f.camera.position_bias, d.camera.position_bias);
  EXPECT_EQ(f.camera.yaw_bias, d.camera.yaw_bias);
  EXPECT_EQ(f.imu.rate, d.imu.rate);
  EXPECT_EQ(f.imu.latency, d.imu.latency);
  EXPECT_EQ(f.imu.roll_pitch_sigma, d.imu.roll_pitch_sigma);
  EXPECT_EQ(f.imu.yaw_sigma, d.imu.yaw_sigma);
  EXPECT_EQ(f.imu.gyro_sigma, d.imu.gyro_sigma);
  EXPECT_EQ(f.imu.euler_bias, d.imu.euler_bias);
  EXPECT_EQ(f.imu.gyro_bias, d.imu.gyro_bias);
  EXPECT_EQ(f.pressure.rate, d.pressure.rate);
  EXPECT_EQ(f.pressure.latency, d.pressure.latency);
  EXPECT_EQ(f.pressure.depth_sigma, d.pressure.depth_sigma);
  EXPECT_EQ(f.pressure.depth_bias, d.pressure.depth_bias);
}

TEST(SensorConfigFile, RejectsNegativeOrNonFiniteNoise) {
  EXPECT_EQ(config_error_key(edited("position_sigma0: 0.01", "position_sigma0: -0.01")), "camera.noise.position_sigma0");
  EXPECT_EQ(config_error_key(edited("gyro_sigma: 0.005", "gyro_sigma: .nan")), "imu.noise.gyro_sigma");
  EXPECT_EQ(config_error_key(edited("depth_sigma: 0.002", "depth_sigma: .inf")), "pressure.noise.depth_sigma");
  EXPECT_EQ(config_error_key(edited("yaw: 0.0", "yaw: .nan")), "camera.bias.yaw");
}

TEST(SensorConfigFile, RejectsACameraThatCanSeeNothing) {
  EXPECT_EQ(config_error_key(edited("max_range: 4.0", "max_range: 0")), "camera.max_range");
  EXPECT_EQ(config_error_key(edited("max_range: 4.0", "max_range: 0.05")), "camera.max_range");  // below min_range
  EXPECT_EQ(config_error_key(edited("max_view_angle: 1.0471975511965976", "max_view_angle: 0")),
            "camera.max_view_angle");
  EXPECT_EQ(config_error_key(edited("max_view_angle: 1.0471975511965976", "max_view_angle: 2.0")),
            "camera.max_view_angle");
  EXPECT_EQ(config_error_key(edited("fx: 608.14", "fx: 0")), "camera.intrinsics.fx");
  EXPECT_EQ(config_error_key(edited("width: 640", "width: 0")), "camera.intrinsics.width");
  EXPECT_EQ(config_error_key(edited("cx: 322.16", "cx: 700")), "camera.intrinsics.cx");
  // A focal length so long that the field of view vanishes
  EXPECT_EQ(config_error_key(edited("fx: 608.14", "fx: 1.0e12")), "camera.intrinsics");
  EXPECT_EQ(config_error_key(edited("dropout_probability: 0.1", "dropout_probability: 1.0")),
            "camera.dropout_probability");
}

TEST(SensorConfigFile, RejectsBadTimingUnknownAndMissingKeys) {
  EXPECT_EQ(config_error_key(edited("rate: 10.0", "rate: 0")), "camera.rate");
  EXPECT_EQ(config_error_key(edited("latency: 0.01", "latency: -0.01")), "imu.latency");
  EXPECT_EQ(config_error_key(edited("latency: 0.02", "latency: 5")), "pressure.latency");
  EXPECT_EQ(config_error_key(edited("  rate: 20.0", "  rate: 20.0\n  colour: blue")), "pressure.colour");
  EXPECT_EQ(config_error_key(edited("    depth: 0.0", "    dept: 0.0")), "pressure.bias.depth");
}

TEST(SensorConfigValidate, RejectsInvalidParametersBuiltInCode) {
  SensorConfig c;
  EXPECT_NO_THROW(validate(c));
  c.camera.intrinsics.fx = 1e12;
  EXPECT_THROW(validate(c), std::invalid_argument);
  c = SensorConfig{};
  c.imu.yaw_sigma = -1.0;
  EXPECT_THROW(validate(c), std::invalid_argument);
  c = SensorConfig{};
  c.pressure.rate = std::nan("");
  EXPECT_THROW(validate(c), std::invalid_argument);
  c = SensorConfig{};
  c.camera.max_range = 0.0;
  EXPECT_THROW(SensorSuite(c, paper_tank(), 1), std::invalid_argument);
}
