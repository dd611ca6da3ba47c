// SPDX-License-Identifier: BSD-3-Clause
// The parameter schema machinery (io/param_schema.h, io/param_reader.h) on a small struct of
// its own: every kind of declaration read, checked, listed and tabulated as declared.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "glidetrack/io/param_reader.h"
#include "support/param_schema_checks.h"

using namespace glidetrack;

namespace {

enum class Mode { kSlow, kFast };

struct Filter {
  double gain = 0.5;
  double lag = 0.0;
};

struct Toy {
  Mode mode = Mode::kSlow;
  double share = 0.25;
  double sigma = 0.01;
  int steps = 3;
  Eigen::Vector3d offset{0.1, 0.2, 0.3};
  Filter filter;
  Filter fast;
  double lo = 1.0, hi = 2.0;
  std::string label = "toy";
};

}  // namespace

namespace glidetrack {

template <>
struct ParamSchema<Filter> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    v.field(number("gain", &Filter::gain, "1/s", positive(), "a gain"));
    v.field(number("lag", &Filter::lag, "s", non_negative(), "a lag").optional());
  }
};

template <>
struct ParamSchema<Toy> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    v.choice(choice("mode", &Toy::mode, {{"slow", Mode::kSlow}, {"fast", Mode::kFast}}, "how fast"));
    v.field(number("share", &Toy::share, "1", in_open_closed(0.0, 1.0), "a share"));
    v.field(number("noise.sigma", "sigma", &Toy::sigma, "m", non_negative(), "a deviation").optional());
    v.field(integer("steps", &Toy::steps, "1", in_closed(1.0, 10.0), "a count"));
    v.field(vector3("offset", &Toy::offset, "m", finite(), "an offset"));
    v.block(block("filter", &Toy::filter, "a filter").optional());
    v.block(block("fast_filter", "fast", &Toy::fast, "the fast mode's filter")
                .when([](const Toy& t) { return t.mode == Mode::kFast; }, "mode: fast"));
    v.field(number("bounds.lo", "lo", &Toy::lo, "m", finite(), "lower bound"));
    v.field(number("bounds.hi", "hi", &Toy::hi, "m", finite(), "upper bound"));
    v.not_a_parameter(not_a_parameter("label", &Toy::label, "set by the program"));
    v.rule(
        "bounds.hi", "hi > lo", [](const Toy& t) { return t.hi > t.lo; },
        [](const Toy& t) { return "expected hi > lo = " + shortest_decimal(t.lo) + " m"; });
  }
};

}  // namespace glidetrack

namespace {

const char* const kToy =
    "mode: slow\n"         // 1
    "share: 0.5\n"         // 2
    "steps: 4\n"           // 3
    "offset: [1, 2, 3]\n"  // 4
    "bounds:\n"            // 5
    "  lo: 0.0\n"          // 6
    "  hi: 3.0\n";         // 7

Toy read(const std::string& text) {
  const ConfigNode root = ConfigNode::parse(text, "toy.yaml");
  Toy t;
  read_params(root, t);
  root.finish();
  return t;
}

ConfigError refusal(const std::string& text) {
  try {
    read(text);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "the reader accepted:\n" << text;
  return ConfigError("", 0, "", "");
}

std::string with(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

}  // namespace

TEST(ParamSchema, AFileIsReadAsDeclaredAndAbsentOptionalKeysKeepTheStructsDefaults) {
  // Given a file with the required keys only
  // When it is read
  const Toy t = read(kToy);
  // Then each value is the file's, and every optional key and block keeps the struct's default
  EXPECT_EQ(t.mode, Mode::kSlow);
  EXPECT_EQ(t.share, 0.5);
  EXPECT_EQ(t.steps, 4);
  EXPECT_EQ(t.offset, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(t.lo, 0.0);
  EXPECT_EQ(t.hi, 3.0);
  EXPECT_EQ(t.sigma, Toy{}.sigma);
  EXPECT_EQ(t.filter.gain, Filter{}.gain);
  EXPECT_EQ(t.fast.gain, Filter{}.gain);
  // And the optional keys are read where given, in a map of keys and in a block
  const Toy u = read(std::string(kToy) + "noise: {sigma: 0.2}\nfilter: {gain: 3}\n");
  EXPECT_EQ(u.sigma, 0.2);
  EXPECT_EQ(u.filter.gain, 3.0);
  EXPECT_EQ(u.filter.lag, 0.0);
}

TEST(ParamSchema, EachEndOfARangeIsRefusedOrAcceptedExactly) {
  // Given share in (0, 1]: 0 refused, the next double above it accepted, 1 accepted, the next above refused
  const std::string ok = with(kToy, "share: 0.5", "share: 5e-324");
  EXPECT_EQ(read(ok).share, std::nextafter(0.0, 1.0));
  EXPECT_EQ(read(with(kToy, "share: 0.5", "share: 1")).share, 1.0);
  for (const char* bad : {"share: 0", "share: 1.0000000000000002", "share: -1"}) {
    const ConfigError e = refusal(with(kToy, "share: 0.5", bad));
    EXPECT_EQ(e.key_path(), "share") << bad;
    EXPECT_EQ(e.line(), 2) << bad;
    EXPECT_EQ(e.expectation().rfind("expected a number in (0, 1], got", 0), 0u) << e.what();
  }
  // And an integer in [1, 10] has both ends in
  EXPECT_EQ(read(with(kToy, "steps: 4", "steps: 1")).steps, 1);
  EXPECT_EQ(read(with(kToy, "steps: 4", "steps: 10")).steps, 10);
  EXPECT_EQ(refusal(with(kToy, "steps: 4", "steps: 11")).expectation(), "expected an integer in [1, 10], got '11'");
  EXPECT_EQ(refusal(with(kToy, "steps: 4", "steps: 0")).line(), 3);
  // And a unit other than 1 is named
  const ConfigError sigma = refusal(std::string(kToy) + "noise: {sigma: -0.1}\n");
  EXPECT_EQ(sigma.key_path(), "noise.sigma");
  EXPECT_EQ(sigma.expectation(), "expected a number >= 0 [m], got '-0.1'");
}

TEST(ParamSchema, MissingUnknownAndMisplacedKeysAreRefusedAtTheirLine) {
  // A required key that is missing is named, at the line of its map
  const ConfigError missing = refusal(with(kToy, "steps: 4\n", ""));
  EXPECT_EQ(missing.key_path(), "steps");
  EXPECT_NE(missing.expectation().find("required key"), std::string::npos) << missing.what();
  // A misspelt key is pointed at
  const ConfigError misspelt = refusal(with(kToy, "steps: 4", "stepz: 4"));
  EXPECT_EQ(misspelt.line(), 3);
  EXPECT_NE(misspelt.expectation().find("misspelt"), std::string::npos) << misspelt.what();
  // An unknown key in a block is refused, listing the block's keys
  const ConfigError unknown = refusal(std::string(kToy) + "filter: {gain: 1, lagg: 2}\n");
  EXPECT_EQ(unknown.key_path(), "filter.lagg");
  EXPECT_NE(unknown.expectation().find("gain, lag"), std::string::npos) << unknown.what();
  // A block read only with another setting is refused elsewhere, and required there
  const ConfigError stray = refusal(std::string(kToy) + "fast_filter: {gain: 1}\n");
  EXPECT_EQ(stray.key_path(), "fast_filter");
  EXPECT_NE(stray.expectation().find("mode: fast"), std::string::npos) << stray.what();
  EXPECT_EQ(refusal(with(kToy, "mode: slow", "mode: fast")).key_path(), "fast_filter");
  EXPECT_EQ(read(with(kToy, "mode: slow", "mode: fast") + "fast_filter: {gain: 7}\n").fast.gain, 7.0);
  // A choice outside its names lists them
  EXPECT_NE(refusal(with(kToy, "mode: slow", "mode: medium")).expectation().find("slow, fast"), std::string::npos);
}

TEST(ParamSchema, ARuleIsReportedAtItsKeyBothInAFileAndInACheck) {
  // Given bounds with hi not above lo
  const std::string text = with(kToy, "  hi: 3.0", "  hi: 0.0");
  // When the file is read, then the rule is reported at hi's line
  const ConfigError e = refusal(text);
  EXPECT_EQ(e.key_path(), "bounds.hi");
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.expectation(), "expected hi > lo = 0 m");
  // And a struct with the same values fails its check with the same key and words
  Toy t;
  t.lo = 0.0;
  t.hi = 0.0;
  const std::optional<ParamProblem> p = first_problem(t);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->key, "bounds.hi");
  EXPECT_EQ(p->expectation, "expected hi > lo = 0 m");
}

TEST(ParamSchema, ACheckNamesTheFirstValueOutOfItsRangeByKeyPath) {
  Toy t;
  EXPECT_EQ(check_params(t), "");
  t.fast.gain = 0.0;  // a block's field, in a block not read with mode: slow: still checked
  EXPECT_EQ(check_params(t), "fast_filter.gain: expected a number > 0 [1/s], got 0");
  t.share = std::nan("");
  EXPECT_EQ(check_params(t), "share: expected a number in (0, 1], got nan");
}

TEST(ParamSchema, NumbersAreListedByKeyPathAndPointIntoTheStruct) {
  Toy t;
  std::vector<std::string> keys;
  for (const NumberRef& n : numbers_of(t)) keys.push_back(n.key);
  // A block the struct does not read is left out, unless asked for
  EXPECT_EQ(keys,
            (std::vector<std::string>{"share", "noise.sigma", "filter.gain", "filter.lag", "bounds.lo", "bounds.hi"}));
  EXPECT_EQ(numbers_of(t, false).size(), 8u);
  *numbers_of(t)[2].value = 9.0;
  EXPECT_EQ(t.filter.gain, 9.0);
}

TEST(ParamSchema, RowsGiveEveryDeclarationWithTheStructsDefaults) {
  const std::vector<ParamRow> rows = param_rows<Toy>();
  ASSERT_EQ(rows.size(), 13u);  // 7 fields and choices of Toy's own, 2 blocks of 2 fields each
  EXPECT_EQ(rows[0].key, "mode");
  EXPECT_EQ(rows[0].range, "slow, fast");
  EXPECT_EQ(rows[0].value, "slow");
  EXPECT_EQ(rows[1].range, "(0, 1]");
  EXPECT_EQ(rows[1].value, "0.25");
  EXPECT_EQ(rows[2].key, "noise.sigma");
  EXPECT_EQ(rows[2].attribute, "sigma");
  EXPECT_EQ(rows[2].need, "optional");
  EXPECT_EQ(rows[4].value, "[0.1, 0.2, 0.3]");
  EXPECT_EQ(rows[8].key, "fast_filter");
  EXPECT_EQ(rows[8].need, "with mode: fast");
  EXPECT_EQ(rows[9].attribute, "fast.gain");
  // And the rules are listed with the key each is reported at
  const std::vector<ParamRule> rules = param_rules<Toy>();
  ASSERT_EQ(rules.size(), 1u);
  EXPECT_EQ(rules[0].key, "bounds.hi");
  EXPECT_EQ(rules[0].statement, "hi > lo");
  // And the table has one line per row under its header
  const std::string table = param_table_markdown(rows);
  EXPECT_EQ(static_cast<std::size_t>(std::count(table.begin(), table.end(), '\n')), rows.size() + 2);
  EXPECT_NE(table.find("| `noise.sigma` | `sigma` | m | >= 0 | optional | 0.01 | a deviation |"), std::string::npos)
      << table;
}

TEST(ParamSchema, TheMemberCountOfAnAggregateIsCountedAtCompileTime) {
  static_assert(test::member_count<Filter>() == 2);
  static_assert(test::member_count<Toy>() == 10);
  // The schema of Toy declares each of its members once: as many declarations as members, at
  // distinct offsets
  EXPECT_EQ(declared_member_count<Toy>(), test::member_count<Toy>());
  const auto offsets = test::declared_member_offsets<Toy>();
  for (std::size_t i = 0; i < offsets.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(offsets[i].second, offsets[j].second) << offsets[i].first;
}
