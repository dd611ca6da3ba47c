// SPDX-License-Identifier: BSD-3-Clause
// The benchmark file (simulation/benchmark_spec.h): a bad value names file, key and line.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "benchmark_files.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/simulation/benchmark_spec.h"

using namespace glidetrack;
using glidetrack::test::spec_with;

namespace {

// ConfigError message of reading the benchmark text with edits applied ("" if it reads).
std::string error_of(const std::vector<std::pair<std::string, std::string>>& edits) {
  try {
    spec_with(edits);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Benchmark, BadBenchmarkFilesNameTheKeyAndLine) {
  struct Bad {
    std::vector<std::pair<std::string, std::string>> edits;
    std::string expected;  // in the message: key path and what was expected
  };
  const std::vector<Bad> cases = {
      {{{"seed: 2002", "seed: 1001"}}, "splits.test.seed: expected a seed other than the train split's"},
      {{{"cases: 250", "cases: 0"}}, "splits.train.cases: expected"},
      {{{"helix: \\{weight: 1\\}", "spiral: {weight: 1}"}}, "families"},
      {{{"yoyo: \\{weight: 1\\}", "yoyo: {weight: -1}"}}, "families.yoyo.weight"},
      {{{"figure_eight: \\{weight: 0\\.25, duration: 420\\.0\\}", "figure_eight: {weight: 0.25, duration: 420.05}"}},
       "families.figure_eight.duration: expected a valid run length"},
      {{{"controllers: \\[proposed, baseline, pid, recommended\\]", "controllers: [proposed, bogus]"}}, "controllers[1]"},
      {{{"baselines: \\[baseline, pid\\]", "baselines: [baseline, recommended_x]"}}, "baselines[1]"},
      {{{"hydrodynamics: 0\\.2", "hydrodynamics: 1.5"}}, "perturbation.hydrodynamics"},
      {{{"probability: 0\\.5", "probability: 2"}}, "current.probability"},
      {{{"max_flagged_share: 0\\.1", "max_flagged_share: x"}}, "feasibility.max_flagged_share"},
      {{{"worst_cases: 2", "worst_cases: 2\n  colour: red"}}, "report.colour"},
      {{{"control_period: 0\\.1", "control_period: 0.015"}}, "simulation"},
  };
  for (const Bad& b : cases) {
    const std::string msg = error_of(b.edits);
    EXPECT_NE(msg.find("tracking.yaml:"), std::string::npos) << msg;
    EXPECT_NE(msg.find(b.expected), std::string::npos) << "expected '" << b.expected << "' in: " << msg;
  }
}

TEST(Benchmark, ASplitTakesAnySeedButTheOtherSplits) {
  // Given the shipped benchmark (train seed 1001, test seed 2002),
  BenchmarkSpec spec = spec_with();
  // when the test split is given the train split's seed, then it is refused, and nothing changes;
  try {
    set_split_seed(spec, Split::kTest, 1001);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "expected a seed other than the train split's (1001), so that the splits share no case");
  }
  EXPECT_EQ(spec.test.seed, 2002u);
  // and any other seed is the split's own, the other split left as it was.
  set_split_seed(spec, Split::kTrain, 7);
  EXPECT_EQ(split_settings(spec, Split::kTrain).seed, 7u);
  EXPECT_EQ(split_settings(spec, Split::kTest).seed, 2002u);
  split_settings(spec, Split::kTest).cases = 3;
  EXPECT_EQ(spec.test.cases, 3);
}
