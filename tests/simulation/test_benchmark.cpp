// SPDX-License-Identifier: BSD-3-Clause
// The tracking benchmark (simulation/benchmark.h): the case generator is deterministic per
// case and covers every family in every heading and sense of turn, the splits share no case,
// the feasibility labels agree with the steady-glide check, results do not depend on the
// thread count, shards merge back to the whole, and bad benchmark files name file, key and line.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "glidetrack/io/config_reader.h"
#include "glidetrack/model/steady_glide.h"
#include "glidetrack/simulation/benchmark.h"

using namespace glidetrack;

namespace {

std::string source_path(const std::string& rel) { return std::string(GLIDETRACK_SOURCE_DIR) + "/" + rel; }

// The shipped benchmark file, with its relative paths made absolute and `edit` applied.
std::string benchmark_text(const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  std::string text =
      read_input_file(source_path("config/benchmarks/tracking.yaml"), kMaxConfigFileBytes, "a benchmark file");
  text = std::regex_replace(text, std::regex("\\.\\./"), source_path("config/"));
  for (const auto& [from, to] : edits) text = std::regex_replace(text, std::regex(from), to);
  return text;
}

BenchmarkSpec spec_with(const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  return read_benchmark(ConfigNode::parse(benchmark_text(edits), "tracking.yaml"));
}

// A fingerprint of a case's reference, plant and start, for comparing cases.
std::string fingerprint(const BenchmarkCase& c) {
  std::string s = c.description;
  for (double t : {0.0, 37.0, 211.0}) {
    const ReferenceSample r = c.reference->sample(t);
    for (int i = 0; i < 4; ++i) s += "," + std::to_string(r.P[i]) + "," + std::to_string(r.P_dot[i]);
  }
  for (int i = 0; i < 12; ++i) s += "," + std::to_string(c.run.x0[i]);
  for (const auto& [name, f] : c.perturbation.scale) s += "," + name + std::to_string(f);
  s += "," + std::to_string(c.run.sim.current_I[0]) + "," + std::to_string(c.run.sim.current_I[1]);
  return s;
}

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

TEST(Benchmark, CaseKIsTheSameWhateverTheSplitSizeAndTheCasesAroundIt) {
  const BenchmarkSpec spec = spec_with();
  const BenchmarkSpec bigger = spec_with({{"cases: 500", "cases: 100000"}});
  for (long k : {0L, 1L, 17L, 399L}) {
    const BenchmarkCase a = generate_case(spec, Split::kTest, k);
    const BenchmarkCase b = generate_case(bigger, Split::kTest, k);
    generate_case(spec, Split::kTest, k + 1);  // drawing other cases first changes nothing
    const BenchmarkCase c = generate_case(spec, Split::kTest, k);
    EXPECT_EQ(fingerprint(a), fingerprint(b)) << k;
    EXPECT_EQ(fingerprint(a), fingerprint(c)) << k;
    EXPECT_EQ(a.id, "test-" + std::string(6 - std::to_string(k).size(), '0') + std::to_string(k));
  }
}

TEST(Benchmark, EveryFamilyAppearsInProportionToItsWeightInEveryHeadingAndSenseOfTurn) {
  const BenchmarkSpec spec = spec_with();
  std::map<ReferenceFamily, int> count;
  std::set<int> quadrants;
  int left = 0, right = 0, climbs = 0, descents = 0;
  const int n = 700;
  for (long k = 0; k < n; ++k) {
    const BenchmarkCase c = generate_case(spec, Split::kTrain, k);
    ++count[c.family];
    const ReferenceSample r = c.reference->sample(0.0);
    if (c.family == ReferenceFamily::kStraight) {
      quadrants.insert(static_cast<int>(std::floor((std::atan2(r.P_dot[1], r.P_dot[0]) + M_PI) / (M_PI / 2))));
      (r.P_dot[2] > 0 ? descents : climbs) += 1;
    }
    if (c.family == ReferenceFamily::kHelix) {
      // Sense of turn: the sign of the vertical component of P_dot x P_ddot (NED: > 0 turns right).
      const double turn = r.P_dot[0] * r.P_ddot[1] - r.P_dot[1] * r.P_ddot[0];
      (turn > 0 ? right : left) += 1;
    }
    // The reference pitch stays inside the Euler-angle domain and the run length is the family's.
    for (double t = 0.0; t <= c.run.sim.duration; t += 10.0)
      ASSERT_LT(std::abs(c.reference->sample(t).P[3]), M_PI / 2) << c.id;
    const double expected_T = spec.families[static_cast<std::size_t>(c.family)].duration;
    EXPECT_EQ(c.run.sim.duration, expected_T);
  }
  // Weights 1, 1, 0.5, 1, 1, 0.25, 0.25 of 5: every family within half of its expected count.
  const double weights[kReferenceFamilies] = {1, 1, 0.5, 1, 1, 0.25, 0.25};
  for (int f = 0; f < kReferenceFamilies; ++f) {
    const double expected = n * weights[f] / 5.0;
    EXPECT_GT(count[static_cast<ReferenceFamily>(f)], 0.5 * expected) << to_string(static_cast<ReferenceFamily>(f));
    EXPECT_LT(count[static_cast<ReferenceFamily>(f)], 1.5 * expected) << to_string(static_cast<ReferenceFamily>(f));
  }
  EXPECT_EQ(quadrants.size(), 4u);
  EXPECT_GT(left, 10);
  EXPECT_GT(right, 10);
  EXPECT_GT(climbs, 10);
  EXPECT_GT(descents, 10);
}

TEST(Benchmark, AFamilyOfWeightZeroIsNeverDrawn) {
  const BenchmarkSpec spec = spec_with({{"helix: \\{weight: 1\\}", "helix: {weight: 0}"}});
  for (long k = 0; k < 300; ++k) EXPECT_NE(generate_case(spec, Split::kTest, k).family, ReferenceFamily::kHelix);
}

TEST(Benchmark, PlantFactorsStayInTheirRangesAndStartsWithinTheDrawnOffsets) {
  const BenchmarkSpec spec = spec_with();
  int with_current = 0;
  for (long k = 0; k < 200; ++k) {
    const BenchmarkCase c = generate_case(spec, Split::kTrain, k);
    EXPECT_EQ(c.perturbation.scale.size(), 24u);  // every parameter of Table 1 that is drawn
    for (const auto& [name, f] : c.perturbation.scale) {
      const double r = name.rfind("C_", 0) == 0 || name.rfind("K_q", 0) == 0 ? 0.2
                       : name == "m_w" || name == "r_w3"                  ? 0.1
                                                                          : 0.05;
      EXPECT_LE(std::abs(f - 1.0), r) << name;
    }
    const ReferenceSample r0 = c.reference->sample(0.0);
    EXPECT_NEAR(std::hypot(c.run.x0[kX] - r0.P[0], c.run.x0[kY] - r0.P[1]), c.offset, 1e-9);
    EXPECT_LE(c.offset, 1.0);
    EXPECT_LE(std::abs(c.run.x0[kZ] - r0.P[2]), 0.3 + 1e-12);
    EXPECT_LE(std::abs(c.heading_error), 1.0);
    EXPECT_EQ(c.run.x0[kTheta], 0.0);
    EXPECT_LE(c.run.sim.current_I.norm(), 0.01 + 1e-15);
    EXPECT_EQ(c.run.sim.current_I[2], 0.0);
    with_current += c.run.sim.current_I.norm() > 0.0 ? 1 : 0;
  }
  EXPECT_GT(with_current, 60);  // half of the cases, drawn
  EXPECT_LT(with_current, 140);
}

TEST(Benchmark, TrainAndTestShareNoCase) {
  const BenchmarkSpec spec = spec_with();
  std::set<std::string> train;
  for (long k = 0; k < spec.train.cases; ++k) train.insert(fingerprint(generate_case(spec, Split::kTrain, k)));
  EXPECT_EQ(train.size(), static_cast<std::size_t>(spec.train.cases));
  for (long k = 0; k < spec.test.cases; ++k)
    EXPECT_EQ(train.count(fingerprint(generate_case(spec, Split::kTest, k))), 0u) << k;
}

TEST(Benchmark, StraightGlidesYoyosAndHelicesOfTheModelHoldTheirSteadyGlideAndTankShapesCannot) {
  // With the plant equal to the model, the straight glides, yo-yos and helices ask for steady
  // glides the model has, at the pitch it holds there; only a steep fast glide may need more
  // r_p1 or m0 than the limits give. The tank-scale shapes glide flatter than the model can.
  const BenchmarkSpec spec =
      spec_with({{"hydrodynamics: 0\\.2", "hydrodynamics: 0"}, {"masses: 0\\.05", "masses: 0"},
                 {"inertias: 0\\.05", "inertias: 0"}, {"m_w: 0\\.1", "m_w: 0"}, {"r_w3: 0\\.1", "r_w3: 0"},
                 {"figure_eight: \\{weight: 0\\.25", "figure_eight: {weight: 1"},
                 {"ellipse: \\{weight: 0\\.25", "ellipse: {weight: 1"}});
  int checked[kReferenceFamilies] = {}, feasible[kReferenceFamilies] = {};
  for (long k = 0; k < 120; ++k) {
    const BenchmarkCase c = generate_case(spec, Split::kTest, k);
    const FeasibilityLabel label = label_case(spec, c);
    const int f = static_cast<int>(c.family);
    ++checked[f];
    feasible[f] += label.feasible ? 1 : 0;
    // The label is the steady-glide check's verdict on the share of the run it flags.
    FeasibilitySettings fs = spec.feasibility;
    fs.t_end = c.run.sim.duration;
    const FeasibilityReport rep = check_feasibility(GliderModel(c.plant), spec.sim.limits, *c.reference, fs);
    EXPECT_NEAR(label.flagged_share, rep.flagged_time / (static_cast<double>(rep.samples.size()) * fs.dt), 1e-12);
    EXPECT_EQ(label.feasible, label.flagged_share <= spec.max_flagged_share);
    switch (c.family) {
      case ReferenceFamily::kStraight:
      case ReferenceFamily::kHelix:
        EXPECT_EQ(rep.time_with(FeasibilityIssue::kNoSteadyGlide), 0.0) << c.id << " " << c.description;
        EXPECT_EQ(rep.time_with(FeasibilityIssue::kPitchMismatch), 0.0) << c.id << " " << c.description;
        break;
      case ReferenceFamily::kYoyo:  // level only at the turns, a few seconds each
        EXPECT_LT(rep.time_with(FeasibilityIssue::kNoSteadyGlide), 0.08 * c.run.sim.duration) << c.id;
        break;
      case ReferenceFamily::kFigureEight:
      case ReferenceFamily::kEllipse:
        EXPECT_FALSE(label.feasible) << c.id << " " << c.description;
        EXPECT_GT(rep.time_with(FeasibilityIssue::kNoSteadyGlide), 0.2 * c.run.sim.duration) << c.id;
        break;
      default:
        break;
    }
  }
  for (int f : {0, 1, 3}) {
    EXPECT_GT(checked[f], 5) << f;
    EXPECT_GE(feasible[f], 0.8 * checked[f]) << f;
  }
  for (int f : {5, 6}) EXPECT_GT(checked[f], 5) << f;
}

TEST(Benchmark, ResultsDoNotDependOnTheThreadCountAndShardsMergeToTheWhole) {
  const BenchmarkSpec spec = spec_with({{"duration: 600\\.0", "duration: 60.0"}, {"duration: 420\\.0", "duration: 40.0"},
                                        {"cases: 500", "cases: 7"}});
  const std::vector<long> all = shard_cases(7, Shard{});
  const std::string serial = json_text(shard_json(spec, "x", Split::kTest, Shard{}, run_benchmark(spec, Split::kTest, all, 1)));
  const std::string parallel = json_text(shard_json(spec, "x", Split::kTest, Shard{}, run_benchmark(spec, Split::kTest, all, 3)));
  EXPECT_EQ(serial, parallel);

  std::vector<ShardFile> shards;
  for (long i : {2L, 1L, 3L}) {
    const Shard sh{i, 3};
    const Json doc = shard_json(spec, "x", Split::kTest, sh, run_benchmark(spec, Split::kTest, shard_cases(7, sh), 2));
    const std::string path = ::testing::TempDir() + "benchmark_shard_" + std::to_string(i) + ".json";
    write_json_file(path, doc);
    shards.push_back(read_shard_json(path));
  }
  const std::vector<CaseResult> merged = merge_shards(shards);
  EXPECT_EQ(json_text(shard_json(spec, "x", Split::kTest, Shard{}, merged)), serial);
  EXPECT_EQ(benchmark_summary(spec, Split::kTest, merged),
            benchmark_summary(spec, Split::kTest, run_benchmark(spec, Split::kTest, all, 2)));

  // A missing or repeated shard is refused, naming the shard file.
  std::vector<ShardFile> missing(shards.begin(), shards.begin() + 2);
  EXPECT_THROW(merge_shards(missing), ConfigError);
  std::vector<ShardFile> twice = shards;
  twice[2] = twice[0];
  EXPECT_THROW(merge_shards(twice), ConfigError);
  // So is a shard whose cases were drawn from another seed.
  EXPECT_EQ(shards[1].seed, 2002u);
  std::vector<ShardFile> reseeded = shards;
  reseeded[1].seed = 7;
  try {
    merge_shards(reseeded);
    ADD_FAILURE() << "a shard of another seed was merged";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("seed"), std::string::npos) << e.what();
  }
}

TEST(Benchmark, RatiosCompareWithTheBestOtherAndAFailedRunLoses) {
  CaseResult r;
  for (double e : {1.0, 2.0, 4.0}) {
    ControllerOutcome o;
    o.e_rho = e;
    o.completed = true;
    r.outcomes.push_back(o);
  }
  std::vector<double> q = ratios_to_best_other(r);
  EXPECT_DOUBLE_EQ(q[0], 0.5);
  EXPECT_DOUBLE_EQ(q[1], 2.0);
  EXPECT_DOUBLE_EQ(q[2], 4.0);
  q = ratios_to_best_other(r, {1, 2});  // against the better of controllers 1 and 2
  EXPECT_DOUBLE_EQ(q[0], 0.5);
  EXPECT_DOUBLE_EQ(q[1], 0.5);
  r.outcomes[0].completed = false;
  q = ratios_to_best_other(r);
  EXPECT_TRUE(std::isinf(q[0]));
  EXPECT_DOUBLE_EQ(q[1], 0.5);
}

TEST(Benchmark, ShardsAreDisjointAndCoverEveryCase) {
  std::vector<int> hits(100, 0);
  for (long i = 1; i <= 7; ++i)
    for (long k : shard_cases(100, Shard{i, 7})) ++hits[static_cast<std::size_t>(k)];
  for (int h : hits) EXPECT_EQ(h, 1);
  EXPECT_EQ(parse_shard("2/5").number, 2);
  EXPECT_EQ(parse_shard("2/5").count, 5);
  for (const char* bad : {"0/3", "4/3", "1/0", "a/3", "3", "-1/3", "1/3/4", ""})
    EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
}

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
