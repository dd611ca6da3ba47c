// SPDX-License-Identifier: BSD-3-Clause
// The log-size estimate of io/csv_log.h, CsvLog::max_bytes(rows, columns), that every command
// checks against --max-log-size before it runs: logs of the longest values reach it exactly,
// and no log passes it, whatever it holds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "glidetrack/io/csv_log.h"
#include "glidetrack/util/random.h"

using namespace glidetrack;

namespace {

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "/glidetrack_csv_log_" + name; }

// The bytes of the rows of a log of `rows` rows of `columns` values drawn by `value(row, column)`.
template <typename Value>
std::uintmax_t row_bytes_of_log(const std::string& name, long rows, std::size_t columns, Value value) {
  std::vector<std::string> header;
  std::string header_line;
  for (std::size_t c = 0; c < columns; ++c) {
    header.push_back("c" + std::to_string(c));
    header_line += (c ? "," : "") + header.back();
  }
  const std::string path = temp_path(name);
  {
    CsvLog log(path, header);
    std::vector<double> row(columns);
    for (long r = 0; r < rows; ++r) {
      for (std::size_t c = 0; c < columns; ++c) row[c] = value(r, c);
      log.write_row(row.data(), row.size());
    }
    log.close();
  }
  return std::filesystem::file_size(path) - (header_line.size() + 1);
}

}  // namespace

TEST(CsvLogSize, TheEstimateIsRowsTimesTheLongestRow) {
  // Given the longest value a log writes and its separator,
  // when logs of `rows` rows in all of `columns` columns are estimated,
  // then the estimate is rows x columns x 25 bytes, one log or several alike.
  EXPECT_EQ(CsvLog::max_row_bytes(19), 19u * 25u);
  EXPECT_EQ(CsvLog::max_bytes(6001.0, 19), 6001.0 * 19.0 * 25.0);
  EXPECT_EQ(CsvLog::max_bytes(0.0, 19), 0.0);
  EXPECT_EQ(CsvLog::max_bytes(16.0 * 60001.0, 29), 16.0 * CsvLog::max_bytes(60001.0, 29));
  EXPECT_EQ(CsvLog::max_bytes(601.0, 21) + CsvLog::max_bytes(1201.0, 21), CsvLog::max_bytes(1802.0, 21));
}

TEST(CsvLogSize, TheEstimateOfARefusedRunStaysFiniteBeyond2To64Bytes) {
  // Given a run of 10^10 cycles of 67 columns (run-robot --duration 1e9), when estimated, then the
  // estimate is the exact product, far beyond what 64 bits of bytes could hold.
  const double bytes = CsvLog::max_bytes(1e10, 67);
  EXPECT_EQ(bytes, 1e10 * 67.0 * 25.0);
  EXPECT_GT(CsvLog::max_bytes(1e18, 67), static_cast<double>(std::numeric_limits<std::uint64_t>::max()));
  EXPECT_TRUE(std::isfinite(CsvLog::max_bytes(1e18, 67)));
}

TEST(CsvLogSize, ALogOfTheLongestValuesReachesTheEstimateExactly) {
  // Given every value as long as a value can be written ("-2.2250738585072014e-308", 24 characters),
  // when a log of them is written, then its rows take exactly the estimate: it is reached, never passed.
  const double longest = -std::numeric_limits<double>::min();
  const long rows = 500;
  const std::size_t columns = 7;
  EXPECT_EQ(
      static_cast<double>(row_bytes_of_log("longest.csv", rows, columns, [&](long, std::size_t) { return longest; })),
      CsvLog::max_bytes(static_cast<double>(rows), columns));
}

TEST(CsvLogSize, NoLogPassesTheEstimate) {
  // Given logs of values of every kind (random doubles of every scale, integers, zeros, NaN,
  // infinities, the extremes of the double), when written, then their rows never pass the estimate.
  Rng rng(7);
  const double kinds[] = {0.0,
                          -0.0,
                          1.0,
                          -1.0,
                          std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity(),
                          std::numeric_limits<double>::max(),
                          std::numeric_limits<double>::lowest(),
                          std::numeric_limits<double>::denorm_min(),
                          -std::numeric_limits<double>::denorm_min()};
  const long rows = 2000;
  const std::size_t columns = 13;
  const std::uintmax_t written = row_bytes_of_log("mixed.csv", rows, columns, [&](long r, std::size_t c) {
    if ((r + static_cast<long>(c)) % 3 == 0) return kinds[static_cast<std::size_t>(r) % (sizeof kinds / sizeof *kinds)];
    return std::ldexp(rng.uniform(-1.0, 1.0), static_cast<int>(rng.uniform(-1070.0, 1020.0)));
  });
  EXPECT_GT(written, 0u);
  EXPECT_LE(static_cast<double>(written), CsvLog::max_bytes(static_cast<double>(rows), columns));
}

// When the rows of a log reach the file (LogPolicy): a batch log holds its rows in its buffer
// until it fills, a robot's log writes each row as it is accepted, and a synced log counts the
// rows that reached storage.
namespace {

std::vector<std::string> names(std::size_t columns) {
  std::vector<std::string> header;
  for (std::size_t c = 0; c < columns; ++c) header.push_back("c" + std::to_string(c));
  return header;
}

}  // namespace

TEST(CsvLogPolicy, ABatchLogKeepsItsRowsInItsBufferUntilItFills) {
  // Given a log with the default policy, when 20 rows are written, then the file holds only its
  // header: batch runs write in blocks, which is what makes their logs fast.
  const std::string path = temp_path("batch.csv");
  CsvLog log(path, names(5));
  const std::vector<double> row = {0.1, 0.2, 0.3, 0.4, 0.5};
  for (int i = 0; i < 20; ++i) log.write_row(row.data(), row.size());
  EXPECT_EQ(std::filesystem::file_size(path), std::string("c0,c1,c2,c3,c4\n").size());
  EXPECT_EQ(log.rows_written(), 0);
  EXPECT_EQ(log.rows(), 20);
  // And close() writes them all
  log.close();
  EXPECT_EQ(read_csv(path).rows.size(), 20u);
}

TEST(CsvLogPolicy, ALogWrittenEveryRowHoldsEachRowOnceItIsAccepted) {
  // Given a log that writes every row, when rows are written one by one, then after each the
  // file, read by another reader while the log is open, holds every row so far, whole.
  const std::string path = temp_path("every_row.csv");
  CsvLog log(path, names(3), LogPolicy{true, 0});
  for (int i = 0; i < 30; ++i) {
    const std::vector<double> row = {0.1 * i, -1.0 / (i + 1), 1e300 * i};
    log.write_row(row.data(), row.size());
    const CsvTable t = read_csv(path);
    ASSERT_EQ(t.rows.size(), static_cast<std::size_t>(i + 1));
    EXPECT_EQ(t.rows.back(), row);
    EXPECT_EQ(log.rows_written(), i + 1);
  }
  EXPECT_EQ(log.rows_synced(), 0);
}

TEST(CsvLogPolicy, ASyncedLogSyncsEveryNRowsAndAtTheEnd) {
  // Given a log synced every 10 rows (buffered in between)
  const std::string path = temp_path("synced.csv");
  CsvLog log(path, names(2), LogPolicy{false, 10});
  const std::vector<double> row = {1.0, 2.0};
  // When 25 rows are written, then 20 were synced, and the rows up to the last sync are in the file
  for (int i = 0; i < 25; ++i) log.write_row(row.data(), row.size());
  EXPECT_EQ(log.rows_synced(), 20);
  EXPECT_EQ(log.rows_written(), 20);
  EXPECT_EQ(read_csv(path).rows.size(), 20u);
  // And sync() and close() sync the rest
  log.sync();
  EXPECT_EQ(log.rows_synced(), 25);
  log.write_row(row.data(), row.size());
  log.close();
  EXPECT_EQ(log.rows_synced(), 26);
  EXPECT_EQ(read_csv(path).rows.size(), 26u);
}

TEST(CsvLogPolicy, ASyncIntervalOutOfRangeIsRefused) {
  EXPECT_THROW(CsvLog(temp_path("bad_sync.csv"), names(2), LogPolicy{true, -1}), std::invalid_argument);
  EXPECT_THROW(CsvLog(temp_path("bad_sync.csv"), names(2), LogPolicy{true, kMaxSyncEvery + 1}), std::invalid_argument);
}

TEST(CsvLogPolicy, ALogWrittenEveryRowToAFullDeviceFailsAtItsHeader) {
  // Given /dev/full, which takes no byte, when a log that writes every row opens it, then it
  // fails at its header, before any run, naming the file and the reason.
  try {
    CsvLog log("/dev/full", names(2), LogPolicy{true, 1});
    ADD_FAILURE() << "no error";
  } catch (const LogWriteError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full: No space left on device"), std::string::npos) << e.what();
  }
}
