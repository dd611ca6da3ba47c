// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "glidetrack/identification/coefficient_fit.h"
#include "glidetrack/identification/force_table.h"

using namespace glidetrack;

namespace {

// The Table 1 value of a fitted coefficient, by its field name.
double true_value(const HydroCoefficients& h, const std::string& name) {
  const std::pair<const char*, double> table[] = {
      {"C_D0", h.C_D0},           {"C_D_alpha", h.C_D_alpha},   {"C_D_delta", h.C_D_delta},
      {"C_Fs_beta", h.C_Fs_beta}, {"C_Fs_delta", h.C_Fs_delta}, {"C_L0", h.C_L0},
      {"C_L_alpha", h.C_L_alpha}, {"C_MR_beta", h.C_MR_beta},   {"C_M0", h.C_M0},
      {"C_MP_alpha", h.C_MP_alpha}, {"C_MY_beta", h.C_MY_beta}, {"C_MY_delta", h.C_MY_delta}};
  for (const auto& [n, v] : table)
    if (name == n) return v;
  ADD_FAILURE() << "unknown coefficient " << name;
  return NAN;
}

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "/" + name; }

}  // namespace

TEST(CoefficientFit, NoiselessPaperSweepsRecoverTable1To1e9) {
  // Given a one-variable-at-a-time table from the Table 1 coefficients, without noise,
  // written to CSV and read back
  const VehicleParams truth = miniglider_params();
  ForceSweepSpec spec;
  const std::string path = temp_path("table1_oaat.csv");
  write_force_table(generate_force_table(truth, spec), path);
  // When the coefficients are fitted
  const CoefficientFit fit = fit_coefficients(read_force_table(path), truth.rho, truth.S);
  // Then every fittable coefficient matches Table 1 to 1e-9 relative
  for (const CoefficientEstimate& e : fit.estimates) {
    const double t = true_value(truth.hydro, e.name);
    EXPECT_LT(std::abs(e.value - t), 1e-9 * std::abs(t)) << e.name;
  }
  // and the residuals are at rounding level
  for (const LoadFitResidual& r : fit.residuals) EXPECT_LT(r.rms, 1e-12) << r.load;
}

TEST(CoefficientFit, NoiselessMixedSweepsRecoverTable1To1e9) {
  // Given a grid of mixed (alpha, beta, delta) conditions at three speeds
  const VehicleParams truth = miniglider_params();
  ForceSweepSpec spec;
  spec.kind = SweepKind::kGrid;
  spec.points = 5;
  spec.speeds = {0.1, 0.25, 0.5};
  const CoefficientFit fit = fit_coefficients(generate_force_table(truth, spec), truth.rho, truth.S);
  for (const CoefficientEstimate& e : fit.estimates) {
    const double t = true_value(truth.hydro, e.name);
    EXPECT_LT(std::abs(e.value - t), 1e-9 * std::abs(t)) << e.name;
  }
}

TEST(CoefficientFit, WithNoiseTheErrorStaysWithinTheReportedStandardErrors) {
  // Given a paper-style table with 5 mN force noise and 0.5 mN m moment noise
  const VehicleParams truth = miniglider_params();
  ForceSweepSpec spec;
  spec.force_noise = 5e-3;
  spec.moment_noise = 5e-4;
  spec.seed = 7;
  const CoefficientFit fit = fit_coefficients(generate_force_table(truth, spec), truth.rho, truth.S);
  // Then each coefficient is within three of its standard errors of the truth
  for (const CoefficientEstimate& e : fit.estimates) {
    const double t = true_value(truth.hydro, e.name);
    EXPECT_GT(e.std_error, 0.0) << e.name;
    EXPECT_LT(std::abs(e.value - t), 3.0 * e.std_error) << e.name << " error " << e.value - t << " SE " << e.std_error;
  }
  // and the residual standard deviation of each load estimates the noise that was added
  for (const LoadFitResidual& r : fit.residuals) {
    const double sigma = r.unit == "N" ? spec.force_noise : spec.moment_noise;
    EXPECT_NEAR(r.sigma, sigma, 0.25 * sigma) << r.load;
  }
}

TEST(CoefficientFit, StandardErrorsAreCalibratedOverManyNoiseSeeds) {
  // Given 200 independent noisy tables (mixed sweeps)
  const VehicleParams truth = miniglider_params();
  ForceSweepSpec spec;
  spec.kind = SweepKind::kGrid;
  spec.points = 4;
  spec.force_noise = 2e-3;
  spec.moment_noise = 2e-4;
  int within1 = 0, within2 = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    spec.seed = seed;
    const CoefficientFit fit = fit_coefficients(generate_force_table(truth, spec), truth.rho, truth.S);
    for (const CoefficientEstimate& e : fit.estimates) {
      const double z = std::abs(e.value - true_value(truth.hydro, e.name)) / e.std_error;
      within1 += z <= 1.0;
      within2 += z <= 2.0;
      ++total;
    }
  }
  // Then about 68 % of the errors fall within one standard error and 95 % within two
  std::printf("[figure] coefficient fit, 200 noisy tables: %.1f %% of %d errors within 1 SE, %.1f %% within 2 SE\n",
              100.0 * within1 / total, total, 100.0 * within2 / total);
  EXPECT_NEAR(static_cast<double>(within1) / total, 0.683, 0.03);
  EXPECT_NEAR(static_cast<double>(within2) / total, 0.954, 0.015);
}

TEST(CoefficientFit, DampingIsNotPartOfTheFit) {
  // Given a vehicle with damping coefficients
  const VehicleParams truth = miniglider_params();
  const CoefficientFit fit = fit_coefficients(generate_force_table(truth, ForceSweepSpec{}), truth.rho, truth.S);
  // Then the fit leaves K_q1..3 at zero and with_fitted_coefficients keeps the vehicle's values
  EXPECT_EQ(fit.coefficients.K_q1, 0.0);
  const VehicleParams merged = with_fitted_coefficients(truth, fit);
  EXPECT_EQ(merged.hydro.K_q1, truth.hydro.K_q1);
  EXPECT_EQ(merged.hydro.K_q2, truth.hydro.K_q2);
  EXPECT_EQ(merged.hydro.K_q3, truth.hydro.K_q3);
  // and the report says why
  const std::string report = coefficient_fit_report(fit, "t.csv", truth.rho, truth.S);
  EXPECT_NE(report.find("cannot be fitted"), std::string::npos);
}

TEST(CoefficientFit, ATableWithoutTailSweepNamesTheUndeterminedCoefficient) {
  // Given a table in which delta is always zero
  const VehicleParams truth = miniglider_params();
  std::vector<ForceSample> rows = generate_force_table(truth, ForceSweepSpec{});
  std::vector<ForceSample> no_delta;
  for (const ForceSample& s : rows)
    if (s.delta == 0.0) no_delta.push_back(s);
  // Then the fit refuses and names C_D^delta
  try {
    fit_coefficients(no_delta, truth.rho, truth.S);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("C_D^delta"), std::string::npos) << e.what();
  }
}

TEST(CoefficientFit, ASingleAlphaMagnitudeCannotSeparateDragTerms) {
  // Given alpha only at +-0.2 and one speed: alpha^2 is constant, like the C_D0 column
  std::vector<ForceSample> rows;
  const VehicleParams v = miniglider_params();
  for (double a : {-0.2, 0.2, -0.2, 0.2})
    for (double d : {-0.5, 0.0, 0.5}) rows.push_back({0.3, a, d * 0.1, d, 1, 0, 0, 0, 0, 0});
  try {
    fit_coefficients(rows, v.rho, v.S);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cannot separate C_D0, C_D^alpha"), std::string::npos) << e.what();
  }
}

TEST(ForceTable, TheRowsOfASweepAreCountedAsItIsGenerated) {
  // Given one-at-a-time sweeps and a grid, when their rows are counted, then the count is that of
  // the generated table: speeds x 3 points, and speeds x points^3.
  const VehicleParams truth = miniglider_params();
  ForceSweepSpec spec;
  EXPECT_EQ(force_table_rows(spec), 2.0 * 3.0 * 15.0);
  EXPECT_EQ(force_table_rows(spec), static_cast<double>(generate_force_table(truth, spec).size()));
  spec.kind = SweepKind::kGrid;
  spec.points = 5;
  spec.speeds = {0.1, 0.25, 0.5};
  EXPECT_EQ(force_table_rows(spec), 3.0 * 125.0);
  EXPECT_EQ(force_table_rows(spec), static_cast<double>(generate_force_table(truth, spec).size()));
  // and a grid past the limit is refused by validate, before anything is allocated.
  spec.points = 101;
  EXPECT_GT(force_table_rows(spec), kMaxForceTableRows);
  EXPECT_THROW(validate(spec), std::invalid_argument);
}

TEST(ForceTable, MissingColumnIsNamed) {
  const std::string path = temp_path("missing.csv");
  std::ofstream(path) << "V,alpha,beta,D,Fs,L,M1,M2,M3\n0.3,0,0,1,0,0,0,0,0\n";
  try {
    read_force_table(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("'delta'"), std::string::npos) << m;
  }
}

TEST(ForceTable, NanAndNonPositiveSpeedAreNamedByRowAndColumn) {
  const std::string path = temp_path("nan.csv");
  std::ofstream(path) << "V,alpha,beta,delta,D,Fs,L,M1,M2,M3\n0.3,0,0,0,1,0,0,0,0,0\n0.3,0,0,0,nan,0,0,0,0,0\n";
  try {
    read_force_table(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nan.csv:3: column D: expected a finite value"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "V,alpha,beta,delta,D,Fs,L,M1,M2,M3\n0,0,0,0,1,0,0,0,0,0\n";
  try {
    read_force_table(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nan.csv:2: column V: expected a flow speed > 0"), std::string::npos) << e.what();
  }
}
