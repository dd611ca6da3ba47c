// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "glidetrack/identification/identifiability.h"
#include "glidetrack/identification/local_refinement.h"
#include "glidetrack/identification/synthetic_log.h"
#include "glidetrack/identification/parameter_choice.h"

using namespace glidetrack;

namespace {

FlightLog make_log(const std::string& name, double noise_scale, std::uint64_t seed) {
  SyntheticLogOptions opt;
  opt.noise.position *= noise_scale;
  opt.noise.orientation *= noise_scale;
  opt.noise.angular_rate *= noise_scale;
  opt.seed = seed;
  const Scenario sc =
      load_scenario_file(std::string(GLIDETRACK_SOURCE_DIR) + "/config/identification/" + name + ".yaml");
  return flight_log_from_table(synthetic_log(sc, opt), name, {});
}

ReplaySettings steady_replay() {
  ReplaySettings r;
  r.initial.source = InitialStateSource::kSteadyGlide;
  return r;
}

std::vector<ParameterChoice> choose(const std::vector<std::string>& names, const VehicleParams& p, double rel) {
  std::vector<ParameterChoice> out;
  for (const std::string& n : names) {
    const int i = vehicle_parameter_index(n);
    const double v = vehicle_parameter(p, i);
    out.push_back({n, i, v - rel * std::abs(v), v + rel * std::abs(v)});
  }
  return out;
}

std::vector<int> indices(const std::vector<ParameterChoice>& c) {
  std::vector<int> out;
  for (const ParameterChoice& p : c) out.push_back(p.index);
  return out;
}

}  // namespace

TEST(Identifiability, OnlyTheProductOfOffsetMassAndItsOffsetIsIdentifiable) {
  // Given m_w and r_w3, which enter Eq. (2) only as the moment m_w g r_w x (R^T k)
  const TrajectoryCost cost({make_log("glide_sawtooth", 1.0, 1)}, CostWeights{}, steady_replay());
  const std::vector<ParameterChoice> c = choose({"m_w", "r_w3", "C_D0"}, miniglider_params(), 0.5);
  const IdentifiabilityReport rep = analyse_identifiability(cost, miniglider_params(), indices(c), {});
  // Then the information matrix loses one rank, both get infinite standard errors and name each other
  EXPECT_EQ(rep.rank, 2);
  EXPECT_TRUE(std::isinf(rep.parameters[0].std_error));
  EXPECT_TRUE(std::isinf(rep.parameters[1].std_error));
  EXPECT_FALSE(rep.parameters[0].well_determined);
  EXPECT_EQ(rep.parameters[0].most_correlated, 1);
  EXPECT_EQ(rep.parameters[1].most_correlated, 0);
  // while each alone would be seen by the logs, and C_D0 stays well determined
  EXPECT_TRUE(std::isfinite(rep.parameters[0].conditional_std_error));
  EXPECT_TRUE(rep.parameters[2].well_determined);
}

TEST(Identifiability, StandardErrorsScaleWithTheSensorNoise) {
  // Given the same manoeuvre logged with the documented noise and with half of it
  const VehicleParams truth = miniglider_params();
  const std::vector<ParameterChoice> c = choose({"C_D0", "C_L_alpha", "K_q2", "m1"}, truth, 0.5);
  const IdentifiabilityReport full = analyse_identifiability(
      TrajectoryCost({make_log("glide_pitch_steps", 1.0, 3)}, CostWeights{}, steady_replay()), truth, indices(c), {});
  const IdentifiabilityReport half = analyse_identifiability(
      TrajectoryCost({make_log("glide_pitch_steps", 0.5, 3)}, CostWeights{}, steady_replay()), truth, indices(c), {});
  // Then every standard error halves (weights stay 1/sigma^2 of the full noise; s^2 absorbs it)
  for (std::size_t j = 0; j < c.size(); ++j)
    EXPECT_NEAR(half.parameters[j].std_error / full.parameters[j].std_error, 0.5, 0.05) << c[j].name;
  EXPECT_NEAR(full.residual_variance, 1.0, 0.1);
  EXPECT_NEAR(half.residual_variance, 0.25, 0.03);
}

TEST(Identifiability, AFixedResidualVarianceGivesNoiseFreeLogsTheErrorsOfTheWeightsNoise) {
  // Given the same glide logged with the documented noise and without noise, weights 1/sigma^2
  const VehicleParams truth = miniglider_params();
  const std::vector<ParameterChoice> c = choose({"C_D0", "C_L_alpha", "K_q2", "m1"}, truth, 0.5);
  const TrajectoryCost noisy({make_log("glide_pitch_steps", 1.0, 3)}, CostWeights{}, steady_replay());
  const TrajectoryCost clean({make_log("glide_pitch_steps", 0.0, 3)}, CostWeights{}, steady_replay());
  IdentifiabilitySettings fixed;
  fixed.residual_variance = 1.0;
  const IdentifiabilityReport measured = analyse_identifiability(noisy, truth, indices(c), {});
  const IdentifiabilityReport estimated = analyse_identifiability(clean, truth, indices(c), {});
  const IdentifiabilityReport at_weights = analyse_identifiability(clean, truth, indices(c), fixed);
  // Then from its own residuals the noise-free log would call every parameter near exact
  EXPECT_LT(estimated.residual_variance, 1e-3);
  // while with s^2 fixed at 1 it gets the errors the noisy log measures, to the s^2 of its noise
  EXPECT_EQ(at_weights.residual_variance, 1.0);
  EXPECT_EQ(at_weights.residual_variance_estimate, estimated.residual_variance);
  for (std::size_t j = 0; j < c.size(); ++j) {
    EXPECT_LT(estimated.parameters[j].std_error, 0.05 * at_weights.parameters[j].std_error) << c[j].name;
    EXPECT_NEAR(at_weights.parameters[j].std_error / measured.parameters[j].std_error,
                1.0 / std::sqrt(measured.residual_variance), 0.05)
        << c[j].name;
  }
  // and a negative value is not a variance (0 means: estimate it)
  fixed.residual_variance = -1.0;
  EXPECT_THROW(validate(fixed), std::invalid_argument);
}

TEST(Identifiability, ReportedStandardErrorsAreCalibrated) {
  // Given 100 noise realisations of one glide, and the least-squares estimate of three
  // parameters from each (the polish, started at the truth)
  const VehicleParams truth = miniglider_params();
  const std::vector<ParameterChoice> c = choose({"C_D0", "C_L_alpha", "K_q2"}, truth, 0.5);
  int within1 = 0, within2 = 0, total = 0;
  for (std::uint64_t seed = 100; seed < 200; ++seed) {
    const TrajectoryCost cost({make_log("glide_pitch_steps", 1.0, seed)}, CostWeights{}, steady_replay());
    const RefinementResult fit = refine_levenberg_marquardt(cost, truth, c, {}, 1);
    const IdentifiabilityReport rep = analyse_identifiability(cost, fit.vehicle, indices(c), {}, 1);
    for (std::size_t j = 0; j < c.size(); ++j) {
      const double z = std::abs(vehicle_parameter(fit.vehicle, c[j].index) - vehicle_parameter(truth, c[j].index)) /
                       rep.parameters[j].std_error;
      within1 += z <= 1.0;
      within2 += z <= 2.0;
      ++total;
    }
  }
  // Then about 68 % of the errors lie within one standard error and 95 % within two. The 300
  // errors come in correlated triples (C_D0 and C_L_alpha trade off), so the tolerances are
  // those of about 150 independent draws, three binomial standard deviations wide.
  std::printf("[figure] trajectory fit, 100 noisy glides: %.1f %% of %d errors within 1 SE, %.1f %% within 2 SE\n",
              100.0 * within1 / total, total, 100.0 * within2 / total);
  EXPECT_NEAR(static_cast<double>(within1) / total, 0.683, 0.11);
  EXPECT_GE(static_cast<double>(within2) / total, 0.90);
}

TEST(LocalRefinement, NoiseFreeLogsAreFittedFromTwentyPercentOff) {
  // Given noise-free logs of a glide and a spiral, and six parameters 20 % off
  const VehicleParams truth = miniglider_params();
  const TrajectoryCost cost({make_log("glide_pitch_steps", 0.0, 1), make_log("spiral_tail_hold", 0.0, 2)},
                            CostWeights{}, steady_replay());
  const std::vector<ParameterChoice> c =
      choose({"C_D0", "C_L_alpha", "C_Fs_delta", "C_M0", "K_q1", "K_q2"}, truth, 0.5);
  VehicleParams start = truth;
  for (std::size_t j = 0; j < c.size(); ++j) vehicle_parameter(start, c[j].index) *= j % 2 ? 0.8 : 1.2;
  RefinementSettings rs;
  rs.max_iterations = 30;
  const RefinementResult r = refine_levenberg_marquardt(cost, start, c, rs);
  // Then the polish reaches a cost no higher than the truth's (which is not exactly 0: the replay
  // holds the inputs per 0.1 s sample, the logs come from rate-limited actuators at 0.01 s)
  // and returns every parameter to within 0.5 % of the truth
  EXPECT_LE(r.cost_after, cost(truth));
  EXPECT_LT(cost(truth), 1e-3);
  for (const ParameterChoice& p : c)
    EXPECT_NEAR(vehicle_parameter(r.vehicle, p.index), vehicle_parameter(truth, p.index),
                5e-3 * std::abs(vehicle_parameter(truth, p.index)))
        << p.name;
}

TEST(LocalRefinement, StepsStayInsideTheRanges) {
  // Given a range for C_D0 that excludes its true value
  const VehicleParams truth = miniglider_params();
  const TrajectoryCost cost({make_log("glide_sawtooth", 0.0, 1)}, CostWeights{}, steady_replay());
  std::vector<ParameterChoice> c = choose({"C_D0"}, truth, 0.5);
  c[0].min = 2.2;
  c[0].max = 3.0;
  VehicleParams start = truth;
  start.hydro.C_D0 = 2.8;
  const RefinementResult r = refine_levenberg_marquardt(cost, start, c, {});
  // Then it ends on the bound nearest the truth, never beyond it
  EXPECT_GE(r.vehicle.hydro.C_D0, 2.2);
  EXPECT_NEAR(r.vehicle.hydro.C_D0, 2.2, 1e-9);
  EXPECT_LT(r.cost_after, r.cost_before);
}
