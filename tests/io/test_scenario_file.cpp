// SPDX-License-Identifier: BSD-3-Clause
// Scenario files: the example scenarios load, the readers fill the plain structs, and
// defaults come from one place (SimulationSettings, ActuatorLimits::paper()).
#include <gtest/gtest.h>

#include <cmath>

#include "glidetrack/io/scenario_file.h"
#include "glidetrack/model/steady_glide.h"

using namespace glidetrack;

namespace {
const std::string kScenarios = GLIDETRACK_SOURCE_DIR "/config/scenarios/";

template <typename F>
ConfigError expect_config_error(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ConfigError";
  return ConfigError("", 0, "", "");
}

// A minimal valid scenario around an explicit initial state; `extra` is appended.
std::string explicit_scenario(const std::string& extra = "") {
  return "vehicle: " GLIDETRACK_SOURCE_DIR "/config/vehicles/miniglider.yaml\n"
         "duration: 10\n"
         "integration: {method: dopri5, step: 0.05, tolerances: {abs: 1.0e-9}}\n"
         "control_rate: 4\n"
         "initial_state:\n"
         "  position: [1, 2, 3]\n"
         "  euler: [0.1, -0.2, 0.3]\n"
         "  v_body: [0.1, 0.0, 0.01]\n"
         "  w_body: [0, 0.01, 0]\n"
         "  inputs: {m0: 0.01, rp1: -0.01, delta: 0.2}\n"
         "inputs:\n"
         "  - {t: 0, m0: 0.01, rp1: -0.01, delta: 0.2}\n"
         "  - {t: 5, m0: 0.0, rp1: 0.0, delta: 0.0}\n" +
         extra;
}
}  // namespace

TEST(ScenarioFile, StraightGlideStartsOnTheSolversEquilibrium) {
  // Given the example straight-glide scenario
  const Scenario sc = load_scenario_file(kScenarios + "straight_glide.yaml");
  // Then its initial state is the steady glide for its inputs, with the actuators there too
  const GliderModel model(sc.vehicle);
  const SteadyGlideResult g = solve_steady_glide(model, 0.02, 0.02);
  ASSERT_TRUE(g) << g.reason;
  EXPECT_EQ(sc.initial.x, g.glide->state());
  EXPECT_EQ(sc.initial.achieved.m0, 0.02);
  EXPECT_EQ(sc.initial.achieved.rp1, 0.02);
  EXPECT_EQ(sc.initial.achieved.delta, 0.0);
  // and the settings are as written, with the paper's actuator limits
  EXPECT_EQ(sc.settings.duration, 600.0);
  EXPECT_EQ(sc.settings.dt, 0.01);
  EXPECT_EQ(sc.settings.control_period, 0.1);
  EXPECT_EQ(sc.settings.integrator, IntegratorKind::kRk4);
  EXPECT_EQ(sc.settings.limits.m0.max, ActuatorLimits::paper().m0.max);
  ASSERT_EQ(sc.inputs.size(), 1u);
  EXPECT_EQ(sc.vehicle_file, GLIDETRACK_SOURCE_DIR "/config/vehicles/miniglider.yaml");
  EXPECT_NO_THROW(InputSchedule{sc.inputs});
}

TEST(ScenarioFile, TailSpiralDeflectsTheTailAfterTheGlide) {
  const Scenario sc = load_scenario_file(kScenarios + "tail_spiral.yaml");
  const InputSchedule s(sc.inputs);
  EXPECT_EQ(s.at(0.0).delta, 0.0);
  EXPECT_GT(std::abs(s.at(sc.settings.duration).delta), 0.0);
}

TEST(ScenarioFile, ExplicitStateRateAndDopri5TolerancesAreRead) {
  const Scenario sc = read_scenario(ConfigNode::parse(explicit_scenario(), "e.yaml"));
  Vector12 x;
  x << 1, 2, 3, 0.1, -0.2, 0.3, 0.1, 0.0, 0.01, 0, 0.01, 0;
  EXPECT_EQ(sc.initial.x, x);
  EXPECT_EQ(sc.initial.achieved.delta, 0.2);
  EXPECT_EQ(sc.settings.control_period, 0.25);
  EXPECT_EQ(sc.settings.integrator, IntegratorKind::kDopri5);
  EXPECT_EQ(sc.settings.tolerances.abs, 1e-9);
  EXPECT_EQ(sc.settings.tolerances.rel, Dopri5Tolerances{}.rel);  // default kept
  EXPECT_EQ(sc.inputs[1].t, 5.0);
}

TEST(ScenarioFile, ActuatorLimitsOverrideOnlyTheFieldsGiven) {
  // Given limits that narrow the tail range only
  const ConfigNode n = ConfigNode::parse("delta: {min: -0.5, max: 0.5}\nm0: {rate: 0.002}\n", "l.yaml");
  const ActuatorLimits l = read_actuator_limits(n);
  const ActuatorLimits p = ActuatorLimits::paper();
  // Then the tail range changed, its rate did not, and the other channels are the paper's
  EXPECT_EQ(l.delta.min, -0.5);
  EXPECT_EQ(l.delta.max, 0.5);
  EXPECT_EQ(l.delta.rate, p.delta.rate);
  EXPECT_EQ(l.m0.rate, 0.002);
  EXPECT_EQ(l.m0.min, p.m0.min);
  EXPECT_EQ(l.rp1.max, p.rp1.max);
  EXPECT_NO_THROW(n.finish());
}

TEST(ScenarioFile, LimitsNeedMinBelowMaxAndAPositiveRate) {
  EXPECT_EQ(expect_config_error([] { read_actuator_limits(ConfigNode::parse("rp1: {min: 0.05}\n", "l.yaml")); })
                .key_path(),
            "rp1.min");
  EXPECT_EQ(expect_config_error([] { read_actuator_limits(ConfigNode::parse("delta: {rate: 0}\n", "l.yaml")); })
                .key_path(),
            "delta.rate");
  EXPECT_EQ(expect_config_error([] { read_actuator_limits(ConfigNode::parse("tail: {rate: 1}\n", "l.yaml")); })
                .key_path(),
            "tail");
}

TEST(ScenarioFile, ControlPeriodMustBeAWholeMultipleOfTheStep) {
  const ConfigNode n =
      ConfigNode::parse("duration: 10\nintegration: {method: rk4, step: 0.02}\ncontrol_period: 0.05\n", "c.yaml");
  const ConfigError e = expect_config_error([&] { read_simulation_settings(n, ActuatorLimits::paper()); });
  EXPECT_EQ(e.key_path(), "control_period");
  EXPECT_EQ(e.line(), 3);
}

TEST(ScenarioFile, DurationMustBeAWholeNumberOfControlPeriods) {
  // Given a 10 s run with a 3 s control period, whose last sample would fall at 9 s
  const ConfigNode n =
      ConfigNode::parse("duration: 10\nintegration: {method: rk4, step: 0.5}\ncontrol_period: 3\n", "d.yaml");
  // Then the duration is rejected
  const ConfigError e = expect_config_error([&] { read_simulation_settings(n, ActuatorLimits::paper()); });
  EXPECT_EQ(e.key_path(), "duration");
  EXPECT_EQ(e.line(), 1);
}

TEST(ScenarioFile, InitialInputsMustLieWithinTheActuatorRange) {
  std::string text = explicit_scenario("actuator_limits: {delta: {min: -0.1, max: 0.1}}\n");
  const ConfigError e = expect_config_error([&] { read_scenario(ConfigNode::parse(text, "r.yaml")); });
  EXPECT_EQ(e.key_path(), "initial_state.inputs.delta");
  EXPECT_EQ(e.line(), 10);
}

TEST(ScenarioFile, PitchAtTheEulerSingularityIsRejected) {
  std::string text = explicit_scenario();
  text.replace(text.find("euler: [0.1, -0.2, 0.3]"), 23, "euler: [0.1, 1.5708, 0.3]");
  const ConfigError e = expect_config_error([&] { read_scenario(ConfigNode::parse(text, "p.yaml")); });
  EXPECT_EQ(e.key_path(), "initial_state.euler[1]");
}

TEST(ScenarioFile, ASteadyGlideThatDoesNotExistIsAnErrorWithTheSolversReason) {
  const GliderModel model(miniglider_params());
  // rp1 = 0 puts the movable mass at the centre: the pitch moment C_M0 has nothing to balance it.
  const ConfigNode n = ConfigNode::parse("steady_glide: {m0: 0.02, rp1: 0.0}\n", "s.yaml");
  const SteadyGlideResult direct = solve_steady_glide(model, 0.02, 0.0);
  ASSERT_FALSE(direct);
  const ConfigError e = expect_config_error([&] { read_initial_state(n, model); });
  EXPECT_EQ(e.key_path(), "steady_glide");
  EXPECT_NE(e.expectation().find(direct.reason), std::string::npos) << e.what();
}

TEST(ScenarioFile, StepsAndDurationsThatOverflowTheirCountsAreRefusedAtTheirKeys) {
  // A period/step ratio >= 2^31 (or infinite, for a subnormal step) once wrapped to an int and
  // froze the state; a duration of 1e19 overflowed lround and ran 0 rows. Both exited 0.
  struct Bad {
    std::string find, replace, key_path, fragment;
  };
  const Bad cases[] = {
      {"step: 0.05", "step: 2.3283064365386963e-11", "integration.step", "expected a step of at least"},
      {"step: 0.05", "step: 1e-320", "integration.step", "expected a step of at least"},
      {"duration: 10", "duration: 1e19", "duration", "expected at most 1e+09 control periods"},
      {"tolerances: {abs: 1.0e-9}", "tolerances: {abs: 1e-300}", "integration.tolerances.abs",
       "expected a number in [1e-14, 1]"},
  };
  for (const Bad& b : cases) {
    std::string text = explicit_scenario();
    text.replace(text.find(b.find), b.find.size(), b.replace);
    const ConfigError e = expect_config_error([&] { read_scenario(ConfigNode::parse(text, "s.yaml")); });
    EXPECT_EQ(e.key_path(), b.key_path) << b.replace << ": " << e.what();
    EXPECT_NE(e.expectation().find(b.fragment), std::string::npos) << e.what();
  }
}

TEST(ScenarioFile, ValidateBoundsTheCountsItConvertsToIntegers) {
  SimulationSettings s;
  s.duration = 1.0;
  s.control_period = 0.1;
  s.dt = 2.3283064365386963e-11;  // 2^32 + 1 steps per period
  EXPECT_THROW(validate(s), std::invalid_argument);
  EXPECT_THROW(substeps_per_control(s), std::invalid_argument);
  s.dt = 1e-320;
  EXPECT_THROW(validate(s), std::invalid_argument);
  s.dt = 0.01;
  s.duration = 1e19;
  EXPECT_THROW(validate(s), std::invalid_argument);
  EXPECT_THROW(control_periods(s), std::invalid_argument);
  s.duration = 600.0;
  EXPECT_NO_THROW(validate(s));
  EXPECT_EQ(substeps_per_control(s), 10);
  EXPECT_EQ(control_periods(s), 6000);
  s.integrator = IntegratorKind::kDopri5;
  s.tolerances.abs = 1e-300;
  EXPECT_THROW(validate(s), std::invalid_argument);
}
