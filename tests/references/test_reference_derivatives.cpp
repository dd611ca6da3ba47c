// SPDX-License-Identifier: BSD-3-Clause
// Every analytic derivative of every reference against central finite differences:
// P_dot against the difference of P, P_ddot against the difference of the analytic P_dot.
#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "glidetrack/references/linear_glide.h"
#include "glidetrack/references/lissajous.h"
#include "glidetrack/references/paper_references.h"
#include "glidetrack/references/sinusoidal.h"
#include "glidetrack/references/waypoints.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;

namespace {

constexpr double kRelTol = 1e-6;

struct Case {
  std::string label;
  std::shared_ptr<const Reference> ref;
  std::vector<double> times;
};

std::vector<double> times_in(double t0, double t1, int n) {
  std::vector<double> t;
  for (int i = 0; i < n; ++i) t.push_back(t0 + (t1 - t0) * (i + 0.37) / n);  // avoids knots at round times
  return t;
}

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const std::string& name : named_reference_names())
    cases.push_back({name, std::shared_ptr<const Reference>(make_named_reference(name)), times_in(-30.0, 900.0, 400)});

  LinearGlideParams lp;
  lp.p0 = {-2.0, 4.0, 1.0};
  lp.velocity = {0.1, -0.05, -0.02};
  lp.theta = 0.3;
  cases.push_back({"linear family", std::make_shared<LinearGlide>(lp), times_in(0.0, 500.0, 100)});

  SinusoidAxes axes;
  axes[0] = {0.5, 0.02, 0.3, -0.4, 0.11, 0.7};
  axes[1] = {-1.0, -0.01, -0.2, 0.25, 0.05, -1.3};
  axes[2] = {2.0, 0.0, 0.7, 0.1, 0.2, 2.0};
  axes[3] = {0.1, 0.0, 0.3, -0.5, 0.09, 0.4};
  cases.push_back({"sinusoidal family", std::make_shared<SinusoidalReference>(axes), times_in(-50.0, 700.0, 400)});

  LissajousParams q;
  q.centre = {0.4, -0.3};
  q.amplitude = {2.0, 1.3};
  q.omega = 0.03;
  q.phase = 0.2;
  q.z = {1.0, 0.001, -0.3, 0.2, 0.07, 0.0};
  q.theta = {0.0, 0.0, 0.1, -0.6, 0.07, 0.3};
  cases.push_back({"lissajous family", std::make_shared<LissajousReference>(q), times_in(-50.0, 700.0, 400)});

  std::vector<Waypoint> wp = {{0.0, {0.0, 0.0, 0.0, 0.0}},   {20.0, {1.0, 0.5, 0.6, -0.4}},
                              {45.0, {2.5, 0.2, 1.2, -0.5}}, {60.0, {3.0, -0.4, 1.0, 0.2}},
                              {95.0, {4.0, -1.0, 0.3, 0.45}}};
  for (const SplineEnd kind : {SplineEnd::kNatural, SplineEnd::kClamped}) {
    SplineEndConditions ends;
    ends.kind = kind;
    if (kind == SplineEnd::kClamped) ends.start_velocity << 0.05, 0.02, 0.03, -0.01;
    // Inside the table only: the spline is C2 there (the hold beyond it is tested separately).
    cases.push_back({kind == SplineEnd::kNatural ? "waypoints natural" : "waypoints clamped",
                     std::make_shared<WaypointReference>(wp, ends), times_in(0.1, 94.9, 300)});
  }
  return cases;
}

bool at_knot(const Reference& ref, double t, double h) {
  const auto* w = dynamic_cast<const WaypointReference*>(&ref);
  if (w == nullptr) return false;
  for (const Waypoint& p : w->points())
    if (std::abs(p.t - t) <= 2.0 * h) return true;
  return false;
}

}  // namespace

TEST(ReferenceDerivatives, AnalyticDerivativesMatchCentralDifferences) {
  // Given every reference, named and parametric
  const double h = 1e-3;
  for (const Case& c : all_cases()) {
    double worst_first = 0.0, worst_second = 0.0;
    for (const double t : c.times) {
      if (at_knot(*c.ref, t, h)) continue;
      // When P and P_dot are differenced over +-h
      const ReferenceSample s = c.ref->sample(t);
      const ReferenceSample sp = c.ref->sample(t + h);
      const ReferenceSample sm = c.ref->sample(t - h);
      const Eigen::Vector4d fd_first = (sp.P - sm.P) / (2.0 * h);
      const Eigen::Vector4d fd_second = (sp.P_dot - sm.P_dot) / (2.0 * h);
      // Then they agree with the analytic derivatives to a relative 1e-6
      const double e1 = (fd_first - s.P_dot).norm() / std::max(s.P_dot.norm(), 1e-9);
      const double e2 = (fd_second - s.P_ddot).norm() / std::max(s.P_ddot.norm(), 1e-9);
      const bool zero1 = s.P_dot.norm() == 0.0 && fd_first.norm() < 1e-12;
      const bool zero2 = s.P_ddot.norm() == 0.0 && fd_second.norm() < 1e-12;
      if (!zero1) {
        EXPECT_LT(e1, kRelTol) << c.label << " P_dot at t = " << t;
        worst_first = std::max(worst_first, e1);
      }
      if (!zero2) {
        EXPECT_LT(e2, kRelTol) << c.label << " P_ddot at t = " << t;
        worst_second = std::max(worst_second, e2);
      }
    }
    RecordProperty(c.label + " worst relative error P_dot", std::to_string(worst_first));
    RecordProperty(c.label + " worst relative error P_ddot", std::to_string(worst_second));
  }
}

TEST(ReferenceDerivatives, ComponentsAreCheckedSeparatelyToo) {
  // Given the sawtooth, whose y_d is constant and whose x_d is linear
  const SinusoidalReference ref = sawtooth_reference();
  const double h = 1e-3;
  for (const double t : times_in(0.0, 400.0, 200)) {
    const ReferenceSample s = ref.sample(t);
    const ReferenceSample sp = ref.sample(t + h), sm = ref.sample(t - h);
    // Then each component's derivative matches on its own, relative to its own size
    for (int i = 0; i < 4; ++i) {
      const double fd = (sp.P[i] - sm.P[i]) / (2.0 * h);
      const double fd2 = (sp.P_dot[i] - sm.P_dot[i]) / (2.0 * h);
      EXPECT_LE(std::abs(fd - s.P_dot[i]), kRelTol * std::abs(s.P_dot[i]) + 1e-12) << "axis " << i << " t " << t;
      EXPECT_LE(std::abs(fd2 - s.P_ddot[i]), kRelTol * std::abs(s.P_ddot[i]) + 1e-12) << "axis " << i << " t " << t;
    }
  }
}
