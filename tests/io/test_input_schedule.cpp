// SPDX-License-Identifier: BSD-3-Clause
// Piecewise-constant open-loop schedules.
#include <gtest/gtest.h>

#include "glidetrack/loop/input_schedule.h"

#include <cmath>
#include <vector>

using namespace glidetrack;

namespace {
InputSchedule three_rows() {
  return InputSchedule(std::vector<ScheduleRow>{{0.0, {0.01, 0.0, 0.0}}, {10.0, {0.02, 0.01, 0.0}}, {25.5, {0.0, 0.0, 0.5}}});
}
}  // namespace

TEST(InputSchedule, EachRowHoldsUntilTheNextAndTheLastRowToTheEnd) {
  const InputSchedule s = three_rows();
  EXPECT_EQ(s.at(0.0).m0, 0.01);
  EXPECT_EQ(s.at(9.999).m0, 0.01);
  EXPECT_EQ(s.at(10.0).m0, 0.02);
  EXPECT_EQ(s.at(25.4).rp1, 0.01);
  EXPECT_EQ(s.at(25.5).delta, 0.5);
  EXPECT_EQ(s.at(1e9).delta, 0.5);
}

TEST(InputSchedule, ControlInstantsComputedAsKTimesPeriodLandOnTheirRow) {
  // Given a row at t = 0.9 and a control period of 0.3 s, whose third instant 3 * 0.3
  // rounds to 0.8999999999999999
  const InputSchedule s(std::vector<ScheduleRow>{{0.0, {0.0, 0.0, 0.0}}, {0.9, {1.0, 0.0, 0.0}}});
  const double period = 0.3;
  ASSERT_LT(3 * period, 0.9);
  // When that instant is looked up
  // Then the row at 0.9 is in effect, but not one period earlier
  EXPECT_EQ(s.at(3 * period).m0, 1.0);
  EXPECT_EQ(s.at(2 * period).m0, 0.0);
}

TEST(InputSchedule, CursorAgreesWithBinarySearchForAnyQueryOrder) {
  const InputSchedule s = three_rows();
  InputSchedule::Cursor c = s.cursor();
  for (int k = 0; k <= 400; ++k) {
    const double t = 0.1 * k;
    EXPECT_EQ(c.at(t).m0, s.at(t).m0) << t;
    EXPECT_EQ(c.index(), s.row_index(t));
  }
  // Going back in time is still correct.
  EXPECT_EQ(c.at(3.0).m0, 0.01);
  EXPECT_EQ(c.at(12.0).m0, 0.02);
}

TEST(InputSchedule, RejectsSchedulesThatAreNotPiecewiseConstantFromZero) {
  using Rows = std::vector<ScheduleRow>;
  EXPECT_THROW(InputSchedule(Rows{}), std::invalid_argument);
  EXPECT_THROW(InputSchedule(Rows{{1.0, {}}}), std::invalid_argument);
  EXPECT_THROW(InputSchedule(Rows{{0.0, {}}, {5.0, {}}, {5.0, {}}}), std::invalid_argument);
  EXPECT_THROW(InputSchedule(Rows{{0.0, {}}, {5.0, {}}, {4.0, {}}}), std::invalid_argument);
  EXPECT_THROW(InputSchedule(Rows{{0.0, {NAN, 0.0, 0.0}}}), std::invalid_argument);
}
