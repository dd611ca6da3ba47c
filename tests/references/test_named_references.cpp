// SPDX-License-Identifier: BSD-3-Clause
// The six named references reproduce the formulas of the paper and the field code, and obey
// the physical facts the formulas imply.
#include <gtest/gtest.h>

#include <cmath>

#include "glidetrack/references/paper_references.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;

TEST(NamedReferences, LinearGlideIsTheSec42Formula) {
  // Given the Sec. 4.2 linear glide
  const LinearGlide ref = linear_glide_reference();
  // When sampled at t = 100 s
  const ReferenceSample s = ref.sample(100.0);
  // Then P_d = [3 + 0.02t, 1.5 + 0.02t, 0.03t, -pi/4] and it descends at a constant 0.03 m/s
  EXPECT_NEAR(s.P[0], 5.0, 1e-12);
  EXPECT_NEAR(s.P[1], 3.5, 1e-12);
  EXPECT_NEAR(s.P[2], 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.P[3], -kPi / 4.0);
  EXPECT_DOUBLE_EQ(s.P_dot[2], 0.03);
  EXPECT_EQ(s.P_ddot.norm(), 0.0);
}

TEST(NamedReferences, SawtoothStaysInTheVerticalPlaneYEqualsOne) {
  const SinusoidalReference ref = sawtooth_reference();
  for (double t = 0.0; t <= 720.0; t += 3.7) {
    const ReferenceSample s = ref.sample(t);
    EXPECT_DOUBLE_EQ(s.P[1], 1.0);
    EXPECT_EQ(s.P_dot[1], 0.0);
    EXPECT_NEAR(s.P[0], 0.03 * t, 1e-12);
    EXPECT_NEAR(s.P[2], 2.0 - std::cos(kPi * t / 90.0), 1e-12);
    EXPECT_NEAR(s.P[3], -(2.0 * kPi / 9.0) * std::sin(kPi * t / 90.0), 1e-12);
    // Depth between 1 m and 3 m
    EXPECT_GE(s.P[2], 1.0 - 1e-12);
    EXPECT_LE(s.P[2], 3.0 + 1e-12);
  }
}

TEST(NamedReferences, Eq21IsTheFormula) {
  const SinusoidalReference ref = eq21_reference();
  const double w = 2.0 * kPi / 75.0;
  for (double t = 0.0; t <= 420.0; t += 5.3) {
    const ReferenceSample s = ref.sample(t);
    EXPECT_NEAR(s.P[0], -1.0 + 0.012 * t, 1e-12);
    EXPECT_NEAR(s.P[1], -1.0 + 0.01 * t, 1e-12);
    EXPECT_NEAR(s.P[2], 0.35 - 0.2 * std::cos(w * t), 1e-12);
    EXPECT_NEAR(s.P[3], -(7.0 * kPi / 36.0) * std::sin(w * t), 1e-12);
  }
}

TEST(NamedReferences, Eq22IsTheProductFormAndEqualsItsSinusoidalRewrite) {
  // Given Eq. (22) in the paper's product form
  const LissajousReference ref = eq22_reference();
  // and its rewrite with cos(a) sin(a) = sin(2a) / 2 as a per-axis sinusoid
  SinusoidAxes axes;
  axes[0] = {0.0, 0.0, -1.5, 0.0, kPi / 270.0, kPi / 4.0};
  axes[1] = {0.0, 0.0, 0.0, -0.6, kPi / 135.0, kPi / 2.0};
  axes[2] = ref.params().z;
  axes[3] = ref.params().theta;
  const SinusoidalReference rewrite(axes);
  const double w = 2.0 * kPi / 75.0;
  for (double t = 0.0; t <= 600.0; t += 4.1) {
    const double a = kPi * t / 270.0 + kPi / 4.0;
    const ReferenceSample s = ref.sample(t);
    EXPECT_NEAR(s.P[0], -1.5 * std::cos(a), 1e-12);
    EXPECT_NEAR(s.P[1], -1.2 * std::cos(a) * std::sin(a), 1e-12);
    EXPECT_NEAR(s.P[2], 0.35 - 0.15 * std::cos(w * t), 1e-12);
    EXPECT_NEAR(s.P[3], -(7.0 * kPi / 36.0) * std::sin(w * t), 1e-12);
    // Then both forms give the same position, velocity and acceleration
    const ReferenceSample r = rewrite.sample(t);
    EXPECT_LT((s.P - r.P).norm(), 1e-12);
    EXPECT_LT((s.P_dot - r.P_dot).norm(), 1e-14);
    EXPECT_LT((s.P_ddot - r.P_ddot).norm(), 1e-15);
  }
}

TEST(NamedReferences, Eq22TracesAClosedFigureEightEvery540Seconds) {
  const LissajousReference ref = eq22_reference();
  // a advances by 2 pi in 540 s: the path closes
  EXPECT_LT((ref.sample(540.0).P.head<2>() - ref.sample(0.0).P.head<2>()).norm(), 1e-12);
  // and crosses itself at the centre: x = y = 0 where cos(a) = 0 (a = pi/2 at t = 67.5 s)
  EXPECT_LT(ref.sample(67.5).P.head<2>().norm(), 1e-12);
  EXPECT_LT(ref.sample(337.5).P.head<2>().norm(), 1e-12);
}

TEST(NamedReferences, FieldTrajectoriesAreTheFormulas) {
  const SinusoidalReference pringle = pringle_reference();
  const SinusoidalReference ellipse = ellipse_reference();
  const double deg20 = 20.0 * kPi / 180.0;
  for (double t = 0.0; t <= 420.0; t += 3.3) {
    const ReferenceSample p = pringle.sample(t);
    EXPECT_NEAR(p.P[0], 0.25 * std::sin(kPi * t / 60.0), 1e-12);
    EXPECT_NEAR(p.P[1], 0.5 * std::cos(kPi * t / 60.0), 1e-12);
    EXPECT_NEAR(p.P[2], 0.4 - 0.1 * std::cos(2.0 * kPi * t / 60.0), 1e-12);
    EXPECT_NEAR(p.P[3], -deg20 * std::sin(2.0 * kPi * t / 60.0), 1e-12);
    const ReferenceSample e = ellipse.sample(t);
    EXPECT_NEAR(e.P[0], std::cos(2.0 * kPi * t / 270.0), 1e-12);
    EXPECT_NEAR(e.P[1], std::sin(2.0 * kPi * t / 270.0), 1e-12);
    EXPECT_NEAR(e.P[2], 0.4 - 0.1 * std::cos(2.0 * kPi * t / 90.0), 1e-12);
    EXPECT_NEAR(e.P[3], -deg20 * std::sin(2.0 * kPi * t / 90.0), 1e-12);
    // The ellipse is a unit circle in the horizontal plane
    EXPECT_NEAR(e.P.head<2>().norm(), 1.0, 1e-12);
  }
}

TEST(NamedReferences, NoseIsDownExactlyWhileDescending) {
  // Given the five oscillating references, whose pitch is in phase with the depth rate
  for (const char* name : {"sawtooth", "eq21", "eq22", "pringle", "ellipse"}) {
    const auto ref = make_named_reference(name);
    for (double t = 0.0; t <= 600.0; t += 1.3) {
      const ReferenceSample s = ref->sample(t);
      // Then theta_d < 0 (nose down) where z_dot_d > 0 (descending), and the reverse
      if (std::abs(s.P_dot[2]) > 1e-9 && std::abs(s.P[3]) > 1e-9) {
        EXPECT_LT(s.P[3] * s.P_dot[2], 0.0) << name << " at t = " << t;
      }
      // and the pitch always stays inside (-pi/2, pi/2)
      EXPECT_LT(std::abs(s.P[3]), kPi / 2.0);
    }
  }
}

TEST(NamedReferences, NamesRoundTripAndUnknownNamesAreRejected) {
  for (const std::string& name : named_reference_names()) EXPECT_EQ(make_named_reference(name)->name(), name);
  EXPECT_THROW(make_named_reference("fig8"), std::invalid_argument);
}

TEST(ParametricReferences, RejectPitchThatCanReachVertical) {
  // Given a pitch axis whose amplitude plus offset reaches pi/2
  SinusoidAxes axes;
  axes[3] = {0.6, 0.0, 0.0, 1.0, 0.1, 0.0};
  // Then construction fails
  EXPECT_THROW(SinusoidalReference{axes}, std::invalid_argument);
  // and a pitch that drifts (rate != 0) must eventually reach it too
  axes[3] = {0.0, 1e-6, 0.0, 0.0, 0.0, 0.0};
  EXPECT_THROW(SinusoidalReference{axes}, std::invalid_argument);
  // while one just inside is accepted
  axes[3] = {0.5, 0.0, 0.0, 1.0, 0.1, 0.0};
  EXPECT_NO_THROW(SinusoidalReference{axes});
  LinearGlideParams lp;
  lp.theta = kPi / 2.0;
  EXPECT_THROW(LinearGlide{lp}, std::invalid_argument);
  axes[0].omega = -1.0;
  EXPECT_THROW(SinusoidalReference{axes}, std::invalid_argument);
  axes[0].omega = 0.0;
  axes[1].offset = std::nan("");
  EXPECT_THROW(SinusoidalReference{axes}, std::invalid_argument);
}
