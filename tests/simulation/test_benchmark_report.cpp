// SPDX-License-Identifier: BSD-3-Clause
// The ranking of the report (simulation/benchmark_report.h): each controller against the best
// other, and a failed run loses.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "glidetrack/simulation/benchmark_report.h"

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
