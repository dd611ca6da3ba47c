// SPDX-License-Identifier: BSD-3-Clause
// The model EKF (model_ekf.h) on the real plant: the open-loop yo-yo spiral of
// pipeline_fixture.h, and a small loop with a water current. Measured figures are printed as
// "[figure]" lines; docs/estimation.md quotes them.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>

#include "glidetrack/integration/plant_step.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/util/random.h"
#include "pipeline_fixture.h"

using namespace glidetrack;
using namespace glidetrack::test;

namespace {

// RMS error of each element of Eq. (1) over a run (angles wrapped), from t0 on.
Vector12 rms_errors(const std::vector<PipelineSample>& run, double t0 = 0.0) {
  Vector12 s = Vector12::Zero();
  int n = 0;
  for (const PipelineSample& p : run) {
    if (p.t < t0) continue;
    Vector12 e = p.est.x.x - p.truth;
    for (int a = kPhi; a <= kPsi; ++a) e[a] = wrap_angle(e[a]);
    s += e.cwiseAbs2();
    ++n;
  }
  return (s / std::max(n, 1)).cwiseSqrt();
}

}  // namespace

TEST(ModelEkf, NoiseFreeOnTheModelPlantItStaysOnTheTruth) {
  // Given noise-free sensors and the plant's own model, started on the truth
  PipelineOptions o;
  o.sensors = default_sensors().noise_free();
  o.estimator = ekf_estimator();
  const Vector12 e = rms_errors(run_pipeline(o));
  // Then only discretisation and the sensors' latencies separate estimate and truth
  EXPECT_LT(e.head<3>().norm(), 0.01);
  EXPECT_LT(e.segment<3>(kPhi).norm(), 0.2 * kDeg);
  EXPECT_LT(e.segment<3>(kV1).norm(), 5e-4);
  EXPECT_LT(e.segment<3>(kW1).norm(), 2e-3);
}

TEST(ModelEkf, WithTheDefaultSensorsItBeatsThePaperPipelineOnPositionAttitudeAndRates) {
  // Given the same plant, sensors and seed for both pipelines
  PipelineOptions o;
  const Vector12 paper = rms_errors(run_pipeline(o), 10.0);
  o.estimator = ekf_estimator();
  const Vector12 ekf = rms_errors(run_pipeline(o), 10.0);
  std::printf("[figure] yo-yo spiral, RMS error paper / EKF: psi %.2f / %.2f deg, theta %.2f / %.2f deg, "
              "w3 %.4f / %.4f rad/s, |v| %.2f / %.2f mm/s, |p| %.3f / %.3f m\n",
              paper[kPsi] / kDeg, ekf[kPsi] / kDeg, paper[kTheta] / kDeg, ekf[kTheta] / kDeg, paper[kW3], ekf[kW3],
              1e3 * paper.segment<3>(kV1).norm(), 1e3 * ekf.segment<3>(kV1).norm(), paper.head<3>().norm(),
              ekf.head<3>().norm());
  // Then the model smooths what the paper's pipeline passes on raw: attitude, rates, yaw, and
  // the position between fixes; the velocity, from the same model, is as good
  for (int s : {kPhi, kTheta, kPsi, kW1, kW2, kW3}) EXPECT_LT(ekf[s], 0.5 * paper[s]) << kStateNames[s];
  EXPECT_LT(ekf.head<3>().norm(), 0.5 * paper.head<3>().norm());
  EXPECT_LT(ekf.segment<3>(kV1).norm(), 1.25 * paper.segment<3>(kV1).norm());
}

TEST(ModelEkf, LearnsTheDragAndLiftOffsetsOfAMismatchedModel) {
  // Given a model whose drag is 1/1.2 and lift slope 1/0.8 of the plant's, on the yo-yo spiral
  VehicleParams wrong = miniglider_params();
  wrong.hydro.C_D0 /= 1.2;
  wrong.hydro.C_L_alpha /= 0.8;
  const GliderModel plant(miniglider_params());
  const YoYoSpiral spiral;
  SensorSuite sensors(default_sensors(), paper_tank(), 7);
  ModelEkfEstimator est(GliderModel(wrong), ekf_estimator());
  Vector12 x = spiral.initial_state(plant);
  Vector13 xq = plant_state(x);
  State s0;
  s0.x = x;
  est.reset(s0);
  // When it runs for 600 s
  for (int k = 0; k <= 6000; ++k) {
    const double t = 0.1 * k;
    est.update(sensors.sample(t, x), spiral.at(t), k == 0 ? 0.0 : 0.1);
    const Input u = spiral.at(t);
    for (int i = 0; i < 10; ++i) rk4_plant_step(plant, u, xq, 0.01);
    x = euler_state(xq, x);
  }
  const EkfVector& s = est.filter().x();
  const double dCD = miniglider_params().hydro.C_D0 - wrong.hydro.C_D0;
  const double dCL = miniglider_params().hydro.C_L_alpha - wrong.hydro.C_L_alpha;
  std::printf("[figure] offsets learnt over 600 s: dC_D0 %.3f (true %.3f), dC_L_alpha %.2f (true %.2f)\n",
              s[kEkfDragOffset], dCD, s[kEkfLiftSlopeOffset], dCL);
  // Then its drag and lift offsets have moved most of the way to the plant's
  EXPECT_NEAR(s[kEkfDragOffset], dCD, 0.3 * std::abs(dCD));
  EXPECT_NEAR(s[kEkfLiftSlopeOffset], dCL, 0.3 * std::abs(dCL));
}

TEST(ModelEkf, EstimatesAConstantWaterCurrentWhileTagsAreSeen) {
  // Given a 5 mm/s current along x and 2 mm/s along -y acting on the plant
  const GliderModel plant(miniglider_params());
  const Eigen::Vector3d current(0.005, -0.002, 0.0);
  const YoYoSpiral spiral;
  SensorSuite sensors(default_sensors(), paper_tank(), 3);
  ModelEkfEstimator est(plant, ekf_estimator());
  Vector12 x = spiral.initial_state(plant);
  Vector13 xq = plant_state(x);
  State s0;
  s0.x = x;
  est.reset(s0);
  double s2 = 0.0;
  int n = 0;
  for (int k = 0; k <= 3000; ++k) {
    const double t = 0.1 * k;
    const Estimate& e = est.update(sensors.sample(t, x), spiral.at(t), k == 0 ? 0.0 : 0.1);
    if (t >= 100.0) {
      s2 += (e.current_I - current).head<2>().squaredNorm();
      ++n;
    }
    const Input u = spiral.at(t);
    for (int i = 0; i < 10; ++i) rk4_plant_step(plant, u, current, xq, 0.01);
    x = euler_state(xq, x);
  }
  const double rms = std::sqrt(s2 / n);
  std::printf("[figure] constant current (5, -2) mm/s: RMS estimate error from 100 s to 300 s %.2f mm/s\n", 1e3 * rms);
  // Then the estimate holds it to a fraction of its 5.4 mm/s size
  EXPECT_LT(rms, 0.0015);
}

TEST(ModelEkf, CovarianceStaysSymmetricPositiveDefinite) {
  const GliderModel model(miniglider_params());
  ModelEkf ekf(model, ModelEkfParams{});
  const YoYoSpiral spiral;
  ekf.reset(spiral.initial_state(model));
  Rng rng(11);
  for (int k = 0; k < 3000; ++k) {
    ekf.predict(spiral.at(0.1 * k), 0.1);
    if (k % 3 == 0) ekf.update_depth(ekf.x()[kZ] + 0.01 * rng.normal());
    if (k % 2 == 0)
      ekf.update_imu(ekf.x().segment<3>(kPhi) + 0.01 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()),
                     ekf.x().segment<3>(kW1));
    if (k % 5 == 0) {
      CameraFrame f;
      f.valid = true;
      f.count = 2;
      for (int i = 0; i < 2; ++i) {
        f.fixes[static_cast<std::size_t>(i)].p_I = ekf.x().head<3>() + 0.03 * Eigen::Vector3d::Constant(rng.normal());
        f.fixes[static_cast<std::size_t>(i)].psi = ekf.x()[kPsi] + 0.02 * rng.normal();
        f.fixes[static_cast<std::size_t>(i)].range = 1.0 + i;
      }
      int gated = 0, nonfinite = 0;
      ekf.update_tags(f, gated, nonfinite);
    }
    const EkfMatrix& P = ekf.P();
    ASSERT_LT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-12 * P.cwiseAbs().maxCoeff()) << k;
    ASSERT_GT(Eigen::SelfAdjointEigenSolver<EkfMatrix>(P).eigenvalues().minCoeff(), 0.0) << k;
  }
}

TEST(ModelEkf, GatesAnOutlierFixAndRejectsNonFiniteMeasurements) {
  const GliderModel model(miniglider_params());
  ModelEkf ekf(model, ModelEkfParams{});
  const YoYoSpiral spiral;
  ekf.reset(spiral.initial_state(model));
  ekf.predict(spiral.at(0.0), 0.1);
  const EkfVector before = ekf.x();
  CameraFrame f;
  f.valid = true;
  f.count = 2;
  f.fixes[0].p_I = before.head<3>() + Eigen::Vector3d(2.0, 0.0, 0.0);  // 2 m off: an outlier
  f.fixes[0].psi = before[kPsi];
  f.fixes[0].range = 1.0;
  f.fixes[1].p_I << std::nan(""), 0.0, 0.0;
  int gated = 0, nonfinite = 0;
  EXPECT_EQ(ekf.update_tags(f, gated, nonfinite), 0);
  EXPECT_EQ(gated, 1);
  EXPECT_EQ(nonfinite, 1);
  EXPECT_FALSE(ekf.update_imu(Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Vector3d::Zero()));
  EXPECT_FALSE(ekf.update_depth(std::nan("")));
  EXPECT_EQ(ekf.x(), before);
}

TEST(ModelEkf, DeadReckoningIsFlaggedAndItsReportedSigmaGrows) {
  PipelineOptions o;
  o.estimator = ekf_estimator();
  o.duration = 120.0;
  o.fault = [](double t, MeasurementBundle& y) {
    if (t >= 40.0) y.camera.valid = false;
  };
  const std::vector<PipelineSample> run = run_pipeline(o);
  double sigma_prev = 0.0;
  for (const PipelineSample& p : window(run, 41.5, 120.0)) {
    ASSERT_TRUE(p.est.x.x.allFinite());
    EXPECT_TRUE(p.est.health.dead_reckoning);
    EXPECT_GE(p.est.sigma[0], sigma_prev - 1e-12);
    sigma_prev = p.est.sigma[0];
  }
  const PipelineSample& last = run.back();
  std::printf("[figure] 80 s without tags (EKF): position error %.3f m, reported sigma_x %.3f m\n",
              last.position_error(), last.est.sigma[0]);
  EXPECT_LT(last.position_error(), 0.3);
}

TEST(ModelEkf, WithEveryStreamSilentTheEstimateStaysFiniteAndStale) {
  PipelineOptions o;
  o.estimator = ekf_estimator();
  o.duration = 100.0;
  o.fault = [](double t, MeasurementBundle& y) {
    if (t >= 20.0) y.clear();
  };
  for (const PipelineSample& p : window(run_pipeline(o), 21.5, 100.0)) {
    ASSERT_TRUE(p.est.x.x.allFinite() && p.est.sigma.allFinite());
    EXPECT_TRUE(p.est.health.dead_reckoning && p.est.health.imu_stale && p.est.health.depth_stale);
  }
}

TEST(ModelEkf, AHugeButFiniteMeasurementCannotPoisonTheEstimate) {
  const GliderModel model(miniglider_params());
  ModelEkfEstimator est(model, ekf_estimator());
  State s0;
  s0.x[kZ] = 0.5;
  s0.x[kV1] = 0.04;
  est.reset(s0);
  MeasurementBundle y;
  y.depth.valid = true;
  y.depth.z = 1e300;
  y.imu.valid = true;
  y.imu.euler << 1e300, -1e300, 0.0;
  y.camera.valid = true;
  y.camera.count = 1;
  y.camera.fixes[0].p_I << 1e300, -1e300, 1e300;
  for (int k = 0; k < 20; ++k) {
    const Estimate& e = est.update(y, Input{}, 0.1);
    ASSERT_TRUE(e.x.x.allFinite());
    ASSERT_TRUE(e.sigma.allFinite());
  }
}

TEST(ModelEkf, RejectsInvalidParameters) {
  const GliderModel model(miniglider_params());
  for (auto bad : {+[](ModelEkfParams& p) { p.q_rate = -1.0; }, +[](ModelEkfParams& p) { p.gyro_sigma = 0.0; },
                   +[](ModelEkfParams& p) { p.substeps = 0; }, +[](ModelEkfParams& p) { p.tag_gate = NAN; },
                   +[](ModelEkfParams& p) { p.initial_parameter_share = 0.0; }}) {
    ModelEkfParams p;
    bad(p);
    EXPECT_THROW(ModelEkf(model, p), std::invalid_argument);
  }
}

TEST(EstimatorConfigFile, EkfFileEqualsTheCodeDefaults) {
  const EstimatorParams f = ekf_estimator();
  const ModelEkfParams d;
  EXPECT_EQ(f.kind, EstimatorKind::kModelEkf);
  const ModelEkfParams& e = f.ekf;
  for (auto [a, b] : {std::pair{e.q_position, d.q_position}, {e.q_attitude, d.q_attitude}, {e.q_velocity, d.q_velocity},
                      {e.q_rate, d.q_rate}, {e.q_current, d.q_current}, {e.q_yaw_bias, d.q_yaw_bias},
                      {e.q_parameter_share, d.q_parameter_share}, {e.imu_roll_pitch_sigma, d.imu_roll_pitch_sigma},
                      {e.imu_yaw_sigma, d.imu_yaw_sigma}, {e.gyro_sigma, d.gyro_sigma}, {e.depth_sigma, d.depth_sigma},
                      {e.tag_position_sigma0, d.tag_position_sigma0},
                      {e.tag_position_sigma_per_m, d.tag_position_sigma_per_m}, {e.tag_yaw_sigma0, d.tag_yaw_sigma0},
                      {e.tag_yaw_sigma_per_m, d.tag_yaw_sigma_per_m}, {e.tag_gate, d.tag_gate},
                      {e.initial_position_sigma, d.initial_position_sigma},
                      {e.initial_attitude_sigma, d.initial_attitude_sigma},
                      {e.initial_velocity_sigma, d.initial_velocity_sigma}, {e.initial_rate_sigma, d.initial_rate_sigma},
                      {e.initial_current_sigma, d.initial_current_sigma},
                      {e.initial_yaw_bias_sigma, d.initial_yaw_bias_sigma},
                      {e.initial_parameter_share, d.initial_parameter_share}, {e.max_speed, d.max_speed}})
    EXPECT_EQ(a, b);
  EXPECT_EQ(e.substeps, d.substeps);
}

TEST(EstimatorConfigFile, EkfFileRejectsBadValuesAndKeysOfTheOtherPipeline) {
  auto key_of = [](const std::string& from, const std::string& to) {
    return estimator_error_key("estimator_ekf.yaml", from, to);
  };
  EXPECT_EQ(key_of("gyro: 0.005", "gyro: 0"), "model_ekf.measurement_sigma.gyro");
  EXPECT_EQ(key_of("rate: 1.0e-5", "rate: -1"), "model_ekf.process_noise.rate");
  EXPECT_EQ(key_of("substeps: 2", "substeps: 0"), "model_ekf.substeps");
  EXPECT_EQ(key_of("type: model_ekf", "type: kalman"), "type");
  EXPECT_EQ(key_of("modes:", "observer: {K1: [1, 1, 1], K2: [1, 1, 1], max_speed: 1}\nmodes:"), "observer");
}
