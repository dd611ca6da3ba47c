// SPDX-License-Identifier: BSD-3-Clause
// `glidetrack simulate` and `glidetrack glide` on the example scenarios: the logs show the
// physics the scenarios are meant to show, and the run record traces the input bytes.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <regex>

#include "cli_run.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/loop/log_layout.h"
#include "glidetrack/io/run_info.h"
#include "glidetrack/io/sha256.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/model/steady_glide.h"
#include "glidetrack/util/constants.h"
#include "glidetrack/util/wall_clock.h"

using namespace glidetrack;
using namespace glidetrack::testing_cli;

namespace {
const std::string kSource = GLIDETRACK_SOURCE_DIR;

double col(const CsvTable& t, std::size_t row, const char* name) {
  return t.rows[row][static_cast<std::size_t>(t.column(name))];
}
}  // namespace

TEST(CliSimulate, StraightGlideHoldsTheSteadyGlideForTenMinutes) {
  // Given the straight-glide scenario, which starts on the steady glide of its constant inputs
  TempDir dir;
  const std::string scenario = kSource + "/config/scenarios/straight_glide.yaml";
  // When it is simulated
  const CliResult r = run_cli({"simulate", scenario, "--out", dir.file("out")}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable log = read_csv(dir.file("out/log.csv"));
  // Then the log has the base columns and one row per 0.1 s control step over 600 s
  EXPECT_EQ(log.header, base_log_columns());
  ASSERT_EQ(log.rows.size(), 6001u);
  EXPECT_EQ(col(log, 6000, "t"), 600.0);
  // and attitude and velocities stay at the equilibrium, while the body moves along the glide path
  const GliderModel model(load_vehicle_file(kSource + "/config/vehicles/miniglider.yaml"));
  const SteadyGlideResult g = solve_steady_glide(model, 0.02, 0.02);
  ASSERT_TRUE(g) << g.reason;
  double max_dev = 0.0;
  for (const auto& row : log.rows) {
    for (int i = 3; i < 12; ++i) max_dev = std::max(max_dev, std::abs(row[1 + i] - g.glide->state()[i]));
  }
  EXPECT_LT(max_dev, 1e-9);
  const double V = g.glide->V, gamma = g.glide->glide_angle;
  EXPECT_NEAR(col(log, 6000, "x"), V * std::cos(gamma) * 600.0, 1e-6);
  EXPECT_NEAR(col(log, 6000, "z"), -V * std::sin(gamma) * 600.0, 1e-6);  // gamma < 0: it sinks
  EXPECT_EQ(col(log, 6000, "y"), 0.0);
  // and run.json records the command, the scenario bytes and how the run ended
  const std::string json = read_text(dir.file("out/run.json"));
  EXPECT_NE(json.find("\"scenario_sha256\": \"" + sha256_file_hex(scenario) + "\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"command\": \"simulate\""), std::string::npos);
  EXPECT_NE(json.find(json_string(scenario)), std::string::npos);
  EXPECT_NE(json.find(std::string("\"version\": \"") + library_version() + "\""), std::string::npos);
  EXPECT_NE(json.find("\"integrator\": \"rk4\""), std::string::npos);
  EXPECT_NE(json.find("\"control_steps\": 6001"), std::string::npos);
  EXPECT_NE(json.find("\"integration_steps\": 60000"), std::string::npos);
  EXPECT_NE(json.find("\"stop_reason\": \"completed\""), std::string::npos);
  EXPECT_NE(json.find("\"wall_time_s\": "), std::string::npos);
}

TEST(CliSimulate, RunJsonRecordsTheStartTimeAndTheLogDoesNot) {
  // Given the straight glide simulated twice
  TempDir dir;
  const std::string scenario = kSource + "/config/scenarios/straight_glide.yaml";
  const double before = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  ASSERT_EQ(run_cli({"simulate", scenario, "--out", dir.file("a"), "--quiet"}, dir).exit_code, 0);
  ASSERT_EQ(run_cli({"simulate", scenario, "--out", dir.file("b"), "--quiet"}, dir).exit_code, 0);
  const double after = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  // Then each run.json says when its run started, as Unix time and as UTC in ISO 8601, the two
  // naming one instant, within the two runs (1 s of margin for a step of the system clock)
  for (const char* out : {"a", "b"}) {
    const std::string json = read_text(dir.file(std::string(out) + "/run.json"));
    std::smatch utc, unix_s;
    ASSERT_TRUE(std::regex_search(json, utc, std::regex(R"re("start_time_utc": "([0-9T:.Z-]+)")re"))) << json;
    ASSERT_TRUE(std::regex_search(json, unix_s, std::regex(R"re("start_unix_s": ([0-9.e+]+))re"))) << json;
    const double t = std::stod(unix_s[1].str());
    EXPECT_GE(t, before - 1.0);
    EXPECT_LE(t, after + 1.0);
    EXPECT_EQ(utc[1].str(), utc_iso8601(t));
    EXPECT_TRUE(std::regex_match(utc[1].str(), std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z)")));
  }
  // And the logs, which hold no absolute time, are the same bytes
  EXPECT_EQ(read_text(dir.file("a/log.csv")), read_text(dir.file("b/log.csv")));
}

TEST(CliSimulate, TailSpiralTurnsIntoADescendingHelix) {
  // Given the tail-spiral scenario: a straight glide, then the tail deflected at t = 60 s
  TempDir dir;
  const CliResult r = run_cli({"simulate", kSource + "/config/scenarios/tail_spiral.yaml", "--out", dir.file("o")}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable log = read_csv(dir.file("o/log.csv"));
  ASSERT_EQ(log.rows.size(), 6001u);
  // Then before the tail moves the motion stays in the vertical plane
  for (std::size_t k = 0; k <= 600; ++k) {
    EXPECT_EQ(col(log, k, "y"), 0.0);
    EXPECT_EQ(col(log, k, "phi"), 0.0);
  }
  // and afterwards the heading turns the same way all the time, through several full turns
  double turned = 0.0, path_length = 0.0;
  double x_min = 1e9, x_max = -1e9, y_min = 1e9, y_max = -1e9;
  for (std::size_t k = 1200; k < log.rows.size(); ++k) {  // from t = 120 s, after the transient
    const double dpsi = std::remainder(col(log, k, "psi") - col(log, k - 1, "psi"), 2.0 * kPi);
    EXPECT_LT(dpsi, 0.0) << "t = " << col(log, k, "t");
    turned += dpsi;
    path_length += std::hypot(col(log, k, "x") - col(log, k - 1, "x"), col(log, k, "y") - col(log, k - 1, "y"));
    x_min = std::min(x_min, col(log, k, "x"));
    x_max = std::max(x_max, col(log, k, "x"));
    y_min = std::min(y_min, col(log, k, "y"));
    y_max = std::max(y_max, col(log, k, "y"));
    // while it keeps sinking
    EXPECT_GT(col(log, k, "z"), col(log, k - 1, "z"));
  }
  EXPECT_GT(std::abs(turned), 4.0 * kPi);
  // and the horizontal path is a closed circle: long, but confined to a small region
  const double extent = std::max(x_max - x_min, y_max - y_min);
  EXPECT_GT(path_length, 4.0 * extent);
}

TEST(CliSimulate, ARunThatTurnsNonFiniteStopsWithACompleteLog) {
  // Given a scenario whose 1000 m/s start makes the RK4 integration diverge (see the file)
  TempDir dir;
  const CliResult r =
      run_cli({"simulate", kSource + "/tests/data/io/runaway_speed.yaml", "--out", dir.file("o")}, dir);
  // Then the run fails with exit code 1 and a message naming the variable and the time
  EXPECT_EQ(r.exit_code, 1) << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.err, m, std::regex("non-finite state (\\w+) at t = ([0-9.]+) s"))) << r.err;
  bool is_state = false;
  for (const char* name : kStateNames) is_state = is_state || m[1] == name;
  EXPECT_TRUE(is_state) << m[1];
  const double t_fail = std::stod(m[2]);
  // and the log parses completely, holds only finite samples, all before the failure
  const CsvTable log = read_csv(dir.file("o/log.csv"));
  ASSERT_GE(log.rows.size(), 1u);
  for (const auto& row : log.rows)
    for (double v : row) EXPECT_TRUE(std::isfinite(v));
  EXPECT_LT(log.rows.back()[0], t_fail);
  // and run.json says why it stopped
  const std::string json = read_text(dir.file("o/run.json"));
  EXPECT_NE(json.find("\"stop_reason\": \"non_finite\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"control_steps\": " + std::to_string(log.rows.size())), std::string::npos) << json;
}

TEST(CliSimulate, MaxLogSizeSetsTheLimitTheLogIsEstimatedAgainst) {
  // Given the ten-minute straight glide: 6001 rows of 19 columns, estimated at 2.7 MiB at most
  TempDir dir;
  const std::string scenario = kSource + "/config/scenarios/straight_glide.yaml";
  // When the limit is below the estimate, the run is refused at the key that sets its length
  const CliResult low = run_cli({"simulate", scenario, "--out", dir.file("low"), "--max-log-size", "1M"}, dir);
  EXPECT_EQ(low.exit_code, 2) << low.err;
  EXPECT_NE(low.err.find("straight_glide.yaml:6: duration: expected a run whose logs fit in --max-log-size = 1.0 MiB"),
            std::string::npos)
      << low.err;
  EXPECT_NE(low.err.find("6001 rows of 19 columns, up to 2.7 MiB"), std::string::npos) << low.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("low/log.csv")));
  // and when it is raised above the estimate, the same run completes within it
  const CliResult high =
      run_cli({"simulate", scenario, "--out", dir.file("high"), "--max-log-size", "3M", "--quiet"}, dir);
  EXPECT_EQ(high.exit_code, 0) << high.err;
  EXPECT_EQ(read_csv(dir.file("high/log.csv")).rows.size(), 6001u);
  EXPECT_LE(std::filesystem::file_size(dir.file("high/log.csv")), 3u << 20);
}

TEST(CliGlide, PrintsTheSolversGlideInSiAndDegrees) {
  TempDir dir;
  const CliResult r = run_cli({"glide", "--m0", "0.02", "--rp1", "0.02"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const SteadyGlideResult g = solve_steady_glide(GliderModel(miniglider_params()), 0.02, 0.02);
  ASSERT_TRUE(g);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("V +([-0-9.e]+) m/s"))) << r.out;
  EXPECT_NEAR(std::stod(m[1]), g.glide->V, 1e-8 * g.glide->V);
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("glide angle +([-0-9.e]+) rad \\(([-0-9.e]+) deg\\)"))) << r.out;
  EXPECT_NEAR(std::stod(m[1]), g.glide->glide_angle, 1e-8);
  EXPECT_NEAR(std::stod(m[2]), g.glide->glide_angle * 180.0 / kPi, 1e-4);
  EXPECT_NE(r.out.find("v_b"), std::string::npos);
  EXPECT_NE(r.out.find("alpha"), std::string::npos);
  EXPECT_NE(r.out.find("theta"), std::string::npos);
}

TEST(CliGlide, InverseGlideReturnsInputsWhoseGlideIsTheOneAskedFor) {
  // Given a glide angle and speed, the inverse solver gives (m0, rp1)
  TempDir dir;
  const CliResult r = run_cli({"glide", "--inverse", "--glide-angle", "-0.7", "--speed", "0.08"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::smatch m0, rp1;
  ASSERT_TRUE(std::regex_search(r.out, m0, std::regex("m0 +([-0-9.e]+) kg"))) << r.out;
  ASSERT_TRUE(std::regex_search(r.out, rp1, std::regex("rp1 +([-0-9.e]+) m"))) << r.out;
  // When the forward solver is run on those inputs
  const SteadyGlideResult g = solve_steady_glide(GliderModel(miniglider_params()), std::stod(m0[1]), std::stod(rp1[1]));
  // Then it glides at that angle and speed (to the 9 digits printed)
  ASSERT_TRUE(g) << g.reason;
  EXPECT_NEAR(g.glide->glide_angle, -0.7, 1e-6);
  EXPECT_NEAR(g.glide->V, 0.08, 1e-6);
}

TEST(CliGlide, NoEquilibriumExitsWith1AndSaysWhy) {
  // rp1 = 0 leaves the pitch moment C_M0 unbalanced, so no steady glide exists.
  TempDir dir;
  const CliResult r = run_cli({"glide", "--m0", "0.02", "--rp1", "0.0"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  const SteadyGlideResult g = solve_steady_glide(GliderModel(miniglider_params()), 0.02, 0.0);
  ASSERT_FALSE(g);
  EXPECT_NE(r.err.find(g.reason), std::string::npos) << r.err;
}
