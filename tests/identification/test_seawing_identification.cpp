// SPDX-License-Identifier: BSD-3-Clause
// Identification of a rigid-body glider that turns by rolling its movable mass: the Seawing
// study of docs/identification.md (config/identification/seawing_synthetic.yaml), on its
// noise-free synthetic logs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>

#include "glidetrack/identification/identification.h"
#include "glidetrack/identification/identification_config.h"
#include "glidetrack/identification/synthetic_log.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;

namespace {

const std::string kStudy = std::string(GLIDETRACK_SOURCE_DIR) + "/config/identification/seawing_synthetic.yaml";

// The study's problem with its logs simulated in memory, as `identify` simulates them.
IdentificationProblem study_problem(const IdentificationConfig& config) {
  IdentificationProblem problem = identification_problem(config);
  for (const LogSource& src : config.logs)
    problem.logs.push_back(
        {src.name, src.holdout, flight_log_from_table(synthetic_log(*src.scenario, src.synthetic), src.name,
                                                      log_requirements(config))});
  return problem;
}

// One run of the study: the swarm cut to 16 particles x 10 iterations so the run stays short;
// the polish takes it to the same minimum as the shipped budget (docs/identification.md gives
// both).
struct StudyRun {
  IdentificationConfig config;
  IdentificationProblem problem;
  IdentificationResult result;
};

StudyRun run_study() {
  StudyRun r;
  r.config = load_identification_config(kStudy);
  r.problem = study_problem(r.config);
  r.problem.pso.particles = 16;
  r.problem.pso.max_iterations = 10;
  r.result = identify(r.problem);
  return r;
}

const ParameterResult& parameter(const IdentificationResult& r, const std::string& name) {
  for (const ParameterResult& p : r.parameters)
    if (p.choice.name == name) return p;
  throw std::invalid_argument("no parameter " + name);
}

double correlation(const IdentificationResult& r, const std::string& a, const std::string& b) {
  int i = -1, j = -1;
  for (std::size_t k = 0; k < r.parameters.size(); ++k) {
    if (r.parameters[k].choice.name == a) i = static_cast<int>(k);
    if (r.parameters[k].choice.name == b) j = static_cast<int>(k);
  }
  return r.identifiability.correlation(i, j);
}

}  // namespace

TEST(SeawingIdentification, TheStudyIsNoiseFreeAndItsTruthReplaysItsLogs) {
  // Given the study's run file
  const IdentificationConfig config = load_identification_config(kStudy);
  // Then every log is synthetic and noise-free, and the verdicts are taken at the weights' noise
  ASSERT_EQ(config.logs.size(), 4u);
  for (const LogSource& src : config.logs) {
    ASSERT_TRUE(src.scenario) << src.name;
    EXPECT_EQ(src.synthetic.noise.position, 0.0) << src.name;
    EXPECT_EQ(src.synthetic.noise.orientation, 0.0) << src.name;
    EXPECT_EQ(src.synthetic.noise.angular_rate, 0.0) << src.name;
  }
  EXPECT_EQ(config.identifiability.residual_variance, 1.0);
  ASSERT_TRUE(config.truth);
  EXPECT_EQ(config.start.mass_model, MassModel::kRigidBody);
  EXPECT_FALSE(config.start.actuators.delta.used);
  EXPECT_TRUE(config.start.actuators.gamma.used);
  // and each chosen parameter starts 30 % off the truth
  for (const ParameterChoice& c : config.parameters) {
    const double truth = vehicle_parameter(*config.truth, c.index), start = vehicle_parameter(config.start, c.index);
    EXPECT_NEAR(std::abs(start / truth - 1.0), 0.3, 1e-9) << c.name;
  }
  // When each log is replayed under the truth from its own steady glide, with its logged gamma
  const IdentificationProblem problem = study_problem(config);
  for (const NamedLog& l : problem.logs) {
    const TrajectoryCost cost({l.log}, problem.weights, problem.replay);
    const ReplayErrors e = cost.errors(*config.truth, 0);
    // then it follows the log to far below the sensor noise the weights stand for (what is left
    // is the 10 Hz hold of inputs that the simulation moved every 0.05 s)
    EXPECT_FALSE(e.diverged) << l.name;
    EXPECT_LT(e.position, 0.005) << l.name;
    EXPECT_LT(e.orientation, 0.05 * kRadPerDeg) << l.name;
    EXPECT_LT(e.angular_velocity, 5e-4) << l.name;
    EXPECT_LT(cost(*config.truth), 0.05) << l.name;
  }
  // and the spirals do turn: the logged roll of the mass is not lost in the replay
  const NamedLog& spiral = problem.logs[2];
  ASSERT_EQ(spiral.name, "seawing_spiral_roll_hold");
  EXPECT_NEAR(spiral.log.u.back().gamma, kPi / 4.0, 1e-6);
  EXPECT_GT(std::abs(spiral.log.x.back()[kPsi] - spiral.log.x.front()[kPsi]), 0.5);
}

TEST(SeawingIdentification, RecoversTheWellDeterminedCoefficientsWithin3PercentAndStatesTheRest) {
  // Given the study, started 30 % off, fitted to two glides and a spiral
  const StudyRun run = run_study();
  const IdentificationResult& r = run.result;
  ASSERT_EQ(r.parameters.size(), 15u);
  // Then the fit gets below the truth's own cost (its residual is the replay's input hold)
  const double truth_cost = [&] {
    std::vector<FlightLog> fit;
    for (const NamedLog& l : run.problem.logs)
      if (!l.holdout) fit.push_back(l.log);
    return TrajectoryCost(fit, run.problem.weights, run.problem.replay)(*run.config.truth);
  }();
  EXPECT_LE(r.cost_identified, truth_cost);
  EXPECT_GT(r.cost_start, 1e3);
  // and every parameter the report calls well determined is within 3 % of the truth
  std::set<std::string> well;
  for (const ParameterResult& p : r.parameters) {
    const double truth = vehicle_parameter(*run.config.truth, p.choice.index);
    const double error = (p.identified - truth) / std::abs(truth);
    std::printf("[seawing] %-10s truth %12.6g identified %12.6g error %+7.3f %%  rel. std. error %7.3f %%  %s\n",
                p.choice.name.c_str(), truth, p.identified, 100.0 * error,
                100.0 * p.identifiability.relative_std_error,
                p.identifiability.well_determined ? "well determined" : "not determined by these manoeuvres");
    if (!p.identifiability.well_determined) continue;
    well.insert(p.choice.name);
    EXPECT_LT(std::abs(error), 0.03) << p.choice.name;
  }
  // and they are the seven docs/identification.md names: the glide polar, the pitch trim and
  // damping, and the sideslip terms that the spiral's sideslip sets
  EXPECT_EQ(well, (std::set<std::string>{"C_D0", "C_D_alpha", "C_L_alpha", "C_Fs_beta", "C_MR_beta", "C_M0", "K_q2"}));
  // and the held-out roll steps, never fitted, are predicted to millimetres
  const LogResult& hold = r.logs[3];
  ASSERT_TRUE(hold.holdout);
  EXPECT_LT(hold.errors_identified.position, 0.005);
  EXPECT_LT(hold.errors_identified.orientation, 0.05 * kRadPerDeg);
  EXPECT_GT(hold.errors_start.position, 1.0);
  // and what is left undetermined is the two trade-offs docs/identification.md explains: the
  // Munk moment (Z_wdot - X_udot) u w has the form of the pitch stiffness C_MP_alpha in a glide,
  // so only their sum is seen,
  EXPECT_LT(correlation(r, "C_MP_alpha", "Z_wdot"), -0.99);
  // and the yaw balance of a steady turn fixes C_MY_beta / K_q3 only (the yaw motion follows the
  // 2 s roll of the mass quasi-statically)
  EXPECT_GT(correlation(r, "C_MY_beta", "K_q3"), 0.99);
  for (const char* name : {"C_MP_alpha", "Z_wdot", "C_MY_beta", "K_q3"}) {
    const ParameterIdentifiability& id = parameter(r, name).identifiability;
    EXPECT_FALSE(id.well_determined) << name;
    // each seen by the logs when the other is known, and lost when both are estimated
    EXPECT_LT(id.conditional_std_error, 0.002 * std::abs(id.value)) << name;
    EXPECT_GT(id.relative_std_error, 0.05) << name;
  }
}
