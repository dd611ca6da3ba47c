// SPDX-License-Identifier: BSD-3-Clause
// Gain tuning on the benchmark's train split (simulation/tuning.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "glidetrack/io/config_reader.h"
#include "glidetrack/simulation/tuning.h"
#include "support/param_schema_checks.h"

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

namespace {

// Preset `r` of a preset file whose body is the keys of `c`.
ControllerSpec preset_of(const std::string& type, const test::ParamYaml& y) {
  test::ParamYaml copy = y;
  const std::string text = "controllers:\n  r:\n    type: " + type + "\n" + copy.text(4, 4);
  return read_controller_presets(ConfigNode::parse(text, "presets.yaml"), {"r"}, ActuatorLimits::paper()).front();
}

template <class S>
void expect_every_number_tunable_by_its_key(const ControllerSpec& spec, const S& config, const std::string& type) {
  // Given a preset, the real-valued settings its file reads (rows of kind number, in blocks it reads)
  std::vector<std::string> read_keys;
  S probe = config;
  for (const NumberRef& n : numbers_of(probe)) read_keys.push_back(n.key);
  // Then the tuner names exactly those
  EXPECT_EQ(tunable_parameters(spec), read_keys);
  for (const std::string& key : read_keys) {
    SCOPED_TRACE(key);
    // When one is set through the tuner to a new valid value
    ControllerSpec tuned = spec;
    double& value = tunable_parameter(tuned, key);
    const double v = value > 0.0 ? value * 0.5 : value + 0.5;
    value = v;
    // Then the preset is the one a file with that value at that key gives, and validate()
    // refuses it where the reader does (a rule: cross_track > 0 only with yaw: turn_rate)
    test::ParamYaml y = test::ParamYaml::of(config);
    y.set(key, shortest_decimal(v));
    auto validated = [&] {
      if (type == "pid")
        validate(tuned.pid);
      else
        validate(tuned.backstepping);
    };
    ControllerSpec from_file;
    try {
      from_file = preset_of(type, y);
    } catch (const ConfigError& e) {
      EXPECT_THROW(validated(), std::invalid_argument) << e.what();
      continue;
    }
    EXPECT_NO_THROW(validated());
    const std::vector<ParamRow> a = type == "pid" ? param_rows(tuned.pid) : param_rows(tuned.backstepping);
    const std::vector<ParamRow> b = type == "pid" ? param_rows(from_file.pid) : param_rows(from_file.backstepping);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].value, b[i].value) << a[i].key;
  }
}

}  // namespace

TEST(Tuning, EveryNumberOfAPresetIsTunableByItsKeyTheGovernorAndObserverIncluded) {
  // Given a backstepping preset of each yaw channel, and a pid preset
  for (YawChannel yaw : {YawChannel::kTurnRate, YawChannel::kSideslip, YawChannel::kFaithful}) {
    BacksteppingConfig c;
    c.yaw = yaw;
    expect_every_number_tunable_by_its_key(preset_of("backstepping", test::ParamYaml::of(c)), c, "backstepping");
  }
  expect_every_number_tunable_by_its_key(preset_of("pid", test::ParamYaml::of(PidConfig{})), PidConfig{}, "pid");
  // And the sink-rate governor and the current observer, once missing from the tuner, are named
  ControllerSpec recommended = preset_of("backstepping", test::ParamYaml::of(BacksteppingConfig{}));
  const std::vector<std::string> names = tunable_parameters(recommended);
  for (const char* key : {"glide_path.depth_allowance", "glide_path.depth_return", "glide_path.min_depth",
                          "current_observer.time_constant", "current_observer.max_speed"})
    EXPECT_NE(std::find(names.begin(), names.end(), key), names.end()) << key;
  // But a gain of a block the preset does not read is refused: it would change nothing
  EXPECT_THROW(tunable_parameter(recommended, "sideslip.k_psi"), std::invalid_argument);
}

TEST(Tuning, ATuningFileMayTuneTheGovernor) {
  const TuningSpec s = read_tuning(ConfigNode::parse(
      tuning_yaml("  glide_path.depth_allowance: [0.0, 0.3]\n  current_observer.time_constant: [0, 60]\n"),
      "tuning.yaml"));
  Eigen::VectorXd v(2);
  v << 0.05, 12.0;
  const ControllerSpec tuned = tuned_preset(s, v);
  EXPECT_EQ(tuned.backstepping.glide_path.depth_allowance, 0.05);
  EXPECT_EQ(tuned.backstepping.current_observer.time_constant, 12.0);
}
