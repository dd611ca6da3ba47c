// SPDX-License-Identifier: BSD-3-Clause
// The error budget of the output-feedback loop (error_budget.h), the truth-fed trial, the
// actuator-use and command-sensitivity measurements, and the targets of the full loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "glidetrack/references/paper_references.h"
#include "glidetrack/simulation/actuator_use.h"
#include "glidetrack/simulation/error_budget.h"

using namespace glidetrack;

namespace {

std::string config(const std::string& rel) { return std::string(GLIDETRACK_SOURCE_DIR) + "/config/" + rel; }

ExperimentStudy short_experiment(double duration, int trials) {
  ExperimentStudy s = read_experiment_study(ConfigNode::load_file(config("studies/paper_experiment.yaml")));
  s.settings.sim.duration = duration;
  s.trials = trials;
  return s;
}

// A budget over the shipped experiment study, with the given rows (YAML sequence items).
ErrorBudget budget_of(const std::string& rows) {
  const std::string text = "kind: error_budget\nname: test\nexperiment: " + config("studies/paper_experiment.yaml") +
                           "\nrows:\n" + rows;
  return read_error_budget(ConfigNode::parse(text, "budget.yaml"));
}

std::string budget_error(const std::string& rows) {
  try {
    budget_of(rows);
  } catch (const ConfigError& e) {
    return e.key_path() + ": " + e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(ActuatorUse, CountsLimitsTravelAndReversals) {
  // Given a tail with a +-0.2 rad range that moves at its 1.05 rad/s rate limit (0.105 rad per
  // 0.1 s step), rests at its range limit, then reverses
  ActuatorLimits lim = ActuatorLimits::paper();
  lim.delta = {-0.2, 0.2, 1.05};
  ActuatorUseAccumulator acc(lim);
  const double deltas[] = {0.0, 0.105, 0.2, 0.2, 0.095, 0.095};
  for (int k = 0; k < 6; ++k) acc.add(0.1 * k, Input{0.0, 0.0, deltas[k]});
  const ChannelUse u = acc.result().delta;
  // Then 2 of 6 samples are at the range limit, 2 of 5 steps at the rate limit, it travels
  // 0.305 rad in 0.5 s and reverses once
  EXPECT_DOUBLE_EQ(u.at_limit, 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(u.at_rate_limit, 2.0 / 5.0);
  EXPECT_NEAR(u.travel_per_minute, 0.305 / (0.5 / 60.0), 1e-9);
  EXPECT_NEAR(u.reversals_per_minute, 1.0 / (0.5 / 60.0), 1e-9);
  EXPECT_EQ(acc.result().m0.travel_per_minute, 0.0);
}

TEST(ExperimentTrial, FedTheTrueStateTheLoopIgnoresTheSensors) {
  // Given no current, the only randomness is in the sensors
  ExperimentStudy s = short_experiment(60.0, 1);
  s.settings.current = CurrentModel{};
  const GliderModel model(s.settings.model);
  auto run = [&](Feedback f, std::uint64_t seed) {
    ExperimentSettings st = s.settings;
    st.feedback = f;
    std::unique_ptr<Controller> c = make_controller(s.controllers.front(), model);
    return run_trial(st, *c, eq21_reference(), seed, nullptr).truth.e_rho;
  };
  // Then fed the truth the tracking does not depend on the sensor seed; fed the estimate it does
  EXPECT_EQ(run(Feedback::kTruth, 1), run(Feedback::kTruth, 2));
  EXPECT_NE(run(Feedback::kEstimate, 1), run(Feedback::kEstimate, 2));
}

TEST(CommandSensitivity, OfThePidTailToYawIsKpPlusKiTPlusKdOverT) {
  // PID on e_psi = eta - psi: delta = -(kp e + ki I + kd (e - e_prev) / T), so away from the
  // regularised zone d(delta)/d(psi) = kp + ki T + kd / T
  ExperimentStudy s = short_experiment(60.0, 1);
  const auto it = std::find_if(s.controllers.begin(), s.controllers.end(),
                               [](const ControllerSpec& c) { return c.type == ControllerSpec::Type::kPid; });
  ASSERT_NE(it, s.controllers.end());
  const ControllerSpec& pid = *it;
  const GliderModel model(s.settings.model);
  std::unique_ptr<Controller> c = make_controller(pid, model);
  State x;
  x.x << 0.0, 0.0, 0.4, 0.0, -0.3, 0.2, 0.03, 0.0, 0.005, 0.0, 0.0, 0.0;
  ReferenceSample r;
  r.P << 1.5, 1.0, 0.45, -0.3;  // 1.8 m away
  const double T = 0.1;
  c->compute(x, r, 0.0, ControlContext{Input{}, T});  // now the derivative has a previous error
  const std::unique_ptr<Controller> twin = c->clone();
  CommandSensitivity probe;
  probe.add(*c, x, r, T, ControlContext{Input{}, T});
  const double want = pid.pid.yaw.kp + pid.pid.yaw.ki * T + pid.pid.yaw.kd / T;
  EXPECT_NEAR(probe.rms()(2, kPsi), want, 1e-6 * want);
  // and the tail does not depend on depth, nor the buoyancy on yaw
  EXPECT_EQ(probe.rms()(2, kZ), 0.0);
  EXPECT_EQ(probe.rms()(0, kPsi), 0.0);
  // and probing left the controller as it was: its next command is that of a copy taken before
  EXPECT_EQ(c->compute(x, r, 2 * T, ControlContext{Input{}, T}).delta,
            twin->compute(x, r, 2 * T, ControlContext{Input{}, T}).delta);
}

TEST(ErrorBudget, TheFullRowReproducesTheExperimentStudyAndTruthRowsIgnoreTheSeed) {
  ErrorBudget b = budget_of(
      "  - {name: truth, feedback: truth, plant: nominal, current: false}\n"
      "  - {name: full, feedback: estimate, plant: perturbed, current: true, sensor_noise: [camera, imu, pressure]}\n");
  b.experiment.settings.sim.duration = 60.0;
  b.experiment.trials = 2;
  const ErrorBudgetResult r = run_error_budget(b, 2);
  const std::vector<ExperimentRun> study = run_experiment_study(b.experiment, "", 2);
  const std::size_t n_ctl = b.experiment.controllers.size();
  for (std::size_t ti = 0; ti < b.experiment.trajectories.size(); ++ti)
    for (std::size_t ci = 0; ci < n_ctl; ++ci) {
      const BudgetCell& truth = r.cells[0][ti][ci];
      const BudgetCell& full = r.cells[1][ti][ci];
      const ExperimentRun& run = study[ti * n_ctl + ci];
      EXPECT_EQ(truth.trials[0].truth.e_rho, truth.trials[1].truth.e_rho) << run.trajectory << "/" << run.controller;
      for (int k = 0; k < 2; ++k)
        EXPECT_EQ(full.trials[static_cast<std::size_t>(k)].truth.e_rho, run.trials[static_cast<std::size_t>(k)].truth.e_rho)
            << run.trajectory << "/" << run.controller << " trial " << k;
    }
}

TEST(ErrorBudget, ResultsDoNotDependOnTheThreadCount) {
  ErrorBudget b = budget_of(
      "  - {name: full, feedback: estimate, plant: perturbed, current: true, sensor_noise: [imu], sensitivity: true}\n");
  b.experiment.settings.sim.duration = 30.0;
  b.experiment.trials = 2;
  EXPECT_EQ(json_text(error_budget_json(b, run_error_budget(b, 1))),
            json_text(error_budget_json(b, run_error_budget(b, 2))));
}

TEST(ErrorBudget, BadRowsNameTheirKey) {
  EXPECT_NE(budget_error("  - {name: a, feedback: estimate, plant: perturbed, current: true, sensor_noise: [sonar]}\n")
                .find("rows[0].sensor_noise[0]"),
            std::string::npos);
  EXPECT_NE(budget_error("  - {name: a, feedback: estimate, plant: perturbed, current: true}\n").find("sensor_noise"),
            std::string::npos);
  EXPECT_NE(budget_error("  - {name: a, feedback: truth, plant: perturbed, current: true, controllers: {lqr: pid}}\n")
                .find("rows[0].controllers.lqr"),
            std::string::npos);
  EXPECT_NE(budget_error("  - {name: a, feedback: truth, plant: perturbed, current: true, compare_to: b}\n")
                .find("rows[0].compare_to"),
            std::string::npos);
  EXPECT_NE(budget_error("  - {name: a, feedback: truth, plant: perturbed, current: true}\n"
                         "  - {name: a, feedback: truth, plant: nominal, current: true}\n")
                .find("rows[1].name"),
            std::string::npos);
  EXPECT_NE(budget_error("  - {name: a, feedback: truth, plant: wobbly, current: true}\n").find("rows[0].plant"),
            std::string::npos);
}

TEST(ErrorBudget, TheOutputFeedbackLoopMeetsItsTargets) {
  // The full experiment study (10 trials, shipped sensors, perturbation and current) against the
  // same loop fed the true state (docs/reproduction.md, "Error budget").
  const ErrorBudget b = budget_of(
      "  - {name: truth, feedback: truth, plant: perturbed, current: true}\n"
      "  - {name: full, feedback: estimate, plant: perturbed, current: true, sensor_noise: [camera, imu, pressure]}\n");
  const ErrorBudgetResult r = run_error_budget(b, 2);
  const ExperimentStudy& e = b.experiment;
  for (std::size_t ti = 0; ti < e.trajectories.size(); ++ti)
    for (std::size_t ci = 0; ci < e.controllers.size(); ++ci) {
      const std::string name = e.trajectories[ti].first + "/" + e.controllers[ci].name;
      const auto& truth = r.cells[0][ti][ci].trials;
      const auto& full = r.cells[1][ti][ci].trials;
      auto mean = [](const std::vector<TrialMetrics>& v, auto f) {
        const TrialStatistic s = trial_statistic(v, f);
        EXPECT_EQ(s.left_out, 0);
        return s.mean;
      };
      const auto e_rho = [](const TrialMetrics& t) { return t.truth.e_rho; };
      const auto travel = [](const TrialMetrics& t) { return t.actuators.delta.travel_per_minute; };
      const auto at_limit = [](const TrialMetrics& t) { return t.actuators.delta.at_limit; };
      // Every controller: mean RMS e_rho at most 1.3 times that of the truth-fed loop, plus the
      // RMS error of the position estimate, which no controller can see (0.02 m on Eq. 22; on
      // Eq. 21, which leaves the tank at 255 s and runs on dead reckoning after, 0.17-0.43 m)
      const auto pos = [](const TrialMetrics& t) { return t.position_rms_estimation_error; };
      EXPECT_LE(mean(full, e_rho), 1.3 * mean(truth, e_rho) + mean(full, pos)) << name;
      if (e.controllers[ci].type == ControllerSpec::Type::kBackstepping) {
        // Backstepping: the tail at a range limit in at most 5 % of the steps
        EXPECT_LE(mean(full, at_limit), 0.05) << name;
        // and, for the proposed and the recommended design, travelling at most twice as far as
        // in the truth-fed loop (the baseline misses this on Eq. 21, through one trial: 0.49 ±
        // 0.57 rad/min against 0.18; docs/reproduction.md)
        if (e.controllers[ci].name != "baseline") {
          EXPECT_LE(mean(full, travel), 2.0 * mean(truth, travel)) << name;
        }
      }
      if (name == "eq21/proposed") {
        EXPECT_LE(mean(full, e_rho), 0.643);  // Table 3
      }
    }
}
