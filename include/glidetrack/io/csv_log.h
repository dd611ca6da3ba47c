// CSV log writer. Each row is written whole, so a log cut short by a stopped run is
// still complete and parseable up to its last row. Numbers are printed in the shortest
// form that round-trips exactly, so logs are exact and byte-identical run to run.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace glidetrack {

class CsvLog {
 public:
  /// Opens `path` and writes the header. Throws std::runtime_error if it cannot.
  CsvLog(const std::string& path, const std::vector<std::string>& columns);
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  std::size_t columns() const { return n_columns_; }

  /// Appends one row of exactly columns() values. Allocates nothing.
  void write_row(const double* values, std::size_t n);

  /// Flushes buffered rows to the file.
  void flush();

 private:
  std::FILE* file_ = nullptr;
  std::size_t n_columns_ = 0;
  std::vector<char> line_;  // scratch for one formatted row
};

/// A CSV table read into memory: column names and rows of numbers.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  /// Index of a column, or -1.
  int column(const std::string& name) const;
};

/// Reads a numeric CSV file with a header line. Throws std::runtime_error naming the file,
/// row (1-based line number) and column of the first value that is not a number.
CsvTable read_csv(const std::string& path);

}  // namespace glidetrack
