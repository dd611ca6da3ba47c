// SPDX-License-Identifier: BSD-3-Clause
// The one JSON writer (io/json.h): every double reads back bit for bit from the shortest text
// that does so, non-finite numbers become null, names of any spelling stay valid JSON, and
// run.json names the build and every file the run read.
#include "glidetrack/io/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "glidetrack/io/input_files.h"
#include "glidetrack/io/run_info.h"
#include "glidetrack/io/sha256.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/simulation/experiment.h"
#include "glidetrack/simulation/study.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;

namespace {

const std::string kSource = GLIDETRACK_SOURCE_DIR;

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// Significant digits of a decimal text such as "-1.25e-07" or "1250".
int significant_digits(const std::string& text) {
  std::string digits;
  for (char c : text) {
    if (c == 'e' || c == 'E') break;
    if (c >= '0' && c <= '9') digits += c;
  }
  const std::size_t first = digits.find_first_not_of('0');
  if (first == std::string::npos) return 1;
  digits = digits.substr(first);
  // Trailing zeros of an integer such as "1250" are not significant.
  if (text.find_first_of(".eE") == std::string::npos) {
    while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  }
  return static_cast<int>(digits.size());
}

std::vector<double> sample_doubles() {
  std::vector<double> v = {0.0,
                           -0.0,
                           0.1,
                           1.0 / 3.0,
                           2.0 / 3.0,
                           1e21,
                           1e22,
                           123456789012345680.0,
                           5e-324,
                           2.2250738585072014e-308,
                           std::numeric_limits<double>::max(),
                           -std::numeric_limits<double>::max(),
                           1.5550510123456789,
                           kPi / 9};
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> uniform(-10.0, 10.0);
  for (int i = 0; i < 20000; ++i) {
    std::uint64_t b = rng();
    double d;
    std::memcpy(&d, &b, sizeof d);
    if (std::isfinite(d)) v.push_back(d);
    v.push_back(uniform(rng));
  }
  return v;
}

}  // namespace

TEST(JsonNumber, EveryDoubleReadsBackBitForBit) {
  for (double d : sample_doubles()) {
    const std::string text = json_number(d);
    const double back = std::strtod(text.c_str(), nullptr);
    ASSERT_EQ(bits(back), bits(d)) << text;
    // and a JSON parser reads the same number
    ASSERT_EQ(bits(Json::parse(text).get<double>()), bits(d)) << text;
  }
}

TEST(JsonNumber, NoShorterDecimalReadsBackToTheSameDouble) {
  for (double d : sample_doubles()) {
    if (d == 0.0) continue;
    const std::string text = json_number(d);
    const int n = significant_digits(text);
    if (n <= 1) continue;
    char shorter[64];
    std::snprintf(shorter, sizeof shorter, "%.*e", n - 2, d);  // n - 1 significant digits, correctly rounded
    ASSERT_NE(bits(std::strtod(shorter, nullptr)), bits(d)) << text << " could be written as " << shorter;
  }
}

TEST(JsonNumber, KnownValuesHaveTheirShortestForms) {
  EXPECT_EQ(json_number(0.1), "0.1");
  EXPECT_EQ(json_number(1.0), "1");
  EXPECT_EQ(json_number(-0.0), "-0.0");  // keeps its sign when read back
  EXPECT_EQ(json_number(1e21), "1e+21");
  EXPECT_EQ(json_number(1e20), "100000000000000000000");
  EXPECT_EQ(json_number(1.5e-7), "1.5e-7");
  EXPECT_EQ(json_number(1.5e-6), "0.0000015");
  EXPECT_EQ(json_number(-33917578575732350976.0), "-33917578575732350000");
  EXPECT_EQ(json_number(5e-324), "5e-324");
  EXPECT_EQ(json_number(1e300), "1e+300");
  EXPECT_EQ(json_number(1.0 / 3.0), "0.3333333333333333");
}

TEST(JsonNumber, NonFiniteValuesAreNull) {
  EXPECT_EQ(json_number(std::nan("")), "null");
  EXPECT_EQ(json_number(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(json_number(-std::numeric_limits<double>::infinity()), "null");
  Json doc = {{"a", std::nan("")}, {"b", {1.0, HUGE_VAL, -HUGE_VAL}}, {"c", {{"d", std::nan("")}}}};
  const Json back = Json::parse(json_text(doc));
  EXPECT_TRUE(back["a"].is_null());
  EXPECT_EQ(back["b"][0].get<double>(), 1.0);
  EXPECT_TRUE(back["b"][1].is_null());
  EXPECT_TRUE(back["b"][2].is_null());
  EXPECT_TRUE(back["c"]["d"].is_null());
}

TEST(JsonText, ADocumentReadsBackUnchangedAndInOrder) {
  Json doc = Json::object();
  doc["zeta"] = 0.1 + 0.2;
  doc["alpha"] = std::vector<double>{1e-300, 3.0, 2.5e7};
  doc["count"] = 6001;
  doc["big"] = std::uint64_t{18446744073709551615u};
  doc["negative"] = -42;
  doc["flag"] = false;
  doc["nested"]["inner"]["x"] = -1.25e-7;
  doc["empty_object"] = Json::object();
  doc["empty_array"] = Json::array();
  const std::string text = json_text(doc);
  EXPECT_EQ(text.back(), '\n');
  const Json back = Json::parse(text);
  EXPECT_EQ(bits(back["zeta"].get<double>()), bits(0.1 + 0.2));
  EXPECT_EQ(bits(back["nested"]["inner"]["x"].get<double>()), bits(-1.25e-7));
  EXPECT_EQ(back["count"].get<long>(), 6001);
  EXPECT_EQ(back["big"].get<std::uint64_t>(), 18446744073709551615u);
  EXPECT_EQ(back["negative"].get<long>(), -42);
  // integers stay integers
  EXPECT_NE(text.find("\"count\": 6001,"), std::string::npos) << text;
  // keys keep the order they were written in
  EXPECT_LT(text.find("\"zeta\""), text.find("\"alpha\""));
  EXPECT_LT(text.find("\"alpha\""), text.find("\"count\""));
}

TEST(JsonText, ShortRowsOfScalarsStayOnOneLine) {
  Json doc = {{"linear", {{"proposed", {{"e_z", 0.05}, {"e_rho", 1.5}, {"completed", true}}}}},
              {"long", std::vector<double>(40, 1.0 / 3.0)}};
  const std::string text = json_text(doc);
  EXPECT_NE(text.find("    \"proposed\": {\"e_z\": 0.05, \"e_rho\": 1.5, \"completed\": true}\n"), std::string::npos)
      << text;
  // a row too long for one line is written one element per line
  EXPECT_NE(text.find("\"long\": [\n    0.3333333333333333,\n"), std::string::npos) << text;
}

TEST(JsonText, AnyNameIsEscapedIntoValidJson) {
  const std::string names[] = {"lin\"ear", "back\\slash", "tab\there", std::string("nul\0byte", 8), "\x01\x1f",
                               "caf\xc3\xa9", "bad utf8 \xff\xfe", "../../../x"};
  Json doc = Json::object();
  for (const std::string& n : names) doc[n] = n;
  const Json back = Json::parse(json_text(doc));
  for (const std::string& n : names) {
    if (n.find('\xff') != std::string::npos) continue;  // replaced by U+FFFD, checked below
    ASSERT_TRUE(back.contains(n)) << n;
    EXPECT_EQ(back[n].get<std::string>(), n);
  }
  EXPECT_EQ(json_string("bad utf8 \xff"), "\"bad utf8 \xef\xbf\xbd\"");
  EXPECT_EQ(json_string("a\"b"), "\"a\\\"b\"");
}

TEST(JsonFile, AnUnwritablePathIsNamedInTheError) {
  const std::string path = "/nonexistent-dir/for/glidetrack/out.json";
  try {
    write_json_file(path, Json::object());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(JsonFile, WritesTheTextOfTheDocument) {
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "glidetrack_json_file.json";
  const Json doc = {{"e_rho", 1.555051}, {"nan", std::nan("")}};
  write_json_file(path, doc);
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, json_text(doc));
  std::filesystem::remove(path);
}

TEST(StudyJson, RmsJsonIsExactAndValidForAnyNameAndValue) {
  std::vector<StudyRun> runs(3);
  runs[0].trajectory = "lin\"ear";
  runs[0].controller = "proposed";
  runs[0].result.metrics.e_rho = 0.1 + 0.2;
  runs[0].result.metrics.e_z = 1.0 / 3.0;
  runs[0].result.run.reason = StopReason::kCompleted;
  runs[1].trajectory = "lin\"ear";
  runs[1].controller = "pid";
  runs[1].result.metrics.e_rho = std::numeric_limits<double>::infinity();
  runs[1].result.run.reason = StopReason::kNonFinite;
  runs[2].trajectory = "sawtooth";
  runs[2].controller = "pid";
  runs[2].result.metrics.e_rho = std::nan("");
  const Json back = Json::parse(json_text(rms_json(runs)));
  EXPECT_EQ(bits(back["lin\"ear"]["proposed"]["e_rho"].get<double>()), bits(0.1 + 0.2));
  EXPECT_EQ(bits(back["lin\"ear"]["proposed"]["e_z"].get<double>()), bits(1.0 / 3.0));
  EXPECT_TRUE(back["lin\"ear"]["proposed"]["completed"].get<bool>());
  EXPECT_TRUE(back["lin\"ear"]["pid"]["e_rho"].is_null());
  EXPECT_FALSE(back["lin\"ear"]["pid"]["completed"].get<bool>());
  EXPECT_TRUE(back["sawtooth"]["pid"]["e_rho"].is_null());
}

TEST(StudyJson, ExperimentRmsJsonHasMeanAndStdPerMetric) {
  // Given two completed trials and one that stopped early, one completed trial with a
  // non-finite estimated e_z
  std::vector<ExperimentRun> runs(1);
  runs[0].trajectory = "eq21";
  runs[0].controller = "proposed";
  runs[0].trials.resize(3);
  runs[0].trials[0].truth.e_rho = 1.0;
  runs[0].trials[1].truth.e_rho = 0.1 + 0.2;
  runs[0].trials[2].truth.e_rho = 100.0;
  runs[0].trials[0].completed = runs[0].trials[1].completed = true;
  runs[0].trials[1].estimated.e_z = std::nan("");
  const Json back = Json::parse(json_text(experiment_rms_json(runs)));
  const Json& cell = back["eq21"]["proposed"];
  // Then the means are over the completed trials, exact, and a non-finite mean is null
  EXPECT_EQ(bits(cell["e_rho"]["mean"].get<double>()), bits((1.0 + (0.1 + 0.2)) / 2.0));
  EXPECT_TRUE(cell["e_rho"]["std"].is_number());
  EXPECT_EQ(cell["trials"].get<int>(), 3);
  EXPECT_EQ(cell["completed"].get<int>(), 2);
  EXPECT_TRUE(cell["e_z_estimated"]["mean"].is_null());
}

TEST(RunInfoJson, NamesTheBuildAndEveryFileRead) {
  clear_recorded_input_files();
  const std::string vehicle = kSource + "/config/vehicles/miniglider.yaml";
  load_vehicle_file(vehicle);
  load_vehicle_file(vehicle);  // read twice, recorded once
  RunInfo info;
  info.command = "test";
  info.control_steps = 11;
  info.t_end = 1.0;
  info.extra["threads"] = 2;
  const Json j = Json::parse(json_text(run_info_json(info)));
  EXPECT_EQ(j["version"].get<std::string>(), GLIDETRACK_VERSION_STRING);
  EXPECT_EQ(j["version"].get<std::string>(), library_version());
  EXPECT_FALSE(j["git_commit"].get<std::string>().empty());
  EXPECT_FALSE(j["build_type"].get<std::string>().empty());
  EXPECT_FALSE(j["compiler"].get<std::string>().empty());
  ASSERT_EQ(j["input_files"].size(), 1u);
  EXPECT_EQ(j["input_files"][0]["path"].get<std::string>(), vehicle);
  EXPECT_EQ(j["input_files"][0]["sha256"].get<std::string>(), sha256_file_hex(vehicle));
  EXPECT_EQ(j["input_files"][0]["bytes"].get<std::uint64_t>(), std::filesystem::file_size(vehicle));
  EXPECT_EQ(j["control_steps"].get<long>(), 11);
  EXPECT_TRUE(j["integration_steps"].is_null());
  EXPECT_EQ(j["threads"].get<int>(), 2);
  // a record without steps (a study) has no step fields
  RunInfo study;
  const Json s = run_info_json(study);
  EXPECT_FALSE(s.contains("control_steps"));
  EXPECT_FALSE(s.contains("t_end"));
  EXPECT_FALSE(s.contains("integration_steps"));
  clear_recorded_input_files();
}
