// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/robot/mcap_recorder.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "glidetrack/robot/failsafe.h"

namespace glidetrack {

namespace {

long index_of(const std::vector<std::string>& columns, const char* name) {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<long>(i);
  return -1;
}

McapLogLevel level_of(const std::string& text) {
  return text.rfind("failsafe", 0) == 0 ? McapLogLevel::kError : McapLogLevel::kInfo;
}

}  // namespace

McapRecorder::McapRecorder(const std::string& path, long flush_rows) : writer_(path), flush_rows_(flush_rows) {
  if (flush_rows_ < 1) throw std::invalid_argument("McapRecorder: flush_rows must be >= 1");
}

McapRecorder::~McapRecorder() {
  try {
    end();
  } catch (const std::exception&) {
    // The file holds every chunk written before; end() called by the runtime reports errors.
  }
}

void McapRecorder::begin(const std::vector<std::string>& columns) {
  LogMcapSettings s;
  s.state_is_estimate = true;  // the runtime logs its estimate in the state columns
  s.failsafe_names = failsafe_reason_names();
  log_ = std::make_unique<LogMcap>(writer_, columns, s);
  events_ = std::make_unique<McapEvents>(writer_, "");
  t_column_ = index_of(columns, "t");
  t_unix_column_ = index_of(columns, "t_unix");
  writer_.add_metadata("glidetrack", {{"command", "run-robot"}, {"recorded", "live"}});
}

// As export computes it: the start in whole nanoseconds, plus t in nanoseconds.
std::uint64_t McapRecorder::stamp(double t) const {
  const double s = start_unix_s_ > 0.0 ? start_unix_s_ : 0.0;
  const double whole = std::floor(s);
  const std::uint64_t start =
      static_cast<std::uint64_t>(whole) * 1000000000u + static_cast<std::uint64_t>(std::llround((s - whole) * 1e9));
  return start + (std::isfinite(t) && t > 0.0 ? static_cast<std::uint64_t>(std::llround(t * 1e9)) : 0u);
}

// An event's time as events.log writes it, to the millisecond.
double McapRecorder::event_time(double t) { return std::isfinite(t) ? std::round(t * 1e3) / 1e3 : 0.0; }

void McapRecorder::row(const double* values, std::size_t n) {
  if (!log_ || closed_) return;
  const double t = t_column_ >= 0 ? values[t_column_] : 0.0;
  if (!started_) {
    started_ = true;
    const double unix_now =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    const double t_unix = t_unix_column_ >= 0 ? values[t_unix_column_] : unix_now;
    start_unix_s_ = (std::isfinite(t_unix) ? t_unix : unix_now) - (std::isfinite(t) ? t : 0.0);
    write_ned_frame(writer_, stamp(0.0));
    for (const auto& [te, text] : pending_) events_->write(stamp(te), level_of(text), text, "run-robot", "", 0);
    pending_.clear();
  }
  log_->write_row(values, n, stamp(t));
  if (++rows_ % flush_rows_ == 0) writer_.flush();
}

void McapRecorder::event(double t, const std::string& text) {
  if (!events_ || closed_) return;
  if (!started_) {
    pending_.emplace_back(event_time(t), text);
    return;
  }
  events_->write(stamp(event_time(t)), level_of(text), text, "run-robot", "", 0);
}

void McapRecorder::end() {
  if (closed_) return;
  closed_ = true;
  if (events_ && !pending_.empty()) {
    // A run that never logged a row: its events at the time the recorder saw them.
    start_unix_s_ = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    for (const auto& [te, text] : pending_) events_->write(stamp(te), level_of(text), text, "run-robot", "", 0);
    pending_.clear();
  }
  writer_.close();
}

}  // namespace glidetrack
