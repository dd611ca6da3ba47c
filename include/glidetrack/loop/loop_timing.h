// SPDX-License-Identifier: BSD-3-Clause
// Timing of the control loop: absolute deadlines on a fixed grid (t_k = t_0 + k T, so
// errors never accumulate into drift), and statistics of how well the loop kept them.
#pragma once

#include <cstddef>
#include <vector>

namespace glidetrack {

/// Sleeps until the CLOCK_MONOTONIC time t [s] (clock_nanosleep with TIMER_ABSTIME). Returns
/// false if a signal interrupted the sleep.
bool sleep_until_monotonic(double t);

/// The deadline grid t_k = t0 + k * period.
class DeadlineGrid {
 public:
  DeadlineGrid(double t0, double period);
  double period() const { return period_; }
  long index() const { return k_; }
  double deadline() const { return deadline_of(k_); }
  double deadline_of(long k) const { return t0_ + static_cast<double>(k) * period_; }
  /// Moves to the next deadline that is still ahead of `now`; returns how many deadlines were
  /// skipped because a cycle overran them (0 when the loop kept up, or for a NaN `now`).
  /// Constant time for any `now`; the index stops at kMaxIndex.
  long advance(double now);
  /// Largest deadline index (2^53: beyond it k * period is not exact).
  static constexpr long kMaxIndex = 9007199254740992L;

 private:
  double t0_;
  double period_;
  long k_ = 0;
};

/// p50 / p99 / max of a sample [s].
struct Percentiles {
  double p50 = 0.0;
  double p99 = 0.0;
  double max = 0.0;
  long count = 0;
};

/// Percentiles by nearest rank; all zero for an empty sample. Sorts a copy.
Percentiles percentiles(const std::vector<double>& values);

struct TimingSummary {
  Percentiles start_lateness;  ///< cycle start minus its deadline [s]
  Percentiles period_error;    ///< |start_k - start_{k-1} - T| [s]: the loop-period jitter
  Percentiles compute;         ///< cycle start to cycle end [s]
  long cycles = 0;
  long overruns = 0;           ///< cycles that ended after the next deadline
  long skipped_deadlines = 0;  ///< deadlines passed without a cycle
};

/// Most cycles whose timings are kept for the percentiles (24 MB); later cycles still count
/// toward cycles, overruns and skipped deadlines.
inline constexpr std::size_t kMaxTimingSamples = std::size_t{1} << 20;

/// Collects per-cycle timings; record() allocates nothing: the percentiles are of the first
/// min(reserve_cycles, kMaxTimingSamples) cycles.
class LoopTimingStats {
 public:
  /// `paced`: the loop waits for wall-clock deadlines. A loop that does not (a stepped
  /// simulated clock) records compute times only.
  explicit LoopTimingStats(double period, std::size_t reserve_cycles = 1024, bool paced = true);
  /// One cycle: its deadline, when it started and ended (same clock) [s], and how many
  /// deadlines were skipped after it.
  void record(double deadline, double start, double end, long skipped);
  TimingSummary summary() const;
  double period() const { return period_; }

 private:
  double period_;
  bool paced_;
  std::size_t capacity_;
  long cycles_ = 0;
  std::vector<double> lateness_, period_error_, compute_;
  double last_start_ = 0.0;
  bool has_last_ = false;
  long last_skipped_ = 0;
  long overruns_ = 0;
  long skipped_ = 0;
};

}  // namespace glidetrack
