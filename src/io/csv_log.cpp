// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/io/csv_log.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <unordered_map>

#include "glidetrack/io/input_files.h"

namespace glidetrack {

namespace {
constexpr std::size_t kBufferBytes = 64 * 1024;
}  // namespace

namespace {

// fdatasync(2), retried on EINTR; a file that cannot be synced (a pipe, a terminal) counts as
// synced, since there is no storage behind it to sync to.
int sync_fd(int fd) {
  int rc;
  do rc = ::fdatasync(fd);
  while (rc != 0 && errno == EINTR);
  if (rc != 0 && errno == EINVAL) return 0;
  return rc == 0 ? 0 : errno;
}

// A new file survives a power cut once its directory entry does: syncs the directory of path.
int sync_directory_of(const std::string& path) {
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return errno;
  int rc;
  do rc = ::fsync(fd);
  while (rc != 0 && errno == EINTR);
  const int err = rc == 0 || errno == EINVAL ? 0 : errno;
  ::close(fd);
  return err;
}

const char* not_writable_kind(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO (named pipe), not a regular file";
  if (S_ISSOCK(mode)) return "a socket, not a regular file";
  if (S_ISBLK(mode)) return "a block device, not a regular file";
  if (S_ISDIR(mode)) return "a directory, not a regular file";
  return nullptr;
}

}  // namespace

OutputPathError::OutputPathError(const std::string& path, const std::string& reason)
    : std::runtime_error("cannot create '" + path + "': " + reason), path_(path) {}

void check_output_path(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0)
    if (const char* kind = not_writable_kind(st.st_mode)) throw OutputPathError(path, std::string("it is ") + kind);
}

int open_output_file(const std::string& path) {
  check_output_path(path);
  struct stat st {};
  // O_NONBLOCK: a FIFO put there meanwhile fails at once (ENXIO) instead of waiting for a reader.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NONBLOCK | O_NOCTTY | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == ENXIO) throw OutputPathError(path, "it is a FIFO (named pipe), not a regular file");
    throw LogWriteError("cannot open " + path + " for writing: " + std::strerror(errno));
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (::fstat(fd, &st) != 0 || flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0) {
    const int err = errno;
    ::close(fd);
    throw LogWriteError("cannot open " + path + " for writing: " + std::strerror(err));
  }
  if (const char* kind = not_writable_kind(st.st_mode)) {
    ::close(fd);
    throw OutputPathError(path, std::string("it is ") + kind);
  }
  return fd;
}

std::FILE* open_output_stream(const std::string& path) {
  const int fd = open_output_file(path);  // never blocks on a FIFO at the path
  std::FILE* f = ::fdopen(fd, "w");
  if (!f) {
    ::close(fd);
    throw std::runtime_error("cannot open " + path + " for writing");
  }
  return f;
}

CsvLog::CsvLog(const std::string& path, const std::vector<std::string>& columns, LogPolicy policy)
    : path_(path), n_columns_(columns.size()), policy_(policy) {
  if (policy_.sync_every < 0 || policy_.sync_every > kMaxSyncEvery)
    throw std::invalid_argument("CsvLog: sync_every must be in [0, " + std::to_string(kMaxSyncEvery) + "]");
  fd_ = open_output_file(path);
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) header += ',';
    header += columns[i];
  }
  header += '\n';
  buffer_.assign(std::max<std::size_t>(kBufferBytes, header.size() + 2 * max_row_bytes(n_columns_) + 2), '\0');
  std::copy(header.begin(), header.end(), buffer_.begin());
  used_ = header.size();
  // Written at once: a log that cannot be written fails before the run starts. A synced log
  // starts with its header and its directory entry on storage.
  try {
    write_buffer();
    if (policy_.sync_every > 0) {
      sync_file();
      if (const int err = sync_directory_of(path_); err != 0) {
        failed_ = true;
        error_ = "cannot sync the directory of " + path_ + ": " + std::strerror(err);
        throw LogWriteError(error_);
      }
    }
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
}

CsvLog::~CsvLog() {
  if (fd_ < 0) return;
  if (!failed_) {
    try {
      write_buffer();
    } catch (const LogWriteError&) {
      // Reported by flush()/close() to callers that ask; the file is valid to its last row.
    }
  }
  ::close(fd_);
}

void CsvLog::fail(int err, std::size_t written) {
  // Cut the file back to the last complete row: whatever of the buffer made it to the file
  // ends in a partial row unless its last byte is a newline.
  std::size_t keep = 0;
  for (std::size_t i = written; i > 0; --i) {
    if (buffer_[i - 1] == '\n') {
      keep = i;
      break;
    }
  }
  long rows_kept = 0;
  for (std::size_t i = 0; i < keep; ++i) rows_kept += buffer_[i] == '\n';
  if (committed_ == 0 && keep > 0) --rows_kept;  // the header line
  rows_written_ += rows_kept;
  committed_ += keep;
  if (::ftruncate(fd_, static_cast<off_t>(committed_)) != 0) {
    // Not a regular file (a pipe, /dev/full): nothing to cut back.
  }
  failed_ = true;
  used_ = 0;
  rows_buffered_ = 0;
  error_ = "cannot write " + path_ + ": " + std::strerror(err);
  throw LogWriteError(error_);
}

void CsvLog::write_buffer() {
  if (failed_) throw LogWriteError(error_);
  std::size_t done = 0;
  while (done < used_) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, used_ - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    fail(n == 0 ? EIO : errno, done);
  }
  committed_ += used_;
  used_ = 0;
  rows_written_ += rows_buffered_;
  rows_buffered_ = 0;
}

void CsvLog::sync_file() {
  if (failed_) throw LogWriteError(error_);
  if (const int err = sync_fd(fd_); err != 0) {
    // The rows are in the file, which stays valid to its last row; whether they reached the
    // storage is not known.
    failed_ = true;
    error_ = "cannot sync " + path_ + " to storage: " + std::strerror(err);
    throw LogWriteError(error_);
  }
  rows_synced_ = rows_written_;
}

void CsvLog::write_row(const double* values, std::size_t n) {
  if (n != n_columns_) throw std::invalid_argument("CsvLog::write_row: wrong number of values");
  if (failed_) throw LogWriteError(error_);
  if (buffer_.size() - used_ < max_row_bytes(n_columns_) + 1) write_buffer();
  char* p = buffer_.data() + used_;
  for (std::size_t i = 0; i < n; ++i) {
    if (i) *p++ = ',';
    // Shortest representation that round-trips exactly (std::to_chars), so logs are
    // compact, exact and identical on every run.
    p = std::to_chars(p, p + kMaxValueBytes + 1, values[i]).ptr;
  }
  *p++ = '\n';
  used_ = static_cast<std::size_t>(p - buffer_.data());
  ++rows_;
  ++rows_buffered_;
  if (policy_.write_every_row) write_buffer();
  if (policy_.sync_every > 0 && rows_ - rows_synced_ >= policy_.sync_every) {
    write_buffer();
    sync_file();
  }
}

void CsvLog::flush() {
  if (fd_ >= 0) write_buffer();
}

void CsvLog::sync() {
  if (fd_ < 0) return;
  write_buffer();
  sync_file();
}

void CsvLog::close() {
  if (fd_ < 0) return;
  write_buffer();
  if (policy_.sync_every > 0) sync_file();
  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0 && errno != EINTR) {
    failed_ = true;
    error_ = "cannot write " + path_ + ": " + std::strerror(errno);
    throw LogWriteError(error_);
  }
}

void write_text_file(const std::string& path, const std::string& text) {
  const int fd = open_output_file(path);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      throw LogWriteError("cannot write " + path + ": " + std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 && errno != EINTR) throw LogWriteError("cannot write " + path + ": " + std::strerror(errno));
}

std::string csv_location(const std::string& file, long line, const std::string& column) {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  if (!column.empty()) s += ": column " + column;
  return s;
}

CsvError::CsvError(const std::string& file, long line, const std::string& column, const std::string& what)
    : ConfigError(csv_location(file, line, column) + ": " + what, file, static_cast<int>(line),
                  column.empty() ? std::string() : "column " + column, what),
      column_(column) {}

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// Splits one line into cells. A cell may be quoted ("a, b" or "say ""hi"""); the quotes are
// not part of the cell. Cells are views into `line`, or into `scratch` for quoted cells
// (a deque, so earlier entries stay where they are as it grows).
void split_cells(std::string_view line, std::vector<std::string_view>& cells, std::deque<std::string>& scratch) {
  cells.clear();
  scratch.clear();
  std::size_t i = 0;
  while (true) {
    std::size_t start = i;
    while (start < line.size() && line[start] == ' ') ++start;
    std::size_t end;  // the comma ending the cell, or line.size()
    if (start < line.size() && line[start] == '"') {
      std::string& text = scratch.emplace_back();
      std::size_t j = start + 1;
      while (j < line.size()) {
        if (line[j] == '"') {
          if (j + 1 < line.size() && line[j + 1] == '"') {
            text += '"';
            j += 2;
            continue;
          }
          break;
        }
        text += line[j++];
      }
      end = std::min(line.find(',', j), line.size());
      cells.emplace_back(text);
    } else {
      end = std::min(line.find(',', i), line.size());
      cells.push_back(trim(line.substr(i, end - i)));
    }
    if (end >= line.size()) break;
    i = end + 1;
  }
}

// A decimal number; "nan", "inf" and "infinity" (any case, signed) are numbers too, for
// the caller to reject where values must be finite. Hexadecimal is not accepted.
bool parse_number(std::string_view s, double& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

std::string quoted(std::string_view s) {
  constexpr std::size_t kMax = 40;
  if (s.empty()) return "nothing";
  std::string t(s.substr(0, kMax));
  if (s.size() > kMax) t += "...";
  return "'" + t + "'";
}

CsvTable read_csv_columns(const std::string& path, const std::vector<std::string>* required,
                          const std::vector<std::string>* optional) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw CsvError(path, 0, "", "expected a CSV file, got a directory");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxCsvFileBytes)
    throw CsvError(path, 0, "",
                   "expected a CSV file of at most " + std::to_string(kMaxCsvFileBytes) +
                       " bytes (docs/reliability.md, \"Limits\"), got " + std::to_string(size) + " bytes");
  std::string text, got;
  switch (read_regular_file(path, kMaxCsvFileBytes, text, got)) {
    case InputRead::kOk: break;
    case InputRead::kTooLarge:
      throw CsvError(path, 0, "", "expected a CSV file of at most " + std::to_string(kMaxCsvFileBytes) +
                                      " bytes (docs/reliability.md, \"Limits\"), got a larger file");
    case InputRead::kRefused:
      throw CsvError(path, 0, "", "expected a readable CSV file, got " + got);
  }
  record_input_file(path, text);

  const std::string_view all(text);
  std::size_t pos = 0;
  long line_no = 0;
  auto next_line = [&](std::string_view& line) {
    if (pos >= all.size()) return false;
    const std::size_t nl = all.find('\n', pos);
    const std::size_t end = nl == std::string_view::npos ? all.size() : nl;
    line = all.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end + 1;
    ++line_no;
    return true;
  };

  std::vector<std::string_view> cells;
  std::deque<std::string> scratch;
  std::string_view line;
  // The header: the first line (a UTF-8 byte-order mark before it is skipped).
  if (!next_line(line)) throw CsvError(path, 1, "", "expected a header line of column names, got an empty file");
  if (line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
  split_cells(line, cells, scratch);
  std::vector<std::string> names;
  for (std::string_view c : cells) names.emplace_back(c);
  // One pass with a hash map from name to its first column: a header of millions of columns
  // (within kMaxCsvFileBytes) costs linear time, not quadratic.
  {
    std::unordered_map<std::string_view, std::size_t> first_column;
    first_column.reserve(names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i].empty()) continue;
      const auto [at, inserted] = first_column.emplace(names[i], i);
      if (!inserted)
        throw CsvError(path, 1, names[i], "expected each column name once, got it in columns " +
                                              std::to_string(at->second + 1) + " and " + std::to_string(i + 1));
    }
  }
  auto wanted = [&](const std::string& name) {
    if (!required) return true;
    for (const std::string& n : *required)
      if (n == name) return true;
    for (const std::string& n : *optional)
      if (n == name) return true;
    return false;
  };
  CsvTable t;
  std::vector<std::size_t> take;  // file column of each table column
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!wanted(names[i])) continue;
    if (names[i].empty()) throw CsvError(path, 1, "", "expected a name for column " + std::to_string(i + 1) + ", got nothing");
    take.push_back(i);
    t.header.push_back(names[i]);
  }
  if (required) {
    for (const std::string& n : *required) {
      if (t.column(n) < 0) {
        std::string list;
        for (const std::string& h : names) list += (list.empty() ? "" : ",") + h;
        throw CsvError(path, 1, "", "expected a column '" + n + "', got columns " + (quoted)(list));  // (quoted): not std::quoted by ADL
      }
    }
  }

  while (next_line(line)) {
    if (trim(line).empty()) continue;
    split_cells(line, cells, scratch);
    if (cells.size() < names.size())
      throw CsvError(path, line_no, "", "expected " + std::to_string(names.size()) + " cells as in the header, got " +
                                            std::to_string(cells.size()));
    if (!required && cells.size() > names.size())
      throw CsvError(path, line_no, "", "expected " + std::to_string(names.size()) + " cells as in the header, got " +
                                            std::to_string(cells.size()));
    std::vector<double> row(take.size());
    for (std::size_t k = 0; k < take.size(); ++k) {
      const std::string_view cell = cells[take[k]];
      if (!parse_number(cell, row[k])) throw CsvError(path, line_no, t.header[k], "expected a number, got " + quoted(cell));
    }
    t.rows.push_back(std::move(row));
    t.lines.push_back(line_no);
  }
  return t;
}

}  // namespace

CsvTable read_csv(const std::string& path, const std::vector<std::string>& required,
                  const std::vector<std::string>& optional) {
  return read_csv_columns(path, &required, &optional);
}

CsvTable read_csv(const std::string& path) { return read_csv_columns(path, nullptr, nullptr); }

}  // namespace glidetrack
