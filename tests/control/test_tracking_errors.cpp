// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>

#include "glidetrack/control/tracking_errors.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;

namespace {
TrackingErrors errors(double x, double y, double psi, double xd, double yd, const ErrorSettings& s = {}) {
  return tracking_errors(x, y, 0.0, -0.5, psi, xd, yd, 0.0, -0.5, s);
}
}  // namespace

TEST(TrackingErrors, AreDesiredMinusActual) {
  const TrackingErrors e = tracking_errors(1.0, 2.0, 3.0, -0.2, 0.1, 4.0, 6.0, 3.5, -0.7, ErrorSettings{});
  EXPECT_DOUBLE_EQ(e.e_x, 3.0);
  EXPECT_DOUBLE_EQ(e.e_y, 4.0);
  EXPECT_DOUBLE_EQ(e.e_z, 0.5);
  EXPECT_DOUBLE_EQ(e.e_theta, -0.5);
  EXPECT_NEAR(e.e_rho, 5.0, 1e-15);
  EXPECT_DOUBLE_EQ(e.eta, std::atan2(4.0, 3.0));
  EXPECT_DOUBLE_EQ(e.e_psi, std::atan2(4.0, 3.0) - 0.1);
}

TEST(TrackingErrors, YawErrorWrapsIntoMinusPiPi) {
  // Given a target behind-left (eta near +pi) and yaw near -pi
  const TrackingErrors e = errors(0.0, 0.0, -3.1, -1.0, 0.05);
  // Then e_psi is the short way round, in (-pi, pi]
  const double expected = std::atan2(0.05, -1.0) - (-3.1) - 2.0 * kPi;
  EXPECT_NEAR(e.e_psi, expected, 1e-15);
  EXPECT_GT(e.e_psi, -kPi);
  EXPECT_LE(e.e_psi, kPi);
  // And exactly pi stays +pi
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
}

TEST(TrackingErrors, RegularisedYawErrorIsZeroOnTargetAndContinuousAcrossPi) {
  // Given the robot exactly on the target, e_psi is defined (Sec. 4.1) and zero
  for (double psi : {0.0, 1.0, kPi, -kPi + 1e-9, 3.0}) {
    const TrackingErrors e = errors(1.0, 1.0, psi, 1.0, 1.0);
    EXPECT_TRUE(std::isfinite(e.e_psi));
    EXPECT_NEAR(e.e_psi, 0.0, 1e-12) << psi;
  }
  // When yaw crosses +-pi with a small error ahead, e_psi does not jump
  const double a = errors(0.0, 0.0, kPi - 1e-7, -0.02, 0.001).e_psi;
  const double b = errors(0.0, 0.0, -kPi + 1e-7, -0.02, 0.001).e_psi;
  EXPECT_NEAR(a, b, 1e-5);
}

TEST(TrackingErrors, RegularisationMatchesGeometryOfTheTwoAuxiliaryPoints) {
  // Given a small error straight ahead (e_rho = 0.02 < eps0) the two auxiliary points
  // are symmetric, so e_psi = 0
  EXPECT_NEAR(errors(0.0, 0.0, 0.0, 0.02, 0.0).e_psi, 0.0, 1e-15);
  // and a purely lateral one too: the two directions are +pi/2 and -pi/2
  EXPECT_NEAR(errors(0.0, 0.0, 0.0, 0.0, 0.02).e_psi, 0.0, 1e-15);
  // An error ahead and to the left gives a small e_psi of the sign of eta - psi:
  // eta+ = atan2(0.17, 0.01), eta- = atan2(-0.13, 0.01)
  const double expected = 0.5 * (std::atan2(0.17, 0.01) + std::atan2(-0.13, 0.01));
  EXPECT_NEAR(errors(0.0, 0.0, 0.0, 0.01, 0.02).e_psi, expected, 1e-15);
  EXPECT_GT(expected, 0.0);
  // Without regularisation the same case is the raw eta - psi
  ErrorSettings raw;
  raw.regularise = false;
  EXPECT_NEAR(errors(0.0, 0.0, 0.0, 0.0, 0.02, raw).e_psi, kPi / 2, 1e-12);
}

TEST(TrackingErrors, XiFollowsEq8) {
  ErrorSettings s;
  s.c = kPi / 9.0;
  const double theta = -0.6, theta_d = -0.785;
  const TrackingErrors e = tracking_errors(0.0, 0.0, 0.0, theta, 0.3, 2.0, 1.0, 0.0, theta_d, s);
  const double expected = (theta_d - theta) - s.c * std::tanh(theta) * std::tanh(e.e_rho * std::cos(e.e_psi));
  EXPECT_NEAR(e.xi, expected, 1e-15);
  // With c = 0, xi is the pitch error (baseline design)
  s.c = 0.0;
  EXPECT_DOUBLE_EQ(tracking_errors(0.0, 0.0, 0.0, theta, 0.3, 2.0, 1.0, 0.0, theta_d, s).xi, theta_d - theta);
}

TEST(TrackingErrors, XiLengthScalesThePlanarTermOfEq8) {
  // Given a planar error of 10 m and one of 1 m in the same direction, heading the same way
  ErrorSettings paper, ocean;
  ocean.xi_length = 10.0;
  const double theta = -0.6, theta_d = -0.7, psi = 0.3;
  const TrackingErrors far = tracking_errors(0.0, 0.0, 0.0, theta, psi, 8.0, 6.0, 0.0, theta_d, ocean);
  const TrackingErrors near = tracking_errors(0.0, 0.0, 0.0, theta, psi, 0.8, 0.6, 0.0, theta_d, paper);
  // then xi with xi_length 10 m at 10 m is the paper's xi (xi_length 1 m) at 1 m
  EXPECT_NEAR(far.e_rho, 10.0, 1e-12);
  EXPECT_NEAR(far.xi, near.xi, 1e-12);
  EXPECT_NEAR(far.xi, (theta_d - theta) - paper.c * std::tanh(theta) * std::tanh(std::cos(far.e_psi)), 1e-12);
  // and the paper's default is 1 m, so Eq. (8) is unchanged for the Miniglider
  EXPECT_EQ(paper.xi_length, 1.0);
}
