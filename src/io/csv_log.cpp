#include "glidetrack/io/csv_log.h"

#include <charconv>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace glidetrack {

CsvLog::CsvLog(const std::string& path, const std::vector<std::string>& columns)
    : n_columns_(columns.size()), line_(columns.size() * 26 + 2) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw std::runtime_error("cannot open " + path + " for writing: " + std::strerror(errno));
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) header += ',';
    header += columns[i];
  }
  header += '\n';
  std::fwrite(header.data(), 1, header.size(), file_);
}

CsvLog::~CsvLog() {
  if (file_) std::fclose(file_);
}

void CsvLog::write_row(const double* values, std::size_t n) {
  if (n != n_columns_) throw std::invalid_argument("CsvLog::write_row: wrong number of values");
  char* p = line_.data();
  for (std::size_t i = 0; i < n; ++i) {
    if (i) *p++ = ',';
    // Shortest representation that round-trips exactly (std::to_chars), so logs are
    // compact, exact and identical on every run.
    p = std::to_chars(p, p + 25, values[i]).ptr;
  }
  *p++ = '\n';
  std::fwrite(line_.data(), 1, static_cast<std::size_t>(p - line_.data()), file_);
}

void CsvLog::flush() {
  if (file_) std::fflush(file_);
}

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  CsvTable t;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty file, expected a header line");
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
      while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
      t.header.push_back(cell);
    }
  }
  long line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    std::size_t col = 0;
    while (std::getline(ss, cell, ',')) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      while (end && *end == ' ') ++end;
      if (cell.empty() || end == cell.c_str() || (end && *end != '\0')) {
        const std::string name = col < t.header.size() ? t.header[col] : std::to_string(col + 1);
        throw std::runtime_error(path + ": row " + std::to_string(line_no) + ", column " + name +
                                 ": expected a number, got '" + cell + "'");
      }
      row.push_back(v);
      ++col;
    }
    if (row.size() != t.header.size())
      throw std::runtime_error(path + ": row " + std::to_string(line_no) + ": expected " +
                               std::to_string(t.header.size()) + " values, got " + std::to_string(row.size()));
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace glidetrack
