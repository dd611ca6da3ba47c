// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "glidetrack/estimation/tag_kalman_filter.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/util/constants.h"
#include "glidetrack/util/random.h"

using namespace glidetrack;

namespace {
constexpr double kDeg = kPi / 180.0;
}  // namespace

TEST(TagKalmanFilter, DefaultsAreTheFieldCodeValues) {
  const TagKalmanParams p;
  EXPECT_EQ(p.initial_variance, 0.5);
  Vector8 q;
  q << 0.25, 0.25, 0.25, 3.0 * kDeg, 0.05, 0.05, 0.05, 1.5 * kDeg;
  EXPECT_LT((p.q_diagonal() - q).norm(), 1e-15);
  EXPECT_EQ(p.r_tag_position, 0.1);
  EXPECT_NEAR(p.r_tag_yaw, std::pow(10.0 * kDeg, 2), 1e-15);
  EXPECT_EQ(p.r_depth, 0.02);
}

TEST(TagKalmanFilter, PredictionMovesTheMeanAtConstantVelocityAndAddsScaledQ) {
  // Given P0 and a mean moving at known rates
  TagKalmanParams p;
  TagKalmanFilter kf(p);
  kf.reset({1.0, 2.0, 0.5}, 0.3);
  // When predicting over 0.05 s
  kf.predict(0.05);
  // Then with zero initial rates the mean stays, and P = F P0 F^T + Q dt / 0.1
  EXPECT_EQ(kf.x().head<3>(), Eigen::Vector3d(1.0, 2.0, 0.5));
  const double dt = 0.05;
  EXPECT_NEAR(kf.P()(kKfX, kKfX), 0.5 + dt * dt * 0.5 + 0.25 * 0.5, 1e-15);
  EXPECT_NEAR(kf.P()(kKfX, kKfXDot), dt * 0.5, 1e-15);
  EXPECT_NEAR(kf.P()(kKfPsiDot, kKfPsiDot), 0.5 + 1.5 * kDeg * 0.5, 1e-15);
  EXPECT_EQ(kf.P()(kKfX, kKfY), 0.0);
  // And a non-finite or non-positive dt changes nothing
  const Matrix8 P = kf.P();
  kf.predict(std::nan(""));
  kf.predict(-1.0);
  kf.predict(0.0);
  EXPECT_EQ(kf.P(), P);
}

TEST(TagKalmanFilter, ConvergesOnAStationaryRobotBelowTheMeasurementNoise) {
  // Given noisy fixes (sigma 5 cm, 3 deg) of a robot at rest, at 10 Hz
  TagKalmanFilter kf(TagKalmanParams{});
  kf.reset({0.0, 0.0, 0.0}, 0.0);
  Rng rng(3);
  const Eigen::Vector3d p_true(1.0, -0.5, 0.6);
  double se = 0.0;
  int n = 0;
  for (int k = 0; k < 3000; ++k) {
    kf.predict(0.1);
    kf.update_tag(p_true + 0.05 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()), 1.0 + 3.0 * kDeg * rng.normal());
    if (k >= 100) {
      se += (kf.x().head<3>() - p_true).squaredNorm();
      ++n;
    }
  }
  // Then the 3-D RMS error is below the 8.7 cm of a single fix, and the yaw settles on the truth
  EXPECT_LT(std::sqrt(se / n), 0.05 * std::sqrt(3.0));
  EXPECT_NEAR(kf.x()[kKfPsi], 1.0, 6.0 * kDeg);
}

TEST(TagKalmanFilter, TracksAConstantVelocityWithoutLag) {
  // Given noise-free fixes of a robot moving at 5 cm/s and turning at 0.05 rad/s
  TagKalmanFilter kf(TagKalmanParams{});
  kf.reset({0.0, 0.0, 0.2}, 0.0);
  const Eigen::Vector3d v(0.03, -0.04, 0.01);
  for (int k = 1; k <= 600; ++k) {
    kf.predict(0.1);
    const double t = 0.1 * k;
    kf.update_tag(Eigen::Vector3d(0.0, 0.0, 0.2) + v * t, wrap_angle(0.05 * t));
  }
  // Then the rates are the true ones and the position has no lag
  EXPECT_LT((kf.x().segment<3>(kKfXDot) - v).norm(), 1e-6);
  EXPECT_NEAR(kf.x()[kKfPsiDot], 0.05, 1e-6);
  EXPECT_LT((kf.x().head<3>() - (Eigen::Vector3d(0.0, 0.0, 0.2) + v * 60.0)).norm(), 1e-6);
}

TEST(TagKalmanFilter, YawInnovationIsWrappedAcrossPlusMinusPi) {
  // Given a yaw estimate of +179 deg
  TagKalmanFilter kf(TagKalmanParams{});
  kf.reset({0.0, 0.0, 0.0}, 179.0 * kDeg);
  // When a fix reports -179 deg (2 deg further on, across the wrap)
  kf.predict(0.1);
  ASSERT_EQ(kf.update_tag({0.0, 0.0, 0.0}, -179.0 * kDeg), TagKalmanFilter::Update::kAccepted);
  // Then the estimate moves by less than 2 deg toward +-180 deg, not 358 deg toward 0
  const double psi = kf.x()[kKfPsi];
  EXPECT_GT(std::abs(psi), 179.0 * kDeg);
  EXPECT_LE(std::abs(psi), kPi);
  EXPECT_LT(kf.last_nis(), 1.0);
}

TEST(TagKalmanFilter, FollowsAYawSpinningThroughPiAndKeepsItWrapped) {
  TagKalmanFilter kf(TagKalmanParams{});
  kf.reset({0.0, 0.0, 0.0}, 3.0);
  double max_err = 0.0;
  for (int k = 1; k <= 1200; ++k) {
    kf.predict(0.1);
    const double psi_true = wrap_angle(3.0 + 0.3 * 0.1 * k);  // 5.7 turns in 120 s
    kf.update_tag({0.0, 0.0, 0.0}, psi_true);
    ASSERT_GT(kf.x()[kKfPsi], -kPi);
    ASSERT_LE(kf.x()[kKfPsi], kPi);
    if (k > 100) max_err = std::max(max_err, std::abs(wrap_angle(kf.x()[kKfPsi] - psi_true)));
  }
  EXPECT_LT(max_err, 1e-4);
  EXPECT_NEAR(kf.x()[kKfPsiDot], 0.3, 1e-6);
}

TEST(TagKalmanFilter, GateRejectsAnOutlierUntilTheCovarianceHasGrown) {
  TagKalmanFilter kf(TagKalmanParams{});
  kf.reset({0.0, 0.0, 0.5}, 0.0);
  for (int k = 0; k < 100; ++k) {
    kf.predict(0.1);
    kf.update_tag({0.0, 0.0, 0.5}, 0.0);
  }
  // A fix 3 m off is rejected, leaving the filter unchanged
  const Vector8 x = kf.x();
  EXPECT_EQ(kf.update_tag({3.0, 0.0, 0.5}, 0.0), TagKalmanFilter::Update::kRejectedGate);
  EXPECT_GT(kf.last_nis(), TagKalmanParams{}.tag_gate);
  EXPECT_EQ(kf.x(), x);
  // After 10 s without fixes the same offset is plausible again
  for (int k = 0; k < 100; ++k) kf.predict(0.1);
  EXPECT_EQ(kf.update_tag({3.0, 0.0, 0.5}, 0.0), TagKalmanFilter::Update::kAccepted);
}

TEST(TagKalmanFilter, NonFiniteMeasurementsLeaveTheFilterUnchanged) {
  TagKalmanFilter kf(TagKalmanParams{});
  kf.reset({0.0, 0.0, 0.5}, 0.0);
  kf.predict(0.1);
  const Vector8 x = kf.x();
  const Matrix8 P = kf.P();
  EXPECT_EQ(kf.update_tag({std::nan(""), 0.0, 0.0}, 0.0), TagKalmanFilter::Update::kRejectedNonFinite);
  EXPECT_EQ(kf.update_tag({0.0, 0.0, 0.0}, INFINITY), TagKalmanFilter::Update::kRejectedNonFinite);
  EXPECT_EQ(kf.update_depth(std::nan("")), TagKalmanFilter::Update::kRejectedNonFinite);
  kf.assign_planar({std::nan(""), 0.0}, {0.0, 0.0});
  kf.assign_yaw(std::nan(""), 0.0);
  EXPECT_EQ(kf.x(), x);
  EXPECT_EQ(kf.P(), P);
}

TEST(TagKalmanFilter, DepthUpdateReducesOnlyTheDepthUncertainty) {
  TagKalmanFilter kf(TagKalmanParams{});
  kf.reset({0.0, 0.0, 0.5}, 0.0);
  kf.predict(0.1);
  const Matrix8 P = kf.P();
  kf.update_depth(0.6);
  EXPECT_GT(kf.x()[kKfZ], 0.5);
  EXPECT_LT(kf.P()(kKfZ, kKfZ), P(kKfZ, kKfZ));
  EXPECT_EQ(kf.P()(kKfX, kKfX), P(kKfX, kKfX));
  EXPECT_EQ(kf.x()[kKfX], 0.0);
  // P_zz = P R / (P + R), the scalar Kalman posterior
  EXPECT_NEAR(kf.P()(kKfZ, kKfZ), P(kKfZ, kKfZ) * 0.02 / (P(kKfZ, kKfZ) + 0.02), 1e-15);
}

TEST(TagKalmanFilter, CovarianceStaysSymmetricPositiveDefinite) {
  TagKalmanFilter kf(TagKalmanParams{});
  Rng rng(8);
  for (int k = 0; k < 5000; ++k) {
    kf.predict(rng.uniform(0.01, 0.5));
    if (rng.uniform() < 0.7) kf.update_tag({rng.normal(), rng.normal(), rng.normal()}, rng.uniform(-kPi, kPi));
    if (rng.uniform() < 0.9) kf.update_depth(rng.normal());
  }
  const Matrix8& P = kf.P();
  EXPECT_EQ((P - P.transpose()).norm(), 0.0);
  const Eigen::SelfAdjointEigenSolver<Matrix8> eig(P);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
}

TEST(TagKalmanFilter, RejectsInvalidParameters) {
  TagKalmanParams p;
  p.r_tag_position = 0.0;
  EXPECT_THROW(TagKalmanFilter{p}, std::invalid_argument);
  p = TagKalmanParams{};
  p.q_velocity = -1.0;
  EXPECT_THROW(TagKalmanFilter{p}, std::invalid_argument);
  p = TagKalmanParams{};
  p.q_period = std::nan("");
  EXPECT_THROW(TagKalmanFilter{p}, std::invalid_argument);
}
