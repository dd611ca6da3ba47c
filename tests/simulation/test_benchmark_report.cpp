// SPDX-License-Identifier: BSD-3-Clause
// The ranking of the report (simulation/benchmark_report.h): each controller against the best
// other, and a failed run loses.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "benchmark_files.h"
#include "glidetrack/simulation/benchmark_report.h"
#include "glidetrack/simulation/tracking.h"

using namespace glidetrack;

TEST(Benchmark, RatiosCompareWithTheBestOtherAndAFailedRunLoses) {
  CaseResult r;
  for (double e : {1.0, 2.0, 4.0}) {
    ControllerOutcome o;
    o.e_rho = e;
    o.completed = true;
    r.outcomes.push_back(o);
  }
  std::vector<double> q = ratios_to_best_other(r);
  EXPECT_DOUBLE_EQ(q[0], 0.5);
  EXPECT_DOUBLE_EQ(q[1], 2.0);
  EXPECT_DOUBLE_EQ(q[2], 4.0);
  q = ratios_to_best_other(r, {1, 2});  // against the better of controllers 1 and 2
  EXPECT_DOUBLE_EQ(q[0], 0.5);
  EXPECT_DOUBLE_EQ(q[1], 0.5);
  r.outcomes[0].completed = false;
  q = ratios_to_best_other(r);
  EXPECT_TRUE(std::isinf(q[0]));
  EXPECT_DOUBLE_EQ(q[1], 0.5);
}

TEST(Benchmark, TheWorstCaseLogsAreCountedOverTheLongestFamilyDrawn) {
  // Given the shipped benchmark: 4 controllers, 2 worst cases each, families of 600 s and 420 s
  // at 10 Hz,
  const BenchmarkSpec spec = glidetrack::test::spec_with();
  // when a split of 500 cases is reported, then up to 2 x 4 cases are logged with every
  // controller, each log of up to 6001 rows of the tracking columns;
  LogSet logs = worst_case_logs(spec, 500);
  EXPECT_EQ(logs.count, 32.0);
  EXPECT_EQ(logs.rows, 6001.0);
  EXPECT_EQ(logs.columns, tracking_log_columns().size());
  // a split of 3 cases logs each of them with every controller;
  EXPECT_EQ(worst_case_logs(spec, 3).count, 12.0);
  // and a family that is never drawn does not count, however long.
  const BenchmarkSpec tank = glidetrack::test::spec_with({{"straight: \\{weight: 1\\}", "straight: {weight: 0}"},
                                                          {"yoyo: \\{weight: 1\\}", "yoyo: {weight: 0}"},
                                                          {"sawtooth: \\{weight: 0\\.5\\}", "sawtooth: {weight: 0}"},
                                                          {"helix: \\{weight: 1\\}", "helix: {weight: 0}"},
                                                          {"waypoints: \\{weight: 1\\}", "waypoints: {weight: 0}"}});
  EXPECT_EQ(worst_case_logs(tank, 500).rows, 4201.0);
}
