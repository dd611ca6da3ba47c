// SPDX-License-Identifier: BSD-3-Clause
// Gain tuning on the benchmark's train split (simulation/tuning.h).
#include <gtest/gtest.h>

#include <string>

#include "glidetrack/io/config_reader.h"
#include "glidetrack/simulation/tuning.h"

using namespace glidetrack;

namespace {

const std::string kConfig = std::string(GLIDETRACK_SOURCE_DIR) + "/config";

// A tuning file over the shipped benchmark and presets, with `body` after the common keys.
std::string tuning_yaml(const std::string& parameters, const std::string& extra = "") {
  return "kind: tuning\n"
         "name: test\n"
         "benchmark: " + kConfig + "/benchmarks/tracking.yaml\n"
         "controller_presets: " + kConfig + "/controllers/experiment.yaml\n"
         "preset: recommended\n"
         "cases: 8\n"
         "parameters:\n" + parameters +
         "pso: {particles: 3, iterations: 1, seed: 5}\n" + extra;
}

std::string error_of(const std::string& yaml) {
  try {
    read_tuning(ConfigNode::parse(yaml, "tuning.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Tuning, ParametersAreNamedByTheirKeyPathInThePreset) {
  const TuningSpec s = read_tuning(ConfigNode::parse(
      tuning_yaml("  glide_path.k_t: [0.05, 6.0]\n  turn_rate.lookahead: [1.0, 3.0]\n"), "tuning.yaml"));
  ASSERT_EQ(s.parameters.size(), 2u);
  ControllerSpec preset = s.preset;
  EXPECT_EQ(tunable_parameter(preset, "glide_path.k_t"), s.preset.backstepping.glide_path.k_t);
  EXPECT_EQ(tunable_parameter(preset, "turn_rate.lookahead"), s.preset.backstepping.turn_rate.lookahead);
  // And a value set through its path is the one the law gets
  Eigen::VectorXd v(2);
  v << 0.7, 2.5;
  const ControllerSpec tuned = tuned_preset(s, v);
  EXPECT_EQ(tuned.backstepping.glide_path.k_t, 0.7);
  EXPECT_EQ(tuned.backstepping.turn_rate.lookahead, 2.5);
  // A combination the law refuses is refused here too
  v << 0.7, -1.0;
  EXPECT_THROW(tuned_preset(s, v), std::invalid_argument);
}

TEST(Tuning, BadFilesAreRefusedAtTheirKey) {
  const std::string unknown = error_of(tuning_yaml("  glide_path.k_x: [0.0, 1.0]\n"));
  EXPECT_NE(unknown.find("parameters.glide_path.k_x"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("glide_path.k_t"), std::string::npos) << unknown;  // the names it knows
  const std::string outside = error_of(tuning_yaml("  glide_path.k_t: [0.05, 1.0]\n"));
  EXPECT_NE(outside.find("holds the preset's own value"), std::string::npos) << outside;
  const std::string empty_box = error_of(tuning_yaml("  glide_path.k_t: [2.0, 2.0]\n"));
  EXPECT_NE(empty_box.find("lower < upper"), std::string::npos) << empty_box;
  // The test split stays for reporting
  const std::string test_split = error_of(tuning_yaml("  glide_path.k_t: [0.05, 6.0]\n", "split: test\n"));
  EXPECT_NE(test_split.find("split"), std::string::npos) << test_split;
  EXPECT_NE(test_split.find("train"), std::string::npos) << test_split;
  EXPECT_NE(test_split.find("tuning.yaml:"), std::string::npos) << test_split;
}

TEST(Tuning, TheSwarmKeepsThePresetAsAStartAndIsTheSameOnAnyThreadCount) {
  // Given a small tuning problem: two gains, a few train cases, a small swarm
  const TuningSpec s = read_tuning(ConfigNode::parse(
      tuning_yaml("  glide_path.k_t: [0.05, 6.0]\n  turn_rate.k_psi: [0.05, 0.5]\n"), "tuning.yaml"));
  // When it runs on one thread and on two
  const TuningResult a = tune_controller(s, 1);
  const TuningResult b = tune_controller(s, 2);
  // Then both give the same bytes
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.best_score.cost, b.best_score.cost);
  EXPECT_EQ(tuning_summary(s, a), tuning_summary(s, b));
  EXPECT_EQ(tuning_values_yaml(s, a), tuning_values_yaml(s, b));
  // And the preset itself was one of the candidates, so the tuned one is no worse on these cases
  EXPECT_GT(a.feasible_cases, 0);
  EXPECT_GT(a.start_score.cases, 0);
  EXPECT_LE(a.start_score.cases, a.feasible_cases);
  EXPECT_LE(a.best_score.cost, a.start_score.cost);
  EXPECT_EQ(a.pso.evaluations, 6);
  for (Eigen::Index i = 0; i < a.best.size(); ++i) {
    EXPECT_GE(a.best[i], s.parameters[static_cast<std::size_t>(i)].lower);
    EXPECT_LE(a.best[i], s.parameters[static_cast<std::size_t>(i)].upper);
  }
  // And the score is the objective of its statistics
  const TuningScore& t = a.best_score;
  EXPECT_DOUBLE_EQ(t.cost, t.median + t.p90 + (1.0 - t.wins));
  EXPECT_LE(t.median, t.p90);
  EXPECT_LE(t.p90, t.worst);
}
