// SPDX-License-Identifier: BSD-3-Clause
// Line splitting (line_buffer.h), the deadline grid and timing statistics (loop_timing.h),
// and the failsafe checks (failsafe.h).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "glidetrack/robot/failsafe.h"
#include "glidetrack/robot/line_buffer.h"
#include "glidetrack/loop/loop_timing.h"

using namespace glidetrack;

TEST(LineBuffer, SplitsLinesAcrossArbitraryChunks) {
  LineBuffer b;
  std::string_view line;
  b.append("0.3", 3);
  EXPECT_EQ(b.next_line(line), LineResult::kNone);
  b.append("5\n1,2", 5);
  ASSERT_EQ(b.next_line(line), LineResult::kLine);
  EXPECT_EQ(line, "0.35");
  EXPECT_EQ(b.next_line(line), LineResult::kNone);
  b.append(",3\n\n", 4);
  ASSERT_EQ(b.next_line(line), LineResult::kLine);
  EXPECT_EQ(line, "1,2,3");
  ASSERT_EQ(b.next_line(line), LineResult::kLine);
  EXPECT_EQ(line, "");
  EXPECT_EQ(b.next_line(line), LineResult::kNone);
  EXPECT_EQ(b.buffered(), 0u);
}

TEST(LineBuffer, AnOverlongLineIsDroppedAndReportedOnce) {
  // Given 3 * kMaxLineBytes bytes without a newline, then a newline and a normal line
  LineBuffer b;
  std::string_view line;
  const std::string junk(kMaxLineBytes, 'x');
  int overlong = 0;
  for (int i = 0; i < 3; ++i) {
    std::size_t taken = 0;
    while (taken < junk.size()) {
      taken += b.append(junk.data() + taken, junk.size() - taken);
      for (LineResult r = b.next_line(line); r != LineResult::kNone; r = b.next_line(line)) overlong += r == LineResult::kOverlong;
    }
  }
  b.append("\n0.5\n", 5);
  LineResult r = b.next_line(line);
  // Then the whole overlong line counts as one line, and the next line is intact
  if (r == LineResult::kOverlong) {
    ++overlong;
    r = b.next_line(line);
  }
  EXPECT_EQ(overlong, 1);
  ASSERT_EQ(r, LineResult::kLine);
  EXPECT_EQ(line, "0.5");
}

TEST(DeadlineGrid, DeadlinesStayOnTheGridOverAMillionPeriods) {
  DeadlineGrid g(5.0, 0.1);
  for (long k = 1; k <= 1000000; ++k) g.advance(g.deadline() - 0.05);
  // t_k = t0 + k T exactly as computed, no accumulated drift
  EXPECT_EQ(g.deadline(), 5.0 + 1000000.0 * 0.1);
}

TEST(DeadlineGrid, ALateCycleSkipsWholePeriods) {
  DeadlineGrid g(0.0, 0.1);
  // The cycle of deadline 0 ended at 0.35: deadlines 0.1, 0.2, 0.3 are gone
  EXPECT_EQ(g.advance(0.35), 3);
  EXPECT_NEAR(g.deadline(), 0.4, 1e-15);
  EXPECT_EQ(g.advance(0.41), 0);
  EXPECT_NEAR(g.deadline(), 0.5, 1e-15);
}

TEST(LoopTimingStats, ReportsLatenessJitterAndOverruns) {
  LoopTimingStats s(0.1, 16);
  // Starts 0, 1, 2, 30 ms late; the last cycle ends after the next deadline
  s.record(0.0, 0.000, 0.001, 0);
  s.record(0.1, 0.101, 0.102, 0);
  s.record(0.2, 0.202, 0.203, 0);
  s.record(0.3, 0.330, 0.450, 1);
  s.record(0.5, 0.500, 0.501, 0);
  const TimingSummary t = s.summary();
  EXPECT_EQ(t.cycles, 5);
  EXPECT_EQ(t.overruns, 1);
  EXPECT_EQ(t.skipped_deadlines, 1);
  EXPECT_NEAR(t.start_lateness.max, 0.030, 1e-12);
  EXPECT_NEAR(t.start_lateness.p50, 0.001, 1e-12);
  // Period errors: |0.101-0.1|, |0.101-0.1|, |0.128-0.1|, |0.170-0.2| (one skipped period)
  EXPECT_NEAR(t.period_error.max, 0.030, 1e-12);
  EXPECT_EQ(t.period_error.count, 4);
}

TEST(Percentiles, NearestRank) {
  std::vector<double> v;
  for (int i = 1; i <= 200; ++i) v.push_back(i);
  const Percentiles p = percentiles(v);
  EXPECT_EQ(p.p50, 100.0);
  EXPECT_EQ(p.p99, 198.0);
  EXPECT_EQ(p.max, 200.0);
  EXPECT_EQ(percentiles({}).count, 0);
}

namespace {
SensorFrame all_ok() {
  SensorFrame f;
  f.reset_status();
  for (auto& s : f.status) s = ReplyStatus::kOk;
  return f;
}
}  // namespace

TEST(FailsafeMonitor, SensorTimeoutFiresJustAfterTheTimeout) {
  FailsafeSettings s;
  s.sensor_timeout = 0.5;
  FailsafeMonitor m(s);
  m.start(0.0);
  SensorFrame f = all_ok();
  EXPECT_EQ(m.check_sensors(0.0, f), FailsafeReason::kNone);
  // Given depth replies stop after t = 0
  f.at(SensorChannel::kDepth) = ReplyStatus::kTimeout;
  // Then the monitor is quiet up to the timeout and fires once it is exceeded
  EXPECT_EQ(m.check_sensors(0.5, f), FailsafeReason::kNone);
  EXPECT_EQ(m.check_sensors(0.5001, f), FailsafeReason::kSensorTimeout);
  EXPECT_EQ(m.culprit(), SensorChannel::kDepth);
  // Optional channels (tags, inputs) never time out
  SensorFrame g = all_ok();
  g.at(SensorChannel::kTags) = ReplyStatus::kMalformed;
  g.at(SensorChannel::kInputs) = ReplyStatus::kNotAvailable;
  FailsafeMonitor m2(s);
  m2.start(0.0);
  EXPECT_EQ(m2.check_sensors(100.0, g), FailsafeReason::kNone);
}

TEST(FailsafeMonitor, NonFiniteMeasurementFiresAtOnce) {
  FailsafeMonitor m(FailsafeSettings{});
  m.start(0.0);
  SensorFrame f = all_ok();
  f.at(SensorChannel::kTags) = ReplyStatus::kNonFinite;
  EXPECT_EQ(m.check_sensors(0.1, f), FailsafeReason::kNonFiniteMeasurement);
  EXPECT_EQ(m.culprit(), SensorChannel::kTags);
}

TEST(FailsafeMonitor, TheFirstTriggerLatchesUntilTheNextStart) {
  FailsafeMonitor m(FailsafeSettings{});
  m.start(0.0);
  m.trigger(FailsafeReason::kSensorTimeout, 1.0, "first");
  m.trigger(FailsafeReason::kOutsideTank, 2.0, "second");
  EXPECT_EQ(m.reason(), FailsafeReason::kSensorTimeout);
  EXPECT_EQ(m.trigger_time(), 1.0);
  EXPECT_EQ(m.message(), "first");
  m.start(5.0);
  EXPECT_FALSE(m.active());
}

TEST(FailsafeMonitor, TankCheckUsesTheMarginOnEverySide) {
  FailsafeSettings s;  // 4.6 x 3.1 x 1.2 m tank
  s.tank_margin = 0.25;
  FailsafeMonitor m(s);
  Vector12 x = Vector12::Zero();
  x[kX] = 2.54;
  EXPECT_EQ(m.check_estimate(x), FailsafeReason::kNone);
  x[kX] = 2.56;
  EXPECT_EQ(m.check_estimate(x), FailsafeReason::kOutsideTank);
  x[kX] = 0.0;
  x[kY] = -1.55 - 0.26;
  EXPECT_EQ(m.check_estimate(x), FailsafeReason::kOutsideTank);
  x[kY] = 0.0;
  x[kZ] = -0.26;  // above the surface
  EXPECT_EQ(m.check_estimate(x), FailsafeReason::kOutsideTank);
  x[kZ] = 1.44;
  EXPECT_EQ(m.check_estimate(x), FailsafeReason::kNone);
  x[kZ] = 1.46;  // below the floor
  EXPECT_EQ(m.check_estimate(x), FailsafeReason::kOutsideTank);
  x[kZ] = 0.5;
  x[kV1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(m.check_estimate(x), FailsafeReason::kOutsideTank);
}

TEST(FailsafeMonitor, NonFiniteCommandIsCaught) {
  EXPECT_EQ(FailsafeMonitor::check_command({0.0, 0.0, 0.0}), FailsafeReason::kNone);
  EXPECT_EQ(FailsafeMonitor::check_command({0.0, std::nan(""), 0.0}), FailsafeReason::kNonFiniteCommand);
  EXPECT_EQ(FailsafeMonitor::check_command({std::numeric_limits<double>::infinity(), 0.0, 0.0}),
            FailsafeReason::kNonFiniteCommand);
}
