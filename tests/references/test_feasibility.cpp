// SPDX-License-Identifier: BSD-3-Clause
// The quasi-steady feasibility check of a reference against the steady-glide solver and the
// actuator limits.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "glidetrack/references/feasibility.h"
#include "glidetrack/references/linear_glide.h"
#include "glidetrack/references/paper_references.h"
#include "glidetrack/references/waypoints.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;

namespace {

const GliderModel& model() {
  static const GliderModel m(miniglider_params());
  return m;
}

FeasibilitySettings over(double t_end, double dt = 0.5) {
  FeasibilitySettings s;
  s.t_end = t_end;
  s.dt = dt;
  return s;
}

bool flagged_at(const FeasibilityReport& r, FeasibilityIssue issue, double t) {
  for (const auto& iv : r.intervals)
    if (iv.issue == issue && iv.t_begin <= t && t <= iv.t_end) return true;
  return false;
}

}  // namespace

TEST(Feasibility, ReferenceBuiltFromASteadyGlideIsFlyableAndRecoversItsInputs) {
  // Given the steady glide of m0 = 5 g, rp1 = 30 mm and a reference that flies exactly it
  const SteadyGlideResult g = solve_steady_glide(model(), 0.005, 0.030);
  ASSERT_TRUE(g) << g.reason;
  LinearGlideParams p;
  p.velocity = {g.glide->V * std::cos(g.glide->glide_angle), 0.0, -g.glide->V * std::sin(g.glide->glide_angle)};
  p.theta = g.glide->theta;
  const LinearGlide ref(p, "steady");
  // When it is checked
  const FeasibilityReport r = check_feasibility(model(), ActuatorLimits::paper(), ref, over(100.0));
  // Then it is flyable, and the needed inputs are the ones that made the glide
  EXPECT_TRUE(r.feasible()) << r.summary;
  EXPECT_NEAR(r.m0_min, 0.005, 1e-9);
  EXPECT_NEAR(r.m0_max, 0.005, 1e-9);
  EXPECT_NEAR(r.rp1_min, 0.030, 1e-9);
  EXPECT_NEAR(r.rp1_max, 0.030, 1e-9);
  EXPECT_NEAR(r.max_pitch_mismatch, 0.0, 1e-9);
  EXPECT_NE(r.summary.find("flyable"), std::string::npos);
}

TEST(Feasibility, HeadingDoesNotMatterOnlyHorizontalSpeed) {
  // Given the same glide flown north and flown south-west
  const SteadyGlideResult g = solve_steady_glide(model(), 0.003, 0.020);
  ASSERT_TRUE(g) << g.reason;
  const double h = g.glide->V * std::cos(g.glide->glide_angle), vz = -g.glide->V * std::sin(g.glide->glide_angle);
  LinearGlideParams north, southwest;
  north.velocity = {h, 0.0, vz};
  southwest.velocity = {-h / std::sqrt(2.0), -h / std::sqrt(2.0), vz};
  north.theta = southwest.theta = g.glide->theta;
  const auto a = check_feasibility(model(), ActuatorLimits::paper(), LinearGlide(north), over(10.0));
  const auto b = check_feasibility(model(), ActuatorLimits::paper(), LinearGlide(southwest), over(10.0));
  // Then the needed inputs agree
  EXPECT_NEAR(a.m0_max, b.m0_max, 1e-12);
  EXPECT_NEAR(a.rp1_max, b.rp1_max, 1e-12);
}

TEST(Feasibility, LevelFlightAndRestHaveNoSteadyGlide) {
  // Given a level reference (z_dot_d = 0) and a waypoint table that comes to rest after 20 s
  LinearGlideParams level;
  level.velocity = {0.1, 0.0, 0.0};
  const auto r = check_feasibility(model(), ActuatorLimits::paper(), LinearGlide(level), over(20.0));
  // Then no steady glide exists anywhere: a glider must descend or climb to move
  EXPECT_FALSE(r.feasible());
  ASSERT_EQ(r.intervals.size(), 1u) << r.summary;
  EXPECT_EQ(r.intervals[0].issue, FeasibilityIssue::kNoSteadyGlide);
  EXPECT_DOUBLE_EQ(r.time_with(FeasibilityIssue::kNoSteadyGlide), 20.5);
  EXPECT_TRUE(std::isnan(r.m0_min));

  const WaypointReference stop({{0.0, {0.0, 0.0, 0.0, -0.4}}, {20.0, {1.0, 0.0, 1.0, -0.4}}});
  const auto s = check_feasibility(model(), ActuatorLimits::paper(), stop, over(40.0));
  EXPECT_TRUE(flagged_at(s, FeasibilityIssue::kNoSteadyGlide, 30.0)) << s.summary;
  EXPECT_TRUE(flagged_at(s, FeasibilityIssue::kNoSteadyGlide, 0.0)) << s.summary;  // starts at rest too
  EXPECT_FALSE(flagged_at(s, FeasibilityIssue::kNoSteadyGlide, 10.0)) << s.summary;
}

TEST(Feasibility, AFastGlideNeedsMoreBuoyancyThanThePumpHas) {
  // Given a steep glide at 1 m/s, far above what +-25 g of buoyancy can drive
  LinearGlideParams fast;
  fast.velocity = {0.5, 0.0, 0.866};
  fast.theta = -1.0;
  const auto r = check_feasibility(model(), ActuatorLimits::paper(), LinearGlide(fast), over(10.0));
  // Then m0 is flagged above its upper limit for the whole run
  ASSERT_TRUE(std::isfinite(r.m0_max)) << r.summary;
  EXPECT_GT(r.m0_max, ActuatorLimits::paper().m0.max);
  EXPECT_DOUBLE_EQ(r.time_with(FeasibilityIssue::kM0Range), 10.5);
  // And the needed m0 grows with V^2 (drag and lift are quadratic in speed at a fixed glide angle)
  fast.velocity *= 2.0;
  const auto r2 = check_feasibility(model(), ActuatorLimits::paper(), LinearGlide(fast), over(1.0));
  EXPECT_NEAR(r2.m0_max / r.m0_max, 4.0, 1e-6);
}

TEST(Feasibility, PitchNearVerticalIsFlagged) {
  LinearGlideParams steep;
  steep.velocity = {0.01, 0.0, 0.03};
  steep.theta = -1.5;
  const auto r = check_feasibility(model(), ActuatorLimits::paper(), LinearGlide(steep), over(5.0));
  EXPECT_DOUBLE_EQ(r.time_with(FeasibilityIssue::kPitchNearVertical), 5.5);
}

TEST(Feasibility, RejectsBadSettings) {
  const LinearGlide ref = linear_glide_reference();
  FeasibilitySettings s;
  s.dt = 0.0;
  EXPECT_THROW(check_feasibility(model(), ActuatorLimits::paper(), ref, s), std::invalid_argument);
  s = {};
  s.t_end = s.t_begin;
  EXPECT_THROW(check_feasibility(model(), ActuatorLimits::paper(), ref, s), std::invalid_argument);
}

TEST(Feasibility, PaperTrajectories) {
  // The report printed here is the one quoted in docs/references.md.
  const struct {
    const char* name;
    double t_end;
  } runs[] = {{"linear_glide", 600.0}, {"sawtooth", 600.0}, {"eq21", 420.0},
              {"eq22", 420.0},         {"pringle", 420.0},  {"ellipse", 420.0}};
  for (const auto& run : runs) {
    const auto ref = make_named_reference(run.name);
    const FeasibilityReport r = check_feasibility(model(), ActuatorLimits::paper(), *ref, over(run.t_end));
    std::cout << r.summary << "\n";
    // Then a steady glide exists exactly where the requested glide is steep enough: the
    // flattest glide found is steeper than every glide of the same sign that was not found
    // (the model's lift-to-drag ratio bounds the glide angle from below)
    double flattest_down = kPi, flattest_up = kPi, steepest_missing_down = 0.0, steepest_missing_up = 0.0;
    for (const FeasibilitySample& s : r.samples) {
      const double g = std::abs(s.glide_angle);
      if (s.glide_angle < 0.0) {
        (s.has_glide ? flattest_down : steepest_missing_down) =
            s.has_glide ? std::min(flattest_down, g) : std::max(steepest_missing_down, g);
      } else {
        (s.has_glide ? flattest_up : steepest_missing_up) =
            s.has_glide ? std::min(flattest_up, g) : std::max(steepest_missing_up, g);
      }
      // and a glider descends heavy and climbs light
      if (s.has_glide) {
        EXPECT_EQ(s.m0 > 0.0, s.glide_angle < 0.0) << run.name << " t = " << s.t;
      }
    }
    EXPECT_GT(flattest_down, steepest_missing_down) << run.name;
    EXPECT_GT(flattest_up, steepest_missing_up) << run.name;
  }
  // The linear glide asks for one constant steady glide
  const auto lin = check_feasibility(model(), ActuatorLimits::paper(), linear_glide_reference(), over(600.0));
  EXPECT_NEAR(lin.m0_min, lin.m0_max, 1e-12);
  EXPECT_NEAR(lin.rp1_min, lin.rp1_max, 1e-12);
  // The sawtooth turns level at t = 90 s, 270 s, ...: no steady glide there
  const auto saw = check_feasibility(model(), ActuatorLimits::paper(), sawtooth_reference(), over(600.0));
  for (const double t : {90.0, 180.0, 270.0}) EXPECT_TRUE(flagged_at(saw, FeasibilityIssue::kNoSteadyGlide, t)) << t;
}
