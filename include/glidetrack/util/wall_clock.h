// SPDX-License-Identifier: BSD-3-Clause
// Absolute time for the records of a run: the Unix time of an instant of the monotonic clock,
// and its UTC text in ISO 8601.
//
// A loop is timed on the monotonic clock (loop/loop_timing.h), which the system clock's steps
// (NTP, a user setting the date) do not move. The anchor reads both clocks once, at the start
// of a run; from then on the Unix time of any monotonic instant is the anchor's Unix time plus
// the monotonic time since. So the absolute times of a run advance exactly with its loop, and
// a log can be lined up with a camera, a tank log or a ship's log by one offset.
#pragma once

#include <string>

namespace glidetrack {

struct WallClockAnchor {
  double unix_s = 0.0;       ///< CLOCK_REALTIME at the anchor [s since 1970-01-01T00:00:00Z]
  double monotonic_s = 0.0;  ///< CLOCK_MONOTONIC at the same instant [s]
  /// Unix time [s] of the monotonic instant `monotonic` [s].
  double unix_of(double monotonic) const { return unix_s + (monotonic - monotonic_s); }
};

/// Reads the system clock and the monotonic clock at (as near as two reads can) one instant.
WallClockAnchor anchor_wall_clock();

/// UTC text of a Unix time in ISO 8601 with milliseconds, "2026-12-22T10:15:03.123Z": the
/// time to the nearest microsecond, truncated to the millisecond.
/// "n/a" for a time that is not finite or not within years 0001-9999.
std::string utc_iso8601(double unix_s);

}  // namespace glidetrack
