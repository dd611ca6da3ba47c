// SPDX-License-Identifier: BSD-3-Clause
// A run recorded live as MCAP (run-robot --mcap; docs/robot.md, "Opening a run in Foxglove and
// PlotJuggler"): every row and event of the runtime, as it is logged, on the channels that
// `glidetrack export` writes (loop/log_mcap.h), so the live file and an export of log.csv hold
// the same messages at the same times.
//
// Log time is the mission start plus t: the Unix time of the first row's cycle (its t_unix
// column, run.json's mission_start_unix_s) minus that row's t, as export reads it from run.json.
// Events (at the millisecond events.log gives them) that come before the first row wait for it. The open chunk is written to the file
// every flush_rows rows (and at the end), so a killed runtime loses at most that many rows of
// the MCAP file; its chunks before that stay readable by a reader that reads without the index
// (`mcap recover`). A failed write throws LogWriteError from row(), which the runtime treats as
// a failed log write (failsafe log_write).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "glidetrack/io/mcap_writer.h"
#include "glidetrack/loop/log_mcap.h"
#include "glidetrack/robot/runtime_observer.h"

namespace glidetrack {

class McapRecorder : public RowObserver {
 public:
  /// Creates `path` at once (std::runtime_error if it cannot be opened). flush_rows >= 1.
  McapRecorder(const std::string& path, long flush_rows = 10);
  ~McapRecorder() override;

  void begin(const std::vector<std::string>& columns) override;
  /// Allocates nothing once the chunk and the message text have grown to their working size.
  void row(const double* values, std::size_t n) override;
  void event(double t, const std::string& text) override;
  /// Writes what is pending and the summary, and closes the file (LogWriteError on failure).
  void end() override;

  const std::string& path() const { return writer_.path(); }
  std::uint64_t messages() const { return writer_.messages(); }

 private:
  std::uint64_t stamp(double t) const;
  static double event_time(double t);
  McapWriter writer_;
  long flush_rows_;
  std::unique_ptr<LogMcap> log_;
  std::unique_ptr<McapEvents> events_;
  long t_column_ = -1, t_unix_column_ = -1;
  bool started_ = false;       // the first row has set the start
  double start_unix_s_ = 0.0;  // Unix time of t = 0 [s]
  long rows_ = 0;
  std::vector<std::pair<double, std::string>> pending_;  // events before the first row
  bool closed_ = false;
};

}  // namespace glidetrack
