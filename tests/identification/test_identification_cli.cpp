// SPDX-License-Identifier: BSD-3-Clause
// End-to-end runs of `glidetrack identify`, `fit-coefficients` and `make-force-table`.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

#include "cli/cli_run.h"
#include "glidetrack/identification/force_table.h"
#include "glidetrack/identification/synthetic_log.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;
using namespace glidetrack::testing_cli;

namespace {

const std::string kSource = GLIDETRACK_SOURCE_DIR;

// Rows of a CSV with a header, as maps of column name -> text.
std::vector<std::map<std::string, std::string>> read_rows(const std::string& path) {
  std::stringstream in(read_text(path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream h(line);
    std::string c;
    while (std::getline(h, c, ',')) header.push_back(c);
  }
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream r(line);
    std::string c;
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; std::getline(r, c, ','); ++i) row[header.at(i)] = c;
    rows.push_back(row);
  }
  return rows;
}

double num(const std::map<std::string, std::string>& row, const std::string& key) { return std::stod(row.at(key)); }

// A run file around one log file, with the given parameters block.
std::string run_file(const std::string& log_path, const std::string& parameters) {
  return "vehicle: " + kSource + "/config/vehicles/miniglider.yaml\n" + "parameters:\n" + parameters +
         "logs:\n  - {name: glide, file: " + log_path + "}\npso: {particles: 4, max_iterations: 1}\n";
}

std::string glide_log_text() {
  const Scenario sc = load_scenario_file(kSource + "/config/identification/glide_pitch_steps.yaml");
  TempDir d;
  write_csv_table(synthetic_log(sc, SyntheticLogOptions{}), d.file("log.csv"));
  return read_text(d.file("log.csv"));
}

// Replaces the n-th data row's cell of column `col` (header counted as row 1).
std::string with_cell(const std::string& text, int row, const std::string& col, const std::string& value) {
  std::stringstream in(text);
  std::string line, out;
  std::vector<std::string> header;
  int r = 0;
  int ci = -1;
  while (std::getline(in, line)) {
    ++r;
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    if (r == 1) {
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (cells[i] == col) ci = static_cast<int>(i);
    } else if (r == row) {
      cells.at(static_cast<std::size_t>(ci)) = value;
    }
    for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
    out += "\n";
  }
  return out;
}

std::string without_column(const std::string& text, const std::string& col) {
  std::stringstream in(text);
  std::string line, out;
  int ci = -1;
  bool first = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    if (first)
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (cells[i] == col) ci = static_cast<int>(i);
    first = false;
    cells.erase(cells.begin() + ci);
    for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
    out += "\n";
  }
  return out;
}

const std::string kOneParameter = "  C_D0: {min: 1.0, max: 3.0}\n";

}  // namespace

TEST(IdentifyCli, SyntheticStudyRecoversTheWellDeterminedParametersAndPredictsTheHeldOutLog) {
  // Given the documented study: two glides and one spiral fitted, one spiral held out, sensor
  // noise 0.05 m / 1 deg / 0.01 rad/s, 15 parameters started 30 % off, 100 particles x 100 iterations
  TempDir dir;
  const CliResult r = run_cli({"identify", kSource + "/config/identification/miniglider_synthetic.yaml", "--out",
                               dir.path(), "--no-plots", "--quiet"},
                              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto params = read_rows(dir.file("parameters.csv"));
  ASSERT_EQ(params.size(), 15u);
  int well = 0;
  for (const auto& p : params) {
    const double truth = num(p, "truth"), start = num(p, "start"), id = num(p, "identified");
    // The start really is 30 % off
    EXPECT_NEAR(std::abs(start / truth - 1.0), 0.3, 1e-9) << p.at("name");
    if (p.at("well_determined") == "1") {
      ++well;
      // Then every parameter the report marks well determined is within 10 % of the truth
      EXPECT_LT(std::abs(id - truth), 0.10 * std::abs(truth)) << p.at("name");
      // and within four of its standard errors
      EXPECT_LT(std::abs(id - truth), 4.0 * num(p, "std_error")) << p.at("name");
    }
  }
  // and at least half of them are marked so
  EXPECT_GE(2 * well, static_cast<int>(params.size()));
  // and the held-out spiral is replayed to within twice the sensor noise
  const auto logs = read_rows(dir.file("logs.csv"));
  ASSERT_EQ(logs.size(), 4u);
  const auto& hold = logs[3];
  ASSERT_EQ(num(hold, "holdout"), 1.0);
  EXPECT_LT(num(hold, "rms_position_identified"), 2.0 * 0.05);
  EXPECT_LT(num(hold, "rms_orientation_identified"), 2.0 * kPi / 180.0);
  EXPECT_LT(num(hold, "rms_angular_velocity_identified"), 2.0 * 0.01);
  // where the start vehicle was far off
  EXPECT_GT(num(hold, "rms_orientation_start"), 2.0 * kPi / 180.0);
  // and the swarm's convergence was recorded: best cost never rises, 101 rows
  const auto conv = read_rows(dir.file("convergence.csv"));
  ASSERT_EQ(conv.size(), 101u);
  for (std::size_t i = 1; i < conv.size(); ++i) EXPECT_LE(num(conv[i], "best_cost"), num(conv[i - 1], "best_cost"));

  // And the identified vehicle file is loadable, and `simulate` runs it as it is
  const VehicleParams v = load_vehicle_file(dir.file("vehicle.yaml"));
  EXPECT_NEAR(v.hydro.C_D0, num(params[3], "identified"), 1e-12);
  std::string scenario = read_text(kSource + "/config/identification/glide_sawtooth.yaml");
  const std::string key = "vehicle: ../vehicles/miniglider.yaml";
  scenario.replace(scenario.find(key), key.size(), "vehicle: " + dir.file("vehicle.yaml"));
  write_text(dir.file("scenario.yaml"), scenario);
  const CliResult sim = run_cli({"simulate", dir.file("scenario.yaml"), "--out", dir.file("sim")}, dir);
  EXPECT_EQ(sim.exit_code, 0) << sim.err;
  // And the report names start, identified value, range and verdict of each parameter
  const std::string report = read_text(dir.file("report.md"));
  EXPECT_NE(report.find("| K_q2 | m s/rad | -10.472 |"), std::string::npos);
  EXPECT_NE(report.find("well determined"), std::string::npos);
  EXPECT_NE(report.find("cannot be fitted from static CFD"), std::string::npos);
}

TEST(IdentifyCli, TheResultDoesNotDependOnTheThreadCount) {
  TempDir a, b;
  const std::string run = kSource + "/tests/data/identification/quick_synthetic.yaml";
  const CliResult ra = run_cli({"identify", run, "--out", a.path(), "--no-plots", "--threads", "1"}, a);
  const CliResult rb = run_cli({"identify", run, "--out", b.path(), "--no-plots", "--threads", "2"}, b);
  ASSERT_EQ(ra.exit_code, 0) << ra.err;
  ASSERT_EQ(rb.exit_code, 0) << rb.err;
  EXPECT_EQ(read_text(a.file("parameters.csv")), read_text(b.file("parameters.csv")));
  EXPECT_EQ(read_text(a.file("vehicle.yaml")), read_text(b.file("vehicle.yaml")));
  EXPECT_EQ(read_text(a.file("logs/glide.csv")), read_text(b.file("logs/glide.csv")));
  // and, stderr not being a terminal, no progress line is written (cli/test_cli_conventions.cpp
  // checks the line on a terminal)
  EXPECT_EQ(ra.err.find("iterations"), std::string::npos) << ra.err;
}

TEST(IdentifyCli, FiguresAreWrittenUnlessSkipped) {
  TempDir dir;
  const CliResult r = run_cli(
      {"identify", kSource + "/tests/data/identification/quick_synthetic.yaml", "--out", dir.path(), "--quiet"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* png : {"convergence.png", "overlay_glide.png", "overlay_spiral.png"})
    EXPECT_TRUE(std::filesystem::file_size(dir.file(png)) > 10000) << png;
}

TEST(IdentifyCli, ALogWithAMissingColumnIsBadInput) {
  TempDir dir;
  write_text(dir.file("log.csv"), without_column(glide_log_text(), "psi"));
  write_text(dir.file("run.yaml"), run_file(dir.file("log.csv"), kOneParameter));
  const CliResult r = run_cli({"identify", dir.file("run.yaml"), "--out", dir.file("out"), "--no-plots"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir.file("log.csv") + ": missing column 'psi'"), std::string::npos) << r.err;
}

TEST(IdentifyCli, ALogWithANanRowIsBadInput) {
  TempDir dir;
  write_text(dir.file("log.csv"), with_cell(glide_log_text(), 40, "w2", "nan"));
  write_text(dir.file("run.yaml"), run_file(dir.file("log.csv"), kOneParameter));
  const CliResult r = run_cli({"identify", dir.file("run.yaml"), "--out", dir.file("out"), "--no-plots"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir.file("log.csv") + ":40: column w2: value is not finite"), std::string::npos) << r.err;
}

TEST(IdentifyCli, ALogWhoseTimeGoesBackIsBadInput) {
  TempDir dir;
  write_text(dir.file("log.csv"), with_cell(glide_log_text(), 12, "t", "0.5"));
  write_text(dir.file("run.yaml"), run_file(dir.file("log.csv"), kOneParameter));
  const CliResult r = run_cli({"identify", dir.file("run.yaml"), "--out", dir.file("out"), "--no-plots"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir.file("log.csv") + ":12: column t: time 0.5 s does not increase"), std::string::npos)
      << r.err;
}

TEST(IdentifyCli, ARangeWhoseMinIsNotBelowItsMaxIsBadInput) {
  TempDir dir;
  write_text(dir.file("log.csv"), glide_log_text());
  write_text(dir.file("run.yaml"),
             run_file(dir.file("log.csv"), kOneParameter + "  K_q2: {min: -10.0, max: -20.0}\n"));
  const CliResult r = run_cli({"identify", dir.file("run.yaml"), "--out", dir.file("out"), "--no-plots"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  // The message names file, line and key
  EXPECT_NE(r.err.find(dir.file("run.yaml") + ":4: parameters.K_q2: expected a range whose min is below its max"),
            std::string::npos)
      << r.err;
}

TEST(IdentifyCli, UnknownParametersAndRangesWithoutTheStartValueAreBadInput) {
  TempDir dir;
  write_text(dir.file("log.csv"), glide_log_text());
  write_text(dir.file("run.yaml"), run_file(dir.file("log.csv"), "  C_Q: {min: 0, max: 1}\n"));
  CliResult r = run_cli({"identify", dir.file("run.yaml"), "--out", dir.file("out"), "--no-plots"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("parameters.C_Q: expected an identifiable parameter name"), std::string::npos) << r.err;
  write_text(dir.file("run.yaml"), run_file(dir.file("log.csv"), "  C_D0: {min: 2.5, max: 3.0}\n"));
  r = run_cli({"identify", dir.file("run.yaml"), "--out", dir.file("out"), "--no-plots"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expected a range that contains the start value 1.985"), std::string::npos) << r.err;
}

TEST(IdentifyCli, ParametersThatDoNotActOnTheVehicleAreBadInput) {
  // Given run files for Seawing, a rigid body without a tail that turns by rolling its mass
  TempDir dir;
  const auto run_with = [&](const std::string& parameters, const std::string& extra = "") {
    write_text(dir.file("run.yaml"),
               "vehicle: " + kSource + "/config/vehicles/seawing.yaml\n" + extra + "parameters:\n" + parameters +
                   "logs:\n  - name: spiral\n    synthetic: {scenario: " + kSource +
                   "/config/identification/seawing_spiral_roll_hold.yaml}\npso: {particles: 4, max_iterations: 1}\n");
    return run_cli({"identify", dir.file("run.yaml"), "--out", dir.file("out"), "--no-plots", "--quiet"}, dir);
  };
  // Then a field of the lumped model is refused at its key, naming the model it belongs to
  CliResult r = run_with("  m1: {min: 1.0, max: 30.0}\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("run.yaml:3: parameters.m1: expected a parameter of"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("m1 belongs to the lumped model"), std::string::npos) << r.err;
  // and so is a tail term, which multiplies a tail angle the vehicle does not have
  r = run_with("  C_MY_delta: {min: -1.0, max: 1.0}\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("C_MY_delta multiplies the tail angle, and the vehicle has no tail"), std::string::npos)
      << r.err;
  // and an added mass whose range reaches below zero
  r = run_with("  Z_wdot: {min: -1.0, max: 100.0}\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("parameters.Z_wdot.min: expected min >= 0: Z_wdot cannot be negative"), std::string::npos)
      << r.err;
  // and a truth vehicle of another kind, whose fields the report could not compare
  r = run_with("  K_q3: {min: -2.0, max: -0.1}\n", "truth_vehicle: " + kSource + "/config/vehicles/miniglider.yaml\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("truth_vehicle: expected a vehicle of the start vehicle's kind (a rigid body with a rolling "
                       "mass"),
            std::string::npos)
      << r.err;
  // while the rigid body's own fields are run, its logs holding gamma and no delta
  r = run_with("  K_q3: {min: -2.0, max: -0.1}\n  Z_wdot: {min: 10.0, max: 100.0}\n");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string log = read_text(dir.file("out/logs/spiral.csv"));
  const std::string header = log.substr(0, log.find('\n'));
  EXPECT_NE(header.find(",gamma,"), std::string::npos) << header;
  EXPECT_EQ(header.find("delta"), std::string::npos) << header;
}

TEST(IdentifyCli, AResidualVarianceToFixMustBePositive) {
  TempDir dir;
  write_text(dir.file("log.csv"), glide_log_text());
  write_text(dir.file("run.yaml"), run_file(dir.file("log.csv"), kOneParameter) +
                                       "identifiability: {residual_variance: 0.0}\n");
  const CliResult r = run_cli({"identify", dir.file("run.yaml"), "--out", dir.file("out"), "--no-plots"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("identifiability.residual_variance"), std::string::npos) << r.err;
}

TEST(FitCoefficientsCli, ATable1ForceTableGivesBackTable1) {
  // Given a noise-free table generated from the Table 1 vehicle file
  TempDir dir;
  const std::string vehicle = kSource + "/config/vehicles/miniglider.yaml";
  ASSERT_EQ(run_cli({"make-force-table", vehicle, "--out", dir.file("table")}, dir).exit_code, 0);
  // When it is fitted
  const CliResult r =
      run_cli({"fit-coefficients", dir.file("table/force_table.csv"), "--out", dir.file("fit"), "--vehicle", vehicle}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Then the fitted vehicle equals Table 1 to 1e-9 in every coefficient, K_q1..3 kept from the vehicle
  const VehicleParams truth = miniglider_params(), fitted = load_vehicle_file(dir.file("fit/vehicle.yaml"));
  const double t[] = {truth.hydro.C_D0,       truth.hydro.C_D_alpha, truth.hydro.C_D_delta, truth.hydro.C_Fs_beta,
                      truth.hydro.C_Fs_delta, truth.hydro.C_L0,      truth.hydro.C_L_alpha, truth.hydro.C_MR_beta,
                      truth.hydro.C_M0,       truth.hydro.C_MP_alpha, truth.hydro.C_MY_beta, truth.hydro.C_MY_delta};
  const double f[] = {fitted.hydro.C_D0,       fitted.hydro.C_D_alpha, fitted.hydro.C_D_delta, fitted.hydro.C_Fs_beta,
                      fitted.hydro.C_Fs_delta, fitted.hydro.C_L0,      fitted.hydro.C_L_alpha, fitted.hydro.C_MR_beta,
                      fitted.hydro.C_M0,       fitted.hydro.C_MP_alpha, fitted.hydro.C_MY_beta, fitted.hydro.C_MY_delta};
  for (int i = 0; i < 12; ++i) EXPECT_LT(std::abs(f[i] - t[i]), 1e-9 * std::abs(t[i])) << i;
  EXPECT_EQ(fitted.hydro.K_q2, truth.hydro.K_q2);
  // and the report gives standard errors and says why K_q1..3 are not fitted
  const std::string report = read_text(dir.file("fit/report.md"));
  EXPECT_NE(report.find("| C_L^alpha | rad^-1 | L |"), std::string::npos) << report;
  EXPECT_NE(report.find("Not fitted: K_q1, K_q2, K_q3"), std::string::npos);
  EXPECT_EQ(read_rows(dir.file("fit/coefficients.csv")).size(), 12u);
}

TEST(FitCoefficientsCli, NoisyMixedSweepsStayWithinTheirStandardErrors) {
  TempDir dir;
  const std::string vehicle = kSource + "/config/vehicles/miniglider.yaml";
  ASSERT_EQ(run_cli({"make-force-table", vehicle, "--out", dir.file("table"), "--mixed", "--points", "5",
                     "--speeds", "0.1,0.3", "--force-noise", "0.003", "--moment-noise", "0.0003", "--seed", "11"},
                    dir)
                .exit_code,
            0);
  ASSERT_EQ(run_cli({"fit-coefficients", dir.file("table/force_table.csv"), "--out", dir.file("fit")}, dir).exit_code, 0);
  const VehicleParams truth = miniglider_params();
  const std::map<std::string, double> t = {
      {"C_D0", truth.hydro.C_D0},           {"C_D_alpha", truth.hydro.C_D_alpha},   {"C_D_delta", truth.hydro.C_D_delta},
      {"C_Fs_beta", truth.hydro.C_Fs_beta}, {"C_Fs_delta", truth.hydro.C_Fs_delta}, {"C_L0", truth.hydro.C_L0},
      {"C_L_alpha", truth.hydro.C_L_alpha}, {"C_MR_beta", truth.hydro.C_MR_beta},   {"C_M0", truth.hydro.C_M0},
      {"C_MP_alpha", truth.hydro.C_MP_alpha}, {"C_MY_beta", truth.hydro.C_MY_beta}, {"C_MY_delta", truth.hydro.C_MY_delta}};
  for (const auto& row : read_rows(dir.file("fit/coefficients.csv")))
    EXPECT_LT(std::abs(num(row, "value") - t.at(row.at("name"))), 3.0 * num(row, "std_error")) << row.at("name");
}

TEST(FitCoefficientsCli, BadTablesAreBadInput) {
  TempDir dir;
  write_text(dir.file("t.csv"), "V,alpha,beta,delta,D,Fs,L,M1,M2\n0.3,0,0,0,1,0,0,0,0\n");
  CliResult r = run_cli({"fit-coefficients", dir.file("t.csv"), "--out", dir.file("fit")}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir.file("t.csv") + ":1: expected a column 'M3'"), std::string::npos) << r.err;
  // A table with alpha sweeps only cannot determine the tail coefficients
  std::string text = "V,alpha,beta,delta,D,Fs,L,M1,M2,M3\n";
  for (double a : {-0.2, -0.1, 0.0, 0.1, 0.2}) text += "0.3," + std::to_string(a) + ",0.1,0,1,0,1,0,0,0\n";
  write_text(dir.file("t.csv"), text);
  r = run_cli({"fit-coefficients", dir.file("t.csv"), "--out", dir.file("fit")}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("delta^2 is zero in every row, so C_D^delta is not determined"), std::string::npos) << r.err;
}
