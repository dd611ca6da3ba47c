// SPDX-License-Identifier: BSD-3-Clause
// CSV files: the log writer and the one CSV reader of the project.
// The writer writes each row whole, so a log cut short by a stopped run is still complete
// and parseable up to its last row. Numbers are printed in the shortest form that
// round-trips exactly, so logs are exact and byte-identical run to run. Write errors are
// never ignored: a failed write (disk full, I/O error, file-size limit) throws
// LogWriteError, and the file is cut back to its last complete row, so it stays valid.
// Rows are buffered and written in blocks by default, which batch runs want; a log of a robot
// asks for every row to be written as it comes (LogPolicy), so that a killed process loses no
// row, and for the rows to be synced to storage every N rows, which bounds what a power cut
// loses.
// The reader reads columns by name and ignores every other column.
#pragma once

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "glidetrack/io/config_reader.h"

namespace glidetrack {

/// A log (or table) could not be written. The file holds its header and every complete row
/// written before the error.
class LogWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Logs that a run will write, as its size estimate counts them (CsvLog::max_bytes): `count`
/// logs of up to `rows` rows of `columns` values each.
struct LogSet {
  double count = 0.0;
  double rows = 0.0;
  std::size_t columns = 0;
};

/// When the rows of a CsvLog leave the process and when they reach storage.
struct LogPolicy {
  /// true: each row goes to the kernel in one write(2) as write_row() accepts it, so a process
  /// killed at any instant leaves the file complete up to the last row write_row() returned
  /// from. false (batch runs): rows wait in a 64 KiB buffer and go out in blocks.
  bool write_every_row = false;
  /// fdatasync(2) after every this many rows (0: never): rows synced survive a power cut. The
  /// rows in between are written first, whatever write_every_row says. In [0, kMaxSyncEvery].
  long sync_every = 0;
};

/// Largest LogPolicy::sync_every.
inline constexpr long kMaxSyncEvery = 1000000;

class CsvLog {
 public:
  /// Longest value as written (e.g. "-2.2250738585072014e-308"), without its separator.
  static constexpr std::size_t kMaxValueBytes = 24;
  /// Upper bound of the bytes of one row of `columns` values, separators and newline included:
  /// the basis of every log-size estimate (docs/reliability.md, "Limits").
  static constexpr std::uint64_t max_row_bytes(std::size_t columns) {
    return static_cast<std::uint64_t>(columns) * (kMaxValueBytes + 1);
  }
  /// Upper bound of the bytes that `rows` rows of `columns` values take, in one log or several
  /// (header lines aside): the one estimate that every command checks against --max-log-size
  /// before it runs (docs/reliability.md, "Limits"). A double: a refused run may pass 2^64 bytes.
  static constexpr double max_bytes(double rows, std::size_t columns) {
    return rows * static_cast<double>(max_row_bytes(columns));
  }

  /// Opens `path` and writes the header at once (synced too if policy.sync_every > 0). Throws
  /// std::runtime_error if it cannot be opened, LogWriteError if the header cannot be written,
  /// std::invalid_argument if policy.sync_every is out of range.
  CsvLog(const std::string& path, const std::vector<std::string>& columns, LogPolicy policy = {});
  /// Writes out buffered rows; an error here is not reported (call close() to see it).
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  std::size_t columns() const { return n_columns_; }
  /// Rows accepted by write_row() so far.
  long rows() const { return rows_; }
  /// Rows in the file: after a write error, the complete rows that reached it.
  long rows_written() const { return rows_written_; }
  /// Rows synced to storage by fdatasync (LogPolicy::sync_every, sync()).
  long rows_synced() const { return rows_synced_; }
  const LogPolicy& policy() const { return policy_; }

  /// Appends one row of exactly columns() values. Allocates nothing. Rows are written in whole
  /// rows, at once or from the buffer as the policy says, and synced every policy().sync_every
  /// rows; LogWriteError if a write or a sync fails (or failed before).
  void write_row(const double* values, std::size_t n);

  /// Writes buffered rows to the file. LogWriteError on failure.
  void flush();
  /// flush(), then fdatasync(2): every row so far survives a power cut. LogWriteError on failure.
  void sync();
  /// flush() (and sync() if policy().sync_every > 0), then closes the file. LogWriteError if
  /// any of them fails.
  void close();

 private:
  void write_buffer();  // writes buffer_[0, used_) and empties it
  void sync_file();     // fdatasync of what has been written
  [[noreturn]] void fail(int err, std::size_t written);

  std::string path_;
  int fd_ = -1;
  std::size_t n_columns_ = 0;
  LogPolicy policy_;
  long rows_ = 0;
  long rows_written_ = 0;
  long rows_synced_ = 0;
  long rows_buffered_ = 0;  // complete rows in buffer_ (the header is not one)
  bool failed_ = false;
  std::string error_;
  std::uint64_t committed_ = 0;  // bytes in the file, at a row boundary
  std::vector<char> buffer_;     // whole rows not yet written
  std::size_t used_ = 0;
};

/// Where in a CSV file, as every CSV message says it: "file:line: column name" ("file:line"
/// without a column; "file" without a line).
std::string csv_location(const std::string& file, long line, const std::string& column);

/// A CSV value or header that cannot be read. A ConfigError (the CLI exits 2), whose message
/// names the file once, the line, the column and what was expected:
///   logs/run1.csv:7: column m0: expected a number, got 'abc'
class CsvError : public ConfigError {
 public:
  /// column: the column's header name; empty for an error about the whole line or header.
  CsvError(const std::string& file, long line, const std::string& column, const std::string& what);
  const std::string& column() const { return column_; }

 private:
  std::string column_;
};

/// An output path holds something that is not a file to write: a FIFO (whose open would
/// block until a reader came), a socket or a block device. The CLI maps it to exit 2.
class OutputPathError : public std::runtime_error {
 public:
  OutputPathError(const std::string& path, const std::string& reason);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Creates or truncates `path` for writing, without ever blocking: the path is checked with
/// stat(2) and opened with O_NONBLOCK, then the descriptor is checked and made blocking again.
/// A FIFO, a socket or a block device there raises OutputPathError; a character device
/// (/dev/null, or /dev/full, whose writes fail) is accepted, as it cannot block an open.
/// Other failures to open raise LogWriteError. Returns the descriptor (O_CLOEXEC).
int open_output_file(const std::string& path);

/// The check of open_output_file() without opening: raises OutputPathError if `path` holds a
/// FIFO, a socket, a block device or a directory; a missing path or a file passes. For outputs
/// written at the end of a run, checked before it starts.
void check_output_path(const std::string& path);

/// open_output_file() as a stdio stream for writing text (event files); std::runtime_error if
/// the stream cannot be made.
std::FILE* open_output_stream(const std::string& path);

/// Writes `text` to `path` (replacing it), checking the open, every write and the close.
/// Throws LogWriteError naming the file and the reason.
void write_text_file(const std::string& path, const std::string& text);

/// A CSV table read into memory: column names and rows of numbers.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  /// 1-based file line of each row (blank lines are skipped); may be empty for a table built
  /// in code, where line_of() assumes one header line and no blank lines.
  std::vector<long> lines;
  /// Index of a column, or -1.
  int column(const std::string& name) const;
  /// File line of row r.
  long line_of(std::size_t r) const { return r < lines.size() ? lines[r] : static_cast<long>(r) + 2; }
};

/// Largest CSV file read_csv() reads into memory [bytes] (about 3 times as much memory).
inline constexpr std::uintmax_t kMaxCsvFileBytes = std::uintmax_t{64} << 20;

/// Reads the columns named in `required` and `optional` of a CSV file with a header line,
/// by name, in any order. Every other column is ignored, whatever it holds (text, empty
/// cells, quoted fields with commas). Cells of the columns read must be numbers (decimal;
/// "nan" and "inf" are read as such, for the caller to reject). The returned header holds
/// the columns found, in file order. Throws CsvError for a missing required column, a
/// duplicate column name, a row with fewer cells than the header, a cell that is not a number,
/// a directory, or a file larger than kMaxCsvFileBytes.
CsvTable read_csv(const std::string& path, const std::vector<std::string>& required,
                  const std::vector<std::string>& optional = {});

/// Reads every column of a CSV file; each must hold numbers (as above).
CsvTable read_csv(const std::string& path);

}  // namespace glidetrack
