// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/util/wall_clock.h"

#include <time.h>

#include <cmath>
#include <cstdio>

namespace glidetrack {

namespace {

double seconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

WallClockAnchor anchor_wall_clock() {
  // The system clock read between two reads of the monotonic one: the anchor's error is at most
  // half the time between those two, well under a microsecond.
  const double before = seconds(CLOCK_MONOTONIC);
  const double unix_s = seconds(CLOCK_REALTIME);
  const double after = seconds(CLOCK_MONOTONIC);
  return WallClockAnchor{unix_s, 0.5 * (before + after)};
}

std::string utc_iso8601(double unix_s) {
  // Years 0001 to 9999: what the four digits of ISO 8601's basic form hold.
  constexpr double kMin = -62135596800.0, kMax = 253402300800.0;
  if (!(std::isfinite(unix_s) && unix_s >= kMin && unix_s < kMax)) return "n/a";
  // Whole microseconds first (exact in a double up to 2^53 us, beyond year 2255 only to a few
  // us), so that 1797934503.123, stored as 1797934503.12299990654, reads .123, not .122.
  const long long us = std::llround(unix_s * 1e6);
  long long sec = us / 1000000, rem = us % 1000000;
  if (rem < 0) {
    rem += 1000000;
    --sec;
  }
  const time_t t = static_cast<time_t>(sec);
  tm utc{};
  if (gmtime_r(&t, &utc) == nullptr) return "n/a";
  char buf[96];  // room for any int fields, so no truncation warning
  std::snprintf(buf, sizeof(buf), "%04d-%02d-%02dT%02d:%02d:%02d.%03lldZ", utc.tm_year + 1900, utc.tm_mon + 1,
                utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, rem / 1000);
  return buf;
}

}  // namespace glidetrack
