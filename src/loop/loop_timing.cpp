// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/loop/loop_timing.h"

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <stdexcept>

namespace glidetrack {

bool sleep_until_monotonic(double t) {
  if (!std::isfinite(t)) return true;
  timespec ts{};
  const double sec = std::floor(t);
  ts.tv_sec = static_cast<time_t>(sec);
  ts.tv_nsec = static_cast<long>((t - sec) * 1e9);
  if (ts.tv_nsec >= 1000000000L) {
    ts.tv_sec += 1;
    ts.tv_nsec -= 1000000000L;
  }
  for (;;) {
    const int rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    if (rc == 0) return true;
    if (rc == EINTR) return false;
    return true;  // EINVAL etc.: nothing sensible to wait for
  }
}

DeadlineGrid::DeadlineGrid(double t0, double period) : t0_(t0), period_(period) {
  if (!(std::isfinite(t0) && std::isfinite(period) && period > 0.0))
    throw std::invalid_argument("deadline grid needs a finite start and a period > 0");
}

long DeadlineGrid::advance(double now) {
  const long next = k_ + 1;
  auto late = [&](long k) { return deadline_of(k) < now - 1e-9 * period_; };  // false for a NaN now
  k_ = next;
  if (k_ >= kMaxIndex || !late(k_)) return 0;
  // Stay on the grid: a late cycle skips whole periods instead of shifting the grid. The first
  // deadline ahead of `now` is computed, not searched for, so a clock that jumps far ahead
  // costs no more than one that is a period late; the index saturates at kMaxIndex.
  const double k = std::ceil((now - t0_) / period_ - 1e-9);
  long target = k < static_cast<double>(kMaxIndex) ? std::max(next, static_cast<long>(k)) : kMaxIndex;
  // Settle the rounding of the division on the same test as the deadlines themselves.
  for (int i = 0; i < 4 && target > next && !late(target - 1); ++i) --target;
  for (int i = 0; i < 4 && target < kMaxIndex && late(target); ++i) ++target;
  k_ = target;
  return target - next;
}

Percentiles percentiles(const std::vector<double>& values) {
  Percentiles p;
  p.count = static_cast<long>(values.size());
  if (values.empty()) return p;
  std::vector<double> v = values;
  std::sort(v.begin(), v.end());
  auto rank = [&](double q) {
    const double r = std::ceil(q * static_cast<double>(v.size()));
    const std::size_t i = r < 1.0 ? 0 : static_cast<std::size_t>(r) - 1;
    return v[std::min(i, v.size() - 1)];
  };
  p.p50 = rank(0.50);
  p.p99 = rank(0.99);
  p.max = v.back();
  return p;
}

LoopTimingStats::LoopTimingStats(double period, std::size_t reserve_cycles, bool paced)
    : period_(period), paced_(paced), capacity_(std::min(reserve_cycles, kMaxTimingSamples)) {
  lateness_.reserve(capacity_);
  period_error_.reserve(capacity_);
  compute_.reserve(capacity_);
}

void LoopTimingStats::record(double deadline, double start, double end, long skipped) {
  ++cycles_;
  // Percentiles are of the first `capacity_` cycles: the vectors never grow past what was reserved.
  const bool keep = compute_.size() < capacity_;
  if (keep) compute_.push_back(end - start);
  if (!paced_) return;
  if (keep) lateness_.push_back(start - deadline);
  // After skipped deadlines the expected interval is a whole number of periods.
  if (has_last_ && keep)
    period_error_.push_back(std::abs(start - last_start_ - period_ * static_cast<double>(1 + last_skipped_)));
  last_start_ = start;
  last_skipped_ = skipped;
  has_last_ = true;
  if (end > deadline + period_) ++overruns_;
  skipped_ += skipped;
}

TimingSummary LoopTimingStats::summary() const {
  TimingSummary s;
  s.start_lateness = percentiles(lateness_);
  s.period_error = percentiles(period_error_);
  s.compute = percentiles(compute_);
  s.cycles = cycles_;
  s.overruns = overruns_;
  s.skipped_deadlines = skipped_;
  return s;
}

}  // namespace glidetrack
