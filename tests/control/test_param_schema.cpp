// SPDX-License-Identifier: BSD-3-Clause
// The controllers' settings are declared once (ParamSchema in control/*.h), and the preset
// reader, validate() and the reference table all follow that declaration.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "glidetrack/control/controller_config.h"
#include "glidetrack/io/param_reader.h"
#include "support/param_schema_checks.h"

using namespace glidetrack;

namespace {

const char* const kHeader = "controllers:\n  r:\n    type: backstepping\n";

std::vector<ControllerSpec> read(const std::string& text) {
  return read_controller_presets(ConfigNode::parse(text, "presets.yaml"), {"r"}, ActuatorLimits::paper());
}

test::ParamFile preset_file(const std::string& type) {
  return {"controllers:\n  r:\n    type: " + type + "\n", 4, "controllers.r.", [](const std::string& t) { read(t); }};
}

BacksteppingConfig with_yaw(YawChannel yaw) {
  BacksteppingConfig c;
  c.yaw = yaw;
  return c;
}

std::string range_of(const std::string& key) {
  for (const ParamRow& r : param_rows<BacksteppingConfig>())
    if (r.key == key) return r.range;
  return "no such key";
}

}  // namespace

TEST(ControllerSchema, EveryMemberOfEveryControllerStructIsDeclared) {
  test::expect_every_member_declared<BacksteppingGains>("BacksteppingGains");
  test::expect_every_member_declared<SideslipYawGains>("SideslipYawGains");
  test::expect_every_member_declared<TurnRateYawGains>("TurnRateYawGains");
  test::expect_every_member_declared<GlidePathGains>("GlidePathGains");
  test::expect_every_member_declared<IntegralGains>("IntegralGains");
  test::expect_every_member_declared<CurrentObserverGains>("CurrentObserverGains");
  test::expect_every_member_declared<ErrorSettings>("ErrorSettings");
  test::expect_every_member_declared<BacksteppingConfig>("BacksteppingConfig");
  test::expect_every_member_declared<PidGains>("PidGains");
  test::expect_every_member_declared<PidConfig>("PidConfig");
  // The struct sizes the schemas rely on: a gain added to a struct changes its count
  static_assert(test::member_count<GlidePathGains>() == 7);
  static_assert(test::member_count<BacksteppingConfig>() == 11);
}

TEST(ControllerSchema, TheDefaultsAreValidAndAreWhatAPresetWithoutOptionalKeysGets) {
  for (YawChannel yaw : {YawChannel::kTurnRate, YawChannel::kSideslip, YawChannel::kFaithful}) {
    // Given the struct's defaults (with each yaw channel), valid by the schema
    const BacksteppingConfig defaults = with_yaw(yaw);
    EXPECT_EQ(check_params(defaults), "");
    // When a preset giving only its required keys, at the defaults, is read
    test::ParamYaml y = test::ParamYaml::of(defaults, true);
    const BacksteppingConfig got = read(kHeader + y.text(4, 4)).front().backstepping;
    // Then every setting, those of the optional keys and blocks included, is the struct's
    const std::vector<ParamRow> want = param_rows(defaults), have = param_rows(got);
    ASSERT_EQ(want.size(), have.size());
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(have[i].value, want[i].value) << want[i].key;
    // And a preset giving every key reads back to the same values
    test::ParamYaml full = test::ParamYaml::of(defaults);
    const std::vector<ParamRow> all = param_rows(read(kHeader + full.text(4, 4)).front().backstepping);
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(all[i].value, want[i].value) << want[i].key;
  }
  EXPECT_EQ(check_params(PidConfig{}), "");
}

TEST(ControllerSchema, EachRangeEndIsRefusedOrAcceptedExactlyByTheReaderAndByValidate) {
  // Every block of the backstepping preset is read with one of the yaw channels
  int tried = 0;
  for (YawChannel yaw : {YawChannel::kTurnRate, YawChannel::kSideslip, YawChannel::kFaithful})
    tried += test::expect_exact_range_ends(with_yaw(yaw), preset_file("backstepping"));
  tried += test::expect_exact_range_ends(PidConfig{}, preset_file("pid"));
  EXPECT_GT(tried, 200);
}

TEST(ControllerSchema, OneRangePerGainWhereTheReaderAndValidateOnceDiffered) {
  // The reader allowed tail_budget in [1e-6, 1], max_ratio <= 0.99, fold_margin <= 10,
  // depth_return in [1e-3, 1e6], min_depth in [-1e4, 1e4] and c <= pi/2 - 1e-9; validate() said
  // (0, 1], (0, 1), >= 0, > 0, finite and [0, pi/2). Each now has the one physical range:
  EXPECT_EQ(range_of("turn_rate.tail_budget"), "(0, 1]");  // a share of the tail range
  EXPECT_EQ(range_of("glide_path.max_ratio"), "(0, 1)");   // the wanted horizontal speed stays > 0
  EXPECT_EQ(range_of("glide_path.fold_margin"), ">= 0");   // capped at the steepest glide anyway
  EXPECT_EQ(range_of("glide_path.depth_return"), "> 0");   // a time constant
  EXPECT_EQ(range_of("glide_path.min_depth"), ">= 0");     // a clearance below the surface z = 0
  EXPECT_EQ(range_of("c"), "[0, pi/2)");
  // And validate() refuses a value outside it by its key, as the reader does
  BacksteppingConfig c;
  c.turn_rate.tail_budget = 1.5;
  try {
    validate(c);
    ADD_FAILURE() << "validate accepted tail_budget = 1.5";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "backstepping preset: turn_rate.tail_budget: expected a number in (0, 1], got 1.5");
  }
  PidConfig p;
  p.pitch.kd = -2.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
}

TEST(ControllerSchema, AValueOutOfRangeIsNamedWithItsKeyAndLine) {
  // Given a preset whose tail budget is above 1, on line 11
  const std::string text = std::string(kHeader) +
                           "    law: full\n    yaw: turn_rate\n    c: 0.35\n"
                           "    gains: {k_z: 1, k_psi: 1, k_xi: 1, k1: 10, k2: 1, k3: 2}\n"
                           "    turn_rate:\n      k_psi: 0.12\n      heading_distance: 0.25\n"
                           "      tail_budget: 1.2\n      v_min: 0.002\n      lookahead: 1.5\n      tail_filter: 2\n";
  try {
    read(text);
    ADD_FAILURE() << "read a tail budget of 1.2";
  } catch (const ConfigError& e) {
    // Then the reader names the file, the line, the key path and the range
    EXPECT_STREQ(e.what(),
                 "presets.yaml:11: controllers.r.turn_rate.tail_budget: expected a number in (0, 1], got '1.2'");
  }
}

TEST(ControllerSchema, EveryShippedPresetReadsAndIsValid) {
  const std::filesystem::path dir = std::filesystem::path(GLIDETRACK_SOURCE_DIR) / "config/controllers";
  int presets = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    SCOPED_TRACE(entry.path().string());
    const ConfigNode root = ConfigNode::load_file(entry.path().string());
    const std::vector<ControllerSpec> specs =
        read_controller_presets(root, root.at("controllers").keys(), ActuatorLimits::paper());
    for (const ControllerSpec& s : specs) {
      if (s.type == ControllerSpec::Type::kBackstepping) {
        EXPECT_NO_THROW(validate(s.backstepping)) << s.name;
      } else {
        EXPECT_NO_THROW(validate(s.pid)) << s.name;
      }
      ++presets;
    }
  }
  EXPECT_GT(presets, 20);
}
