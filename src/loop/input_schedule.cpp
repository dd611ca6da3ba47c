// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/loop/input_schedule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace glidetrack {

InputSchedule::InputSchedule(std::vector<ScheduleRow> rows) : rows_(std::move(rows)) {
  if (rows_.empty()) throw std::invalid_argument("input schedule: needs at least one row");
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const ScheduleRow& r = rows_[i];
    const std::string where = "input schedule row " + std::to_string(i);
    if (!(std::isfinite(r.t) && std::isfinite(r.u.m0) && std::isfinite(r.u.rp1) && std::isfinite(r.u.delta)))
      throw std::invalid_argument(where + ": values must be finite");
    if (i == 0 && r.t != 0.0) throw std::invalid_argument(where + ": the first row must have t = 0");
    if (i > 0 && !(r.t > rows_[i - 1].t)) throw std::invalid_argument(where + ": times must strictly increase");
  }
}

bool InputSchedule::reached(std::size_t i, double t) const {
  const double ti = rows_[i].t;
  return t >= ti - kTimeTolerance * std::max(1.0, std::abs(ti));
}

std::size_t InputSchedule::row_index(double t) const {
  // Last row whose time has been reached.
  std::size_t lo = 0, hi = rows_.size();  // answer in [lo, hi)
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (reached(mid, t))
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

const Input& InputSchedule::Cursor::at(double t) {
  const InputSchedule& s = *schedule_;
  if (!s.reached(index_, t)) index_ = 0;
  while (index_ + 1 < s.rows_.size() && s.reached(index_ + 1, t)) ++index_;
  return s.rows_[index_].u;
}

}  // namespace glidetrack
