// SPDX-License-Identifier: BSD-3-Clause
// Absolute time of util/wall_clock.h: the UTC text of a Unix time is the calendar's (leap days,
// the epoch, times before it), to the millisecond, and the anchor of the monotonic clock gives
// the system clock's time at the instant it was read and runs with the monotonic clock after.
#include <gtest/gtest.h>

#include <time.h>

#include <cmath>
#include <limits>
#include <regex>
#include <string>

#include "glidetrack/util/wall_clock.h"

using namespace glidetrack;

namespace {

double now(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

TEST(WallClock, TheUtcTextIsTheCalendarsToTheMillisecond) {
  // Given Unix times whose UTC dates are known (Python's datetime.fromtimestamp(t, utc) agrees),
  // when written, then each reads as ISO 8601 with milliseconds and a Z.
  EXPECT_EQ(utc_iso8601(0.0), "1970-01-01T00:00:00.000Z");
  EXPECT_EQ(utc_iso8601(1797934503.123), "2026-12-22T10:15:03.123Z");  // stored as ...03.12299990654
  EXPECT_EQ(utc_iso8601(1797934503.9999), "2026-12-22T10:15:03.999Z");  // truncated, not rounded up
  EXPECT_EQ(utc_iso8601(951782400.0), "2000-02-29T00:00:00.000Z");     // a leap day
  EXPECT_EQ(utc_iso8601(-0.5), "1969-12-31T23:59:59.500Z");            // before the epoch
  EXPECT_EQ(utc_iso8601(253402300799.0), "9999-12-31T23:59:59.000Z");  // the last second of 9999
}

TEST(WallClock, ATimeOutsideTheFourDigitYearsReadsNotAvailable) {
  // Given times no four-digit year holds, or no time at all, when written, then they read "n/a".
  EXPECT_EQ(utc_iso8601(253402300800.0), "n/a");
  EXPECT_EQ(utc_iso8601(-62135596801.0), "n/a");
  EXPECT_EQ(utc_iso8601(std::numeric_limits<double>::quiet_NaN()), "n/a");
  EXPECT_EQ(utc_iso8601(std::numeric_limits<double>::infinity()), "n/a");
}

TEST(WallClock, TheAnchorIsTheSystemClockAtItsMonotonicInstant) {
  // Given both clocks read around the anchor
  const double real_before = now(CLOCK_REALTIME), mono_before = now(CLOCK_MONOTONIC);
  const WallClockAnchor a = anchor_wall_clock();
  const double real_after = now(CLOCK_REALTIME), mono_after = now(CLOCK_MONOTONIC);
  // Then the anchor lies between the reads on both clocks (a step of the system clock between
  // them aside, which the generous margin of 1 s covers)
  EXPECT_GE(a.monotonic_s, mono_before);
  EXPECT_LE(a.monotonic_s, mono_after);
  EXPECT_GE(a.unix_s, real_before - 1.0);
  EXPECT_LE(a.unix_s, real_after + 1.0);
  // And a later monotonic instant maps to the anchor's Unix time plus the monotonic time since
  EXPECT_EQ(a.unix_of(a.monotonic_s), a.unix_s);
  EXPECT_NEAR(a.unix_of(a.monotonic_s + 12.5) - a.unix_s, 12.5, 1e-6);
  // And its text is a UTC time of this century
  EXPECT_TRUE(std::regex_match(utc_iso8601(a.unix_s), std::regex(R"(20\d\d-\d\d-\d\dT\d\d:\d\d:\d\d\.\d\d\dZ)")))
      << utc_iso8601(a.unix_s);
}
