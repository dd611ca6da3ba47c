// SPDX-License-Identifier: BSD-3-Clause
// Open-loop input schedule: piecewise-constant inputs (m0 [kg], rp1 [m], delta [rad]) that
// switch at given times [s]. Row i holds from t_i until the next row's time; the last row
// holds to the end of the run. The command source of an open-loop run (run_simulation, loop/run_loop.h).
#pragma once

#include <cstddef>
#include <vector>

#include "glidetrack/model/state.h"

namespace glidetrack {

struct ScheduleRow {
  double t = 0.0;  ///< time the row takes effect [s]
  Input u;         ///< commanded inputs from t on
};

class InputSchedule {
 public:
  /// A row takes effect at every time t >= row.t - kTimeTolerance * max(1, |row.t|), so control
  /// instants computed as k * period land on the row they are meant to, despite rounding.
  static constexpr double kTimeTolerance = 1e-9;

  /// Throws std::invalid_argument unless there is at least one row, the first row has t = 0,
  /// times strictly increase and every value is finite.
  explicit InputSchedule(std::vector<ScheduleRow> rows);

  const std::vector<ScheduleRow>& rows() const { return rows_; }

  /// Index of the row in effect at time t (0 for t before the first row). Binary search.
  std::size_t row_index(double t) const;
  /// Inputs in effect at time t. Allocates nothing.
  const Input& at(double t) const { return rows_[row_index(t)].u; }

  /// Allocation-free lookup for non-decreasing query times (a simulation): amortised O(1).
  /// Holds a pointer to the schedule, which must outlive it. Going back in time restarts
  /// the search from the first row, so any query order is still correct.
  class Cursor {
   public:
    explicit Cursor(const InputSchedule& schedule) : schedule_(&schedule) {}
    const Input& at(double t);
    std::size_t index() const { return index_; }

   private:
    const InputSchedule* schedule_;
    std::size_t index_ = 0;
  };
  Cursor cursor() const { return Cursor(*this); }

 private:
  bool reached(std::size_t i, double t) const;
  std::vector<ScheduleRow> rows_;
};

}  // namespace glidetrack
