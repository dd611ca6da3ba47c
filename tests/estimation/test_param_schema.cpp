// SPDX-License-Identifier: BSD-3-Clause
// The estimator's and the sensors' settings are declared once (ParamSchema in estimation/*.h),
// and the file readers, check() and validate() all follow that declaration.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "glidetrack/estimation/estimator.h"
#include "glidetrack/estimation/sensor_models.h"
#include "glidetrack/io/config_reader.h"
#include "support/param_schema_checks.h"

using namespace glidetrack;

namespace {

const test::ParamFile kEstimatorFile{
    "", 0, "", [](const std::string& t) { parse_estimator_params(ConfigNode::parse(t, "estimator.yaml")); }};
const test::ParamFile kSensorFile{
    "", 0, "", [](const std::string& t) { parse_sensor_config(ConfigNode::parse(t, "sensors.yaml")); }};

EstimatorParams of_kind(EstimatorKind kind) {
  EstimatorParams p;
  p.kind = kind;
  return p;
}

template <class S>
void expect_same_settings(const S& got, const S& want) {
  const std::vector<ParamRow> a = param_rows(got), b = param_rows(want);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].value, b[i].value) << b[i].key;
}

}  // namespace

TEST(EstimationSchema, EveryMemberOfEveryEstimatorAndSensorStructIsDeclared) {
  test::expect_every_member_declared<TagKalmanParams>("TagKalmanParams");
  test::expect_every_member_declared<VelocityObserverParams>("VelocityObserverParams");
  test::expect_every_member_declared<ModelEkfParams>("ModelEkfParams");
  test::expect_every_member_declared<EstimatorParams>("EstimatorParams");
  test::expect_every_member_declared<PinholeIntrinsics>("PinholeIntrinsics");
  test::expect_every_member_declared<CameraParams>("CameraParams");
  test::expect_every_member_declared<ImuParams>("ImuParams");
  test::expect_every_member_declared<PressureParams>("PressureParams");
  test::expect_every_member_declared<SensorConfig>("SensorConfig");
  static_assert(test::member_count<ModelEkfParams>() == 25);
  static_assert(test::member_count<CameraParams>() == 15);
}

TEST(EstimationSchema, TheDefaultsAreValidAndAreWhatAFileWithoutOptionalKeysGets) {
  for (EstimatorKind kind : {EstimatorKind::kPaper, EstimatorKind::kModelEkf}) {
    // Given the struct's defaults for each pipeline, valid by the schema
    const EstimatorParams defaults = of_kind(kind);
    EXPECT_EQ(check(defaults), "");
    // When a file of its required keys, at the defaults, is read, then it gives the defaults
    test::ParamYaml y = test::ParamYaml::of(defaults, true);
    if (kind == EstimatorKind::kModelEkf) y.set("type", "model_ekf");  // not the struct's default kind
    expect_same_settings(parse_estimator_params(ConfigNode::parse(y.text(), "estimator.yaml")), defaults);
  }
  const SensorConfig sensors;
  EXPECT_EQ(check_params(sensors), "");
  test::ParamYaml y = test::ParamYaml::of(sensors, true);
  expect_same_settings(parse_sensor_config(ConfigNode::parse(y.text(), "sensors.yaml")), sensors);
}

TEST(EstimationSchema, EachRangeEndIsRefusedOrAcceptedExactlyByTheReaderAndByCheck) {
  int tried = test::expect_exact_range_ends(of_kind(EstimatorKind::kPaper), kEstimatorFile);
  tried += test::expect_exact_range_ends(of_kind(EstimatorKind::kModelEkf), kEstimatorFile);
  tried += test::expect_exact_range_ends(SensorConfig{}, kSensorFile);
  EXPECT_GT(tried, 200);
}

TEST(EstimationSchema, ABlockOfTheOtherPipelineIsRefused) {
  // Given the EKF file with the paper pipeline's filter added
  const std::string ekf = test::ParamYaml::of(of_kind(EstimatorKind::kModelEkf)).text();
  const std::string paper_filter = "kalman_filter:\n  tag_gate: 18.47\n";
  try {
    parse_estimator_params(ConfigNode::parse(ekf + paper_filter, "estimator.yaml"));
    ADD_FAILURE() << "read a kalman_filter with type: model_ekf";
  } catch (const ConfigError& e) {
    // Then the reader names it and says which type reads it
    EXPECT_EQ(e.key_path(), "kalman_filter");
    EXPECT_NE(e.expectation().find("type: paper"), std::string::npos) << e.what();
  }
}

TEST(EstimationSchema, ValidateAndCheckNameTheSensorAndTheKey) {
  SensorConfig c;
  c.imu.latency = 1.5;
  try {
    validate(c);
    ADD_FAILURE() << "validate accepted an IMU latency of 1.5 s";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "sensors: imu.latency: expected a number in [0, 1] [s], got 1.5");
  }
  CameraParams cam;
  cam.intrinsics.cx = 700.0;
  EXPECT_EQ(check(cam), "intrinsics.cx: expected cx in [0, width = 640] px, got 700");
  EstimatorParams p;
  p.ekf.substeps = 0;
  EXPECT_EQ(check(p), "model_ekf.substeps: expected an integer in [1, 100], got 0");
}

TEST(EstimationSchema, EveryShippedEstimatorAndSensorFileReads) {
  const std::filesystem::path dir = std::filesystem::path(GLIDETRACK_SOURCE_DIR) / "config/sensors";
  EXPECT_EQ(load_estimator_params((dir / "estimator.yaml").string()).kind, EstimatorKind::kPaper);
  EXPECT_EQ(load_estimator_params((dir / "estimator_ekf.yaml").string()).kind, EstimatorKind::kModelEkf);
  EXPECT_NO_THROW(validate(load_sensor_config((dir / "default.yaml").string())));
}
