// SPDX-License-Identifier: BSD-3-Clause
// The files a process has read. Every file reader of the library (ConfigNode::load_file for
// YAML, read_csv for CSV) records the path it opened and the SHA-256 of the exact bytes it
// read, so run.json can name every input of a run: the study, and the vehicle, preset,
// tank, sensor, estimator and log files it pulled in. Thread-safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace glidetrack {

struct InputFile {
  std::string path;    ///< as opened (relative paths relative to the working directory)
  std::string sha256;  ///< of the bytes read, lower-case hex
  std::uint64_t bytes = 0;
};

/// What reading an input file gave.
enum class InputRead { kOk, kTooLarge, kRefused };

/// Reads the regular file at `path` into `bytes`, at most `max_bytes` of them. Anything else
/// (a directory, a device such as /dev/zero, a FIFO, a socket) is refused before a byte is
/// read: the path is checked with stat(2), opened with O_NONBLOCK (so a FIFO never blocks the
/// open) and checked again on the opened descriptor. At most max_bytes + 1 bytes are read, so a
/// file over the limit costs no more than the limit. kRefused sets `got` to what the path is
/// ("a directory", "a path that does not exist", ...); kTooLarge leaves it empty.
InputRead read_regular_file(const std::string& path, std::size_t max_bytes, std::string& bytes, std::string& got);
/// The checks and the open of read_regular_file: a read-only, blocking descriptor of the
/// regular file at `path`, or -1 with `got` set.
int open_regular_file(const std::string& path, std::string& got);

/// Records that `path` was read with content `bytes`. A file read again with the same bytes
/// is recorded once; read with other bytes (changed on disk meanwhile), it is recorded again.
void record_input_file(const std::string& path, const std::string& bytes);

/// Every file recorded so far, in the order first read.
std::vector<InputFile> recorded_input_files();

/// Forgets every recorded file (for tests and for a process that runs several jobs).
void clear_recorded_input_files();

}  // namespace glidetrack
