// SPDX-License-Identifier: BSD-3-Clause
// The CSV reader (io/csv_log.h): columns are read by name, any other column is ignored
// whatever it holds, and every error names the file once, with the line and the column.
#include <gtest/gtest.h>

#include <fstream>

#include "glidetrack/identification/flight_log.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/io/input_files.h"
#include "glidetrack/io/sha256.h"

using namespace glidetrack;

namespace {

std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/glidetrack_csv_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// The message of the CsvError that reading `path` raises.
std::string error_of(const std::string& path, const std::vector<std::string>& required) {
  try {
    read_csv(path, required);
  } catch (const CsvError& e) {
    EXPECT_EQ(e.file(), path);
    return e.what();
  }
  ADD_FAILURE() << "no CsvError for " << path;
  return "";
}

}  // namespace

TEST(CsvReader, ColumnsAreReadByNameAndOthersOfAnyTypeIgnored) {
  // Given a log with a text note, an empty cell, a quoted cell holding commas and quotes, and
  // the wanted columns in another order than asked for
  const std::string path = temp_file("extra.csv",
                                     "note,x,comment,t,empty\n"
                                     "run1,1.5,\"tank 2, \"\"slow\"\"\",0,\n"
                                     "run1,2.5,plain,0.1,\n");
  const CsvTable t = read_csv(path, {"t", "x"});
  // Then only those columns are read, in file order, with their values
  EXPECT_EQ(t.header, (std::vector<std::string>{"x", "t"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][static_cast<std::size_t>(t.column("x"))], 1.5);
  EXPECT_EQ(t.rows[1][static_cast<std::size_t>(t.column("t"))], 0.1);
  EXPECT_EQ(t.column("note"), -1);
  EXPECT_EQ(t.lines, (std::vector<long>{2, 3}));
}

TEST(CsvReader, OptionalColumnsMayBeAbsent) {
  const std::string path = temp_file("optional.csv", "t,x\n0,1\n");
  const CsvTable t = read_csv(path, {"t"}, {"x", "w1"});
  EXPECT_EQ(t.header, (std::vector<std::string>{"t", "x"}));
  EXPECT_EQ(t.column("w1"), -1);
}

TEST(CsvReader, TextInAReadColumnNamesFileLineAndColumnOnce) {
  // Blank lines are skipped, and the line number is still the file's
  const std::string path = temp_file("text.csv", "t,x\n0,1\n\n0.2,abc\n");
  const std::string e = error_of(path, {"t", "x"});
  EXPECT_EQ(e, path + ":4: column x: expected a number, got 'abc'");
  EXPECT_EQ(count_of(e, path), 1u);
}

TEST(CsvReader, AMissingColumnIsNamedWithTheColumnsThereAre) {
  const std::string path = temp_file("missing.csv", "t,x,note\n0,1,a\n");
  const std::string e = error_of(path, {"t", "m0"});
  EXPECT_EQ(e, path + ":1: expected a column 'm0', got columns 't,x,note'");
}

TEST(CsvReader, ShortRowsDuplicateNamesEmptyCellsAndHexAreRefused) {
  EXPECT_EQ(error_of(temp_file("short.csv", "t,x,note\n0,1\n"), {"t"}),
            ::testing::TempDir() + "/glidetrack_csv_short.csv:2: expected 3 cells as in the header, got 2");
  EXPECT_NE(error_of(temp_file("dup.csv", "t,x,t\n0,1,2\n"), {"t"}).find(":1: column t: expected each column name once"),
            std::string::npos);
  EXPECT_NE(error_of(temp_file("empty_cell.csv", "t,x\n0,\n"), {"x"}).find(":2: column x: expected a number, got nothing"),
            std::string::npos);
  EXPECT_NE(error_of(temp_file("hex.csv", "t\n0xA\n"), {"t"}).find(":2: column t: expected a number, got '0xA'"),
            std::string::npos);
  EXPECT_NE(error_of(temp_file("empty.csv", ""), {"t"}).find(":1: expected a header line"), std::string::npos);
  EXPECT_NE(error_of(::testing::TempDir() + "/no/such/file.csv", {"t"}).find("got a path that does not exist"),
            std::string::npos);
  EXPECT_NE(error_of("/dev/zero", {"t"}).find("got a special file (a device, a pipe or a socket)"), std::string::npos);
}

TEST(CsvReader, CrlfLinesAByteOrderMarkSignsAndSpacesAreRead) {
  const std::string path = temp_file("crlf.csv", "\xEF\xBB\xBFt, x\r\n0, +1.5\r\n1e-3,-2\r\n");
  const CsvTable t = read_csv(path, {"t", "x"});
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][1], 1.5);
  EXPECT_EQ(t.rows[1][0], 1e-3);
  EXPECT_EQ(t.rows[1][1], -2.0);
}

TEST(CsvReader, NanAndInfAreNumbersForTheCallerToJudge) {
  const CsvTable t = read_csv(temp_file("nan.csv", "a,b\nnan,-inf\n"));
  EXPECT_TRUE(std::isnan(t.rows[0][0]));
  EXPECT_TRUE(std::isinf(t.rows[0][1]));
}

TEST(CsvReader, ReadingEveryColumnRefusesText) {
  const std::string path = temp_file("all.csv", "t,note\n0,run1\n");
  try {
    read_csv(path);
    FAIL();
  } catch (const CsvError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":2: column note: expected a number, got 'run1'");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), "note");
  }
}

TEST(CsvReader, TheFileReadIsRecordedWithItsHash) {
  clear_recorded_input_files();
  const std::string path = temp_file("recorded.csv", "t\n0\n");
  read_csv(path, {"t"});
  const std::vector<InputFile> files = recorded_input_files();
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].path, path);
  EXPECT_EQ(files[0].sha256, sha256_file_hex(path));
  clear_recorded_input_files();
}

TEST(CsvReader, AFlightLogWithATextColumnIsRead) {
  // As docs/identification.md says: extra columns are ignored
  std::string text = "trial,t,x,y,z,phi,theta,psi,w1,w2,w3,m0,rp1,delta,operator\n";
  for (int k = 0; k < 5; ++k) text += "run1," + std::to_string(0.1 * k) + ",0,0,0,0,0,0,0,0,0,0,0,0,anna\n";
  const FlightLog log = read_flight_log(temp_file("flight.csv", text), {});
  EXPECT_EQ(log.size(), 5u);
  EXPECT_TRUE(log.has_angular_velocity);
}
