// SPDX-License-Identifier: BSD-3-Clause
// The feasibility labels of the runner (simulation/benchmark_run.h) agree with the steady-glide
// check.
#include <gtest/gtest.h>

#include "benchmark_files.h"
#include "glidetrack/model/glider_model.h"
#include "glidetrack/references/feasibility.h"
#include "glidetrack/simulation/benchmark_run.h"

using namespace glidetrack;
using glidetrack::test::spec_with;

TEST(Benchmark, StraightGlidesYoyosAndHelicesOfTheModelHoldTheirSteadyGlideAndTankShapesCannot) {
  // With the plant equal to the model, the straight glides, yo-yos and helices ask for steady
  // glides the model has, at the pitch it holds there; only a steep fast glide may need more
  // r_p1 or m0 than the limits give. The tank-scale shapes glide flatter than the model can.
  const BenchmarkSpec spec =
      spec_with({{"hydrodynamics: 0\\.2", "hydrodynamics: 0"}, {"masses: 0\\.05", "masses: 0"},
                 {"inertias: 0\\.05", "inertias: 0"}, {"m_w: 0\\.1", "m_w: 0"}, {"r_w3: 0\\.1", "r_w3: 0"},
                 {"figure_eight: \\{weight: 0\\.25", "figure_eight: {weight: 1"},
                 {"ellipse: \\{weight: 0\\.25", "ellipse: {weight: 1"}});
  int checked[kReferenceFamilies] = {}, feasible[kReferenceFamilies] = {};
  for (long k = 0; k < 120; ++k) {
    const BenchmarkCase c = generate_case(spec, Split::kTest, k);
    const FeasibilityLabel label = label_case(spec, c);
    const int f = static_cast<int>(c.family);
    ++checked[f];
    feasible[f] += label.feasible ? 1 : 0;
    // The label is the steady-glide check's verdict on the share of the run it flags.
    FeasibilitySettings fs = spec.feasibility;
    fs.t_end = c.run.sim.duration;
    const FeasibilityReport rep = check_feasibility(GliderModel(c.plant), spec.sim.limits, *c.reference, fs);
    EXPECT_NEAR(label.flagged_share, rep.flagged_time / (static_cast<double>(rep.samples.size()) * fs.dt), 1e-12);
    EXPECT_EQ(label.feasible, label.flagged_share <= spec.max_flagged_share);
    switch (c.family) {
      case ReferenceFamily::kStraight:
      case ReferenceFamily::kHelix:
        EXPECT_EQ(rep.time_with(FeasibilityIssue::kNoSteadyGlide), 0.0) << c.id << " " << c.description;
        EXPECT_EQ(rep.time_with(FeasibilityIssue::kPitchMismatch), 0.0) << c.id << " " << c.description;
        break;
      case ReferenceFamily::kYoyo:  // level only at the turns, a few seconds each
        EXPECT_LT(rep.time_with(FeasibilityIssue::kNoSteadyGlide), 0.08 * c.run.sim.duration) << c.id;
        break;
      case ReferenceFamily::kFigureEight:
      case ReferenceFamily::kEllipse:
        EXPECT_FALSE(label.feasible) << c.id << " " << c.description;
        EXPECT_GT(rep.time_with(FeasibilityIssue::kNoSteadyGlide), 0.2 * c.run.sim.duration) << c.id;
        break;
      default:
        break;
    }
  }
  for (int f : {0, 1, 3}) {
    EXPECT_GT(checked[f], 5) << f;
    EXPECT_GE(feasible[f], 0.8 * checked[f]) << f;
  }
  for (int f : {5, 6}) EXPECT_GT(checked[f], 5) << f;
}
