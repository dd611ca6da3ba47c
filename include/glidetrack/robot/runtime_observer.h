// SPDX-License-Identifier: BSD-3-Clause
// What a run shows as it goes: the rows and events of a log, handed to whoever watches it live
// (the telemetry server, telemetry_server.h). The robot runtime and the simulated robot server
// call an observer from their control thread, so an observer must never block, and its row()
// allocates nothing: it copies the row and returns. A slow consumer loses rows; the run does
// not wait for it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace glidetrack {

class RowObserver {
 public:
  virtual ~RowObserver() = default;
  /// Once, before the first row: the log's column names, in row order.
  virtual void begin(const std::vector<std::string>& columns) = 0;
  /// Every row as logged (n = columns().size()). Must not block. An observer that records
  /// (robot/mcap_recorder.h) may throw LogWriteError: the runtime ends the run as a failed log
  /// write.
  virtual void row(const double* values, std::size_t n) = 0;
  /// An event line at run time t [s] (connection, failsafe, end). Must not block.
  virtual void event(double t, const std::string& text) = 0;
  /// After the last row.
  virtual void end() = 0;
};

}  // namespace glidetrack
