// SPDX-License-Identifier: BSD-3-Clause
// The estimator on the real plant: an open-loop yo-yo spiral in the paper tank, sensed with the
// default sensor models (pipeline_fixture.h). Measured figures are printed as "[figure]" lines;
// docs/estimation.md quotes them.
#include <gtest/gtest.h>

#include <cstdio>

#include "glidetrack/io/config_reader.h"
#include "glidetrack/util/constants.h"
#include "pipeline_fixture.h"

using namespace glidetrack;
using namespace glidetrack::test;

namespace {

struct ErrorStats {
  double rms_position = 0.0, rms_yaw = 0.0, max_position = 0.0, max_yaw = 0.0;
  int n = 0;
};

template <typename Pred>
ErrorStats stats(const std::vector<PipelineSample>& run, Pred&& include) {
  ErrorStats s;
  double sp = 0.0, sy = 0.0;
  for (const PipelineSample& p : run) {
    if (!include(p)) continue;
    const double ep = p.position_error(), ey = std::abs(p.yaw_error());
    sp += ep * ep;
    sy += ey * ey;
    s.max_position = std::max(s.max_position, ep);
    s.max_yaw = std::max(s.max_yaw, ey);
    ++s.n;
  }
  if (s.n > 0) {
    s.rms_position = std::sqrt(sp / s.n);
    s.rms_yaw = std::sqrt(sy / s.n);
  }
  return s;
}

bool all_finite(const Estimate& e) { return e.x.x.allFinite() && e.sigma.allFinite(); }

// Table 1 with drag, lift slope and surge mass each off by 20 %, for the observer.
VehicleParams mismatched_vehicle() {
  VehicleParams p = miniglider_params();
  p.hydro.C_D0 *= 1.2;
  p.hydro.C_L_alpha *= 0.8;
  p.m1 *= 1.2;
  return p;
}

// IMU attitude biases (0.5 deg roll and pitch, 5 deg heading), gyro biases and a 1 cm depth bias.
SensorConfig biased_sensors() {
  SensorConfig c = default_sensors();
  c.imu.euler_bias << 0.5 * kDeg, -0.5 * kDeg, 5.0 * kDeg;
  c.imu.gyro_bias << 0.002, -0.002, 0.002;
  c.pressure.depth_bias = 0.01;
  return c;
}

// Forced camera blackout from gap_start for gap_length, where tags would otherwise be in view.
constexpr double kGapStart = 45.0, kGapLength = 30.0;

}  // namespace

TEST(Estimator, WithTagsInViewPositionRmsIsBelowTenCentimetresAndYawBelowFiveDegrees) {
  // Given the spiral with the default sensors for 300 s
  PipelineOptions o;
  const std::vector<PipelineSample> run = run_pipeline(o);
  // When the error is taken over the cycles with a recent tag fix
  const ErrorStats s = stats(run, [](const PipelineSample& p) { return p.est.health.tags_fresh; });
  const ErrorStats all = stats(run, [](const PipelineSample&) { return true; });
  std::printf("[figure] tags in view: %d of %zu cycles, RMS position %.4f m (max %.3f), RMS yaw %.2f deg (max %.2f); "
              "all cycles: RMS position %.4f m, RMS yaw %.2f deg\n",
              s.n, run.size(), s.rms_position, s.max_position, s.rms_yaw / kDeg, s.max_yaw / kDeg, all.rms_position,
              all.rms_yaw / kDeg);
  // Then (Sec. 5.3's reported 5-6 cm) the RMS errors meet the requirement
  ASSERT_GT(s.n, static_cast<int>(run.size() / 2));
  EXPECT_LT(s.rms_position, 0.1);
  EXPECT_LT(s.rms_yaw, 5.0 * kDeg);
  // And the filter is conservative (its tag variance 0.1 m^2 exceeds the simulated noise): the
  // 3-D sigma it reports is larger than the RMS error it makes
  double sigma_3d = 0.0;
  for (const PipelineSample& p : run)
    if (p.est.health.tags_fresh) sigma_3d += p.est.sigma.head<3>().norm();
  sigma_3d /= s.n;
  std::printf("[figure] mean reported 3-D position sigma with tags in view: %.3f m\n", sigma_3d);
  EXPECT_GT(sigma_3d, s.rms_position);
}

TEST(Estimator, DuringAThirtySecondGapTheErrorGrowsBoundedlyAndRecoversWithinFiveSeconds) {
  // Given an observer model 20 % off in drag, lift slope and surge mass, biased IMU and depth,
  // and no camera frames for 30 s in a stretch where tags are otherwise in view
  PipelineOptions o;
  o.duration = 120.0;
  o.estimator_vehicle = mismatched_vehicle();
  o.sensors = biased_sensors();
  o.fault = [](double t, MeasurementBundle& y) {
    if (t >= kGapStart && t < kGapStart + kGapLength) y.camera.valid = false;
  };
  const std::vector<PipelineSample> run = run_pipeline(o);
  const std::vector<PipelineSample> before = window(run, kGapStart - 5.0, kGapStart);
  const std::vector<PipelineSample> gap = window(run, kGapStart, kGapStart + kGapLength);
  const std::vector<PipelineSample> after = window(run, kGapStart + kGapLength, kGapStart + kGapLength + 5.0);
  ASSERT_FALSE(before.empty());
  ASSERT_FALSE(gap.empty());
  ASSERT_FALSE(after.empty());

  // Then after tag_timeout the estimator reports dead reckoning for the rest of the gap
  for (const PipelineSample& p : gap) {
    const bool expected = p.t - kGapStart >= o.estimator.tag_timeout + 0.1 - 1e-9;
    if (expected) {
      EXPECT_TRUE(p.est.health.dead_reckoning) << p.t;
    }
    EXPECT_TRUE(all_finite(p.est));
  }
  // And the error grows, but stays within the documented bound (0.25 m in position, 5 deg in yaw)
  const ErrorStats g = stats(gap, [](const PipelineSample&) { return true; });
  const double entry = gap.front().position_error(), exit = gap.back().position_error();
  std::printf("[figure] 30 s gap, 20 %% model error, biased IMU: error at entry %.3f m, at exit %.3f m, max %.3f m; "
              "max yaw error %.2f deg\n",
              entry, exit, g.max_position, g.max_yaw / kDeg);
  EXPECT_LT(g.max_position, 0.25);
  EXPECT_LT(g.max_yaw, 5.0 * kDeg);
  // And the filter says it is less certain: its planar sigma grows through the gap
  EXPECT_GT(gap.back().est.sigma[0], 5.0 * gap.front().est.sigma[0]);

  // And within 5 s after the gap a tag is fused again and the error falls back below 0.1 m
  double t_fix = -1.0, t_back = -1.0, after_fix = 0.0;
  for (const PipelineSample& p : after) {
    const double since = p.t - (kGapStart + kGapLength);
    if (t_fix < 0.0 && p.est.health.tags_accepted > 0) t_fix = since;
    if (t_fix >= 0.0 && since <= t_fix + 1.0) after_fix = std::max(after_fix, p.position_error());
    if (t_back < 0.0 && p.est.health.tags_fresh && p.position_error() < 0.1) t_back = since;
  }
  std::printf("[figure] after the gap: first fix after %.1f s, error below 0.1 m after %.1f s, "
              "max error in the second after the first fix %.3f m\n",
              t_fix, t_back, after_fix);
  ASSERT_GE(t_fix, 0.0);
  EXPECT_GE(t_back, 0.0);
  EXPECT_LT(after_fix, 0.1);
  EXPECT_LT(after_fix, exit);
}

TEST(Estimator, TheRequirementsHoldForTenNoiseSeeds) {
  // Given the two scenarios above run with seeds 1 to 10
  double worst_rms = 0.0, worst_yaw = 0.0, worst_gap = 0.0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    PipelineOptions o;
    o.seed = seed;
    o.duration = 150.0;
    const std::vector<PipelineSample> run = run_pipeline(o);
    const ErrorStats s = stats(run, [](const PipelineSample& p) { return p.est.health.tags_fresh; });
    worst_rms = std::max(worst_rms, s.rms_position);
    worst_yaw = std::max(worst_yaw, s.rms_yaw);

    PipelineOptions g;
    g.seed = seed;
    g.duration = kGapStart + kGapLength + 1.0;
    g.estimator_vehicle = mismatched_vehicle();
    g.sensors = biased_sensors();
    g.fault = [](double t, MeasurementBundle& y) {
      if (t >= kGapStart && t < kGapStart + kGapLength) y.camera.valid = false;
    };
    const std::vector<PipelineSample> gap = window(run_pipeline(g), kGapStart, kGapStart + kGapLength);
    worst_gap = std::max(worst_gap, stats(gap, [](const PipelineSample&) { return true; }).max_position);
  }
  std::printf("[figure] seeds 1-10: worst RMS position with tags %.4f m, worst RMS yaw %.2f deg, "
              "worst error in the 30 s gap %.3f m\n",
              worst_rms, worst_yaw / kDeg, worst_gap);
  // Then every seed meets them
  EXPECT_LT(worst_rms, 0.1);
  EXPECT_LT(worst_yaw, 5.0 * kDeg);
  EXPECT_LT(worst_gap, 0.25);
}

TEST(Estimator, LearnsTheImuHeadingOffsetWhileTagsAreSeen) {
  // Given an IMU whose heading is 5 deg off
  PipelineOptions o;
  o.duration = 60.0;
  o.sensors = biased_sensors();
  const GliderModel plant(miniglider_params());
  SensorSuite sensors(o.sensors, paper_tank(), 3);
  PaperEstimator est(plant, o.estimator);
  const Vector12 x0 = o.spiral.initial_state(plant);
  State s0;
  s0.x = x0;
  est.reset(s0);
  SimulationSettings set;
  set.duration = o.duration;
  set.control_period = 0.1;
  run_simulation(
      plant, set, x0, o.spiral.at(0.0), [&](double t, const Vector12&, const Input&) { return o.spiral.at(t); },
      [&](double t, const Vector12& x, const Input& u, const Input&) {
        const MeasurementBundle& y = sensors.sample(t, x);
        if (t > 0.0) est.update(y, u, 0.1);
      });
  // Then the learned offset psi_kf - psi_imu cancels the bias
  ASSERT_TRUE(est.yaw_offset_valid());
  std::printf("[figure] learned IMU yaw offset %.2f deg for a 5 deg bias\n", est.yaw_offset() / kDeg);
  EXPECT_NEAR(est.yaw_offset(), -5.0 * kDeg, 1.5 * kDeg);
}

TEST(Estimator, NoiseFreeTheVelocityEstimateConvergesToTheTrueVb) {
  // Given noise-free sensors (latencies kept) and the observer started at v_hat = 0
  PipelineOptions o;
  o.duration = 120.0;
  o.sensors = default_sensors().noise_free();
  const GliderModel plant(miniglider_params());
  SensorSuite sensors(o.sensors, paper_tank(), 1);
  PaperEstimator est(plant, o.estimator);
  const Vector12 x0 = o.spiral.initial_state(plant);
  State s0;
  s0.x = x0;
  s0.v_B().setZero();
  est.reset(s0);
  double e_first = -1.0, e30 = -1.0, e60 = -1.0, e_end = -1.0;
  SimulationSettings set;
  set.duration = o.duration;
  set.control_period = 0.1;
  run_simulation(
      plant, set, x0, o.spiral.at(0.0), [&](double t, const Vector12&, const Input&) { return o.spiral.at(t); },
      [&](double t, const Vector12& x, const Input& u, const Input&) {
        const MeasurementBundle& y = sensors.sample(t, x);
        if (t == 0.0) return;
        const double e = (est.update(y, u, 0.1).x.v_B() - x.segment<3>(kV1)).norm();
        if (e_first < 0.0) e_first = e;
        if (std::abs(t - 30.0) < 1e-6) e30 = e;
        if (std::abs(t - 60.0) < 1e-6) e60 = e;
        e_end = e;
      });
  std::printf("[figure] noise-free |v_hat - v_B|: %.2e m/s at 0.1 s, %.2e at 30 s, %.2e at 60 s, %.2e at 120 s\n",
              e_first, e30, e60, e_end);
  // Then within 60 s the error is below 0.5 mm/s (1 % of the 4.7 cm/s speed); the remainder comes
  // from the input switch of the yo-yo at 40 s and from the 20 ms depth latency
  EXPECT_GT(e_first, 0.04);
  EXPECT_LT(e60, 5e-4);
  EXPECT_LT(e_end, 5e-4);
}

TEST(Estimator, YawEstimateStaysWrappedAndTracksAcrossPlusMinusPi) {
  // Given the spiral, whose yaw passes -pi at about 125 s
  PipelineOptions o;
  o.duration = 200.0;
  const std::vector<PipelineSample> run = run_pipeline(o);
  bool crossed = false;
  double worst = 0.0;
  for (std::size_t i = 1; i < run.size(); ++i) {
    // The plant integrates psi without wrapping; its wrapped value jumps at the crossing.
    if (std::abs(wrap_angle(run[i].truth[kPsi]) - wrap_angle(run[i - 1].truth[kPsi])) > 3.0) crossed = true;
    const double psi = run[i].est.x.psi();
    ASSERT_GT(psi, -kPi);
    ASSERT_LE(psi, kPi);
    if (run[i].t > 100.0 && run[i].t < 150.0) worst = std::max(worst, std::abs(run[i].yaw_error()));
  }
  ASSERT_TRUE(crossed) << "the scenario no longer crosses psi = +-pi";
  // Then the yaw error around the crossing is that of anywhere else, a few degrees
  EXPECT_LT(worst, 10.0 * kDeg);
}

TEST(Estimator, SameSeedGivesIdenticalEstimatesAndAnotherSeedDiffers) {
  PipelineOptions o;
  o.duration = 60.0;
  const std::vector<PipelineSample> a = run_pipeline(o), b = run_pipeline(o);
  o.seed = 8;
  const std::vector<PipelineSample> c = run_pipeline(o);
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].est.x.x, b[i].est.x.x) << "cycle " << i;
    ASSERT_EQ(a[i].est.sigma, b[i].est.sigma);
    if (a[i].est.x.x != c[i].est.x.x) differs = true;
  }
  EXPECT_TRUE(differs);
}

// ---- degraded streams ----

TEST(Estimator, AnImuThatStopsIsMarkedStaleAndItsLastAttitudeHeld) {
  PipelineOptions o;
  o.duration = 120.0;
  o.fault = [](double t, MeasurementBundle& y) {
    if (t >= 60.0) y.imu.valid = false;
  };
  const std::vector<PipelineSample> run = run_pipeline(o);
  const std::vector<PipelineSample> late = window(run, 61.0, 120.0);
  const Eigen::Vector2d held = window(run, 59.9, 60.0).front().est.x.euler().head<2>();
  for (const PipelineSample& p : late) {
    EXPECT_TRUE(p.est.health.imu_stale);
    EXPECT_TRUE(p.est.health.stale());
    EXPECT_TRUE(all_finite(p.est));
    EXPECT_EQ(p.est.x.euler().head<2>(), held);
  }
  EXPECT_FALSE(window(run, 50.0, 60.0).back().est.health.imu_stale);
  // Position still comes from the tags: the error stays at the tag-fix level
  const ErrorStats s = stats(late, [](const PipelineSample& p) { return p.est.health.tags_fresh; });
  EXPECT_LT(s.rms_position, 0.15);
}

TEST(Estimator, NonFiniteImuDepthAndTagSamplesAreRejectedAndCounted) {
  PipelineOptions o;
  o.duration = 60.0;
  o.fault = [](double t, MeasurementBundle& y) {
    if (t < 20.0) return;
    if (y.imu.valid) y.imu.euler[1] = std::nan("");
    if (y.depth.valid) y.depth.z = INFINITY;
    if (y.camera.valid && y.camera.count > 0) y.camera.fixes[0].p_I.x() = std::nan("");
  };
  const std::vector<PipelineSample> run = run_pipeline(o);
  long total = 0;
  for (const PipelineSample& p : run) {
    ASSERT_TRUE(all_finite(p.est)) << p.t;
    if (p.t >= 20.0) {
      EXPECT_GE(p.est.health.nonfinite_rejected, 2);  // IMU and depth every cycle
      total = p.est.health.nonfinite_total;
    }
    if (p.t >= 21.0) {
      EXPECT_TRUE(p.est.health.imu_stale);
      EXPECT_TRUE(p.est.health.depth_stale);
    }
  }
  EXPECT_GE(total, 2 * 399);
}

TEST(Estimator, ADepthSensorThatStopsLeavesDepthToTheTags) {
  PipelineOptions o;
  o.duration = 120.0;
  o.fault = [](double t, MeasurementBundle& y) {
    if (t >= 30.0) y.depth.valid = false;
  };
  const std::vector<PipelineSample> run = run_pipeline(o);
  const std::vector<PipelineSample> late = window(run, 31.0, 120.0);
  double worst_z = 0.0;
  for (const PipelineSample& p : late) {
    EXPECT_TRUE(p.est.health.depth_stale);
    ASSERT_TRUE(all_finite(p.est));
    if (p.est.health.tags_fresh) worst_z = std::max(worst_z, std::abs(p.est.x.x[kZ] - p.truth[kZ]));
  }
  std::printf("[figure] depth sensor lost: worst depth error with tags %.3f m\n", worst_z);
  EXPECT_LT(worst_z, 0.3);
}

TEST(Estimator, WithEveryStreamSilentTheEstimateStaysFiniteAndStale) {
  PipelineOptions o;
  o.duration = 100.0;
  o.fault = [](double t, MeasurementBundle& y) {
    if (t >= 20.0) y.clear();
  };
  const std::vector<PipelineSample> run = run_pipeline(o);
  for (const PipelineSample& p : window(run, 21.5, 100.0)) {
    ASSERT_TRUE(all_finite(p.est));
    EXPECT_TRUE(p.est.health.dead_reckoning);
    EXPECT_TRUE(p.est.health.imu_stale);
    EXPECT_TRUE(p.est.health.depth_stale);
    EXPECT_GT(p.est.health.time_since_tag, 1.0);
  }
  // With attitude held through the yo-yo's pitch reversals the dead-reckoned position drifts, but
  // the filter's reported uncertainty grows faster and covers the actual error
  const PipelineSample& last = run.back();
  std::printf("[figure] all streams silent for 80 s: position error %.2f m, reported sigma_x %.1f m\n",
              last.position_error(), last.est.sigma[0]);
  EXPECT_GT(last.est.sigma.head<3>().norm(), last.position_error());
}

TEST(Estimator, NonFiniteInputsAndTimeStepsAreFlaggedAndIgnored) {
  const GliderModel model(miniglider_params());
  PaperEstimator est(model, EstimatorParams{});
  State s0;
  s0.x[kZ] = 0.5;
  s0.x[kV1] = 0.04;
  est.reset(s0);
  MeasurementBundle y;
  const Estimate& e1 = est.update(y, Input{std::nan(""), 0.0, 0.0}, 0.1);
  EXPECT_TRUE(e1.health.input_rejected);
  EXPECT_TRUE(e1.x.x.allFinite());
  const double t = est.estimate().t;
  const Estimate& e2 = est.update(y, Input{}, std::nan(""));
  EXPECT_TRUE(e2.health.dt_rejected);
  EXPECT_EQ(e2.t, t);
  const Estimate& e3 = est.update(y, Input{}, -0.1);
  EXPECT_TRUE(e3.health.dt_rejected);
  const Estimate& e4 = est.update(y, Input{}, 5.0);
  EXPECT_TRUE(e4.health.dt_clamped);
  EXPECT_NEAR(e4.t, t + 5.0, 1e-12);
  EXPECT_TRUE(e4.x.x.allFinite());
}

TEST(Estimator, AZeroTimeStepFusesMeasurementsWithoutPropagating) {
  // Given a fresh estimator at t0 = 2 s and a first bundle with a depth reading
  const GliderModel model(miniglider_params());
  PaperEstimator est(model, EstimatorParams{});
  State s0;
  s0.x[kZ] = 0.5;
  s0.x[kV1] = 0.04;
  est.reset(s0, 2.0);
  MeasurementBundle y;
  y.depth.valid = true;
  y.depth.z = 0.6;
  // When it is fused with dt = 0
  const Estimate& e = est.update(y, Input{}, 0.0);
  // Then time and the observer stand still, the depth is fused and nothing is flagged
  EXPECT_FALSE(e.health.dt_rejected);
  EXPECT_EQ(e.t, 2.0);
  EXPECT_EQ(e.x.v_B(), s0.v_B());
  EXPECT_GT(e.x.x[kZ], 0.5);
  EXPECT_FALSE(e.health.depth_stale);
}

TEST(Estimator, AHugeButFiniteMeasurementCannotPoisonTheEstimate) {
  const GliderModel model(miniglider_params());
  PaperEstimator est(model, EstimatorParams{});
  State s0;
  s0.x[kZ] = 0.5;
  est.reset(s0);
  MeasurementBundle y;
  y.depth.valid = true;
  y.depth.z = 1e300;
  y.camera.valid = true;
  y.camera.count = 1;
  y.camera.fixes[0].p_I << 1e300, -1e300, 1e300;
  for (int k = 0; k < 20; ++k) {
    const Estimate& e = est.update(y, Input{}, 0.1);
    ASSERT_TRUE(e.x.x.allFinite());
    ASSERT_TRUE(e.sigma.allFinite());
  }
}

TEST(Estimator, RejectsInvalidParametersAndInitialStates) {
  const GliderModel model(miniglider_params());
  EstimatorParams p;
  p.imu_timeout = 0.0;
  EXPECT_THROW(make_estimator(model, p), std::invalid_argument);
  p = EstimatorParams{};
  p.kf.r_depth = -1.0;
  EXPECT_THROW(make_estimator(model, p), std::invalid_argument);
  PaperEstimator est(model, EstimatorParams{});
  State bad;
  bad.x[kX] = std::nan("");
  EXPECT_THROW(est.reset(bad), std::invalid_argument);
}

// ---- configuration ----

TEST(EstimatorConfigFile, DefaultFileEqualsTheCodeDefaults) {
  const EstimatorParams f = default_estimator(), d;
  EXPECT_EQ(f.kf.initial_variance, d.kf.initial_variance);
  EXPECT_EQ(f.kf.q_diagonal(), d.kf.q_diagonal());
  EXPECT_EQ(f.kf.q_period, d.kf.q_period);
  EXPECT_EQ(f.kf.r_tag_position, d.kf.r_tag_position);
  EXPECT_EQ(f.kf.r_tag_yaw, d.kf.r_tag_yaw);
  EXPECT_EQ(f.kf.r_depth, d.kf.r_depth);
  EXPECT_EQ(f.kf.tag_gate, d.kf.tag_gate);
  EXPECT_EQ(f.observer.K1, d.observer.K1);
  EXPECT_EQ(f.observer.K2, d.observer.K2);
  EXPECT_EQ(f.observer.max_speed, d.observer.max_speed);
  EXPECT_EQ(f.tag_timeout, d.tag_timeout);
  EXPECT_EQ(f.imu_timeout, d.imu_timeout);
  EXPECT_EQ(f.depth_timeout, d.depth_timeout);
  EXPECT_EQ(f.yaw_offset_time_constant, d.yaw_offset_time_constant);
  EXPECT_EQ(f.max_dt, d.max_dt);
}

TEST(EstimatorConfigFile, RejectsBadValuesAndUnknownKeys) {
  auto key_of = [](const std::string& from, const std::string& to) {
    return estimator_error_key("estimator.yaml", from, to);
  };
  EXPECT_EQ(key_of("tag_position: 0.1", "tag_position: -0.1"), "kalman_filter.measurement_variance.tag_position");
  EXPECT_EQ(key_of("depth: 0.02", "depth: .nan"), "kalman_filter.measurement_variance.depth");
  EXPECT_EQ(key_of("velocity: 0.05", "velocity: -1"), "kalman_filter.process_noise.velocity");
  EXPECT_EQ(key_of("K1: [1.0, 1.0, 1.0]", "K1: [1.0, 1.0]"), "observer.K1");
  EXPECT_EQ(key_of("imu_timeout: 0.5", "imu_timeout: 0"), "modes.imu_timeout");
  EXPECT_EQ(key_of("max_dt: 0.5", "max_dt: 0.5\n  colour: red"), "modes.colour");
}
