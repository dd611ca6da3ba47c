// SPDX-License-Identifier: BSD-3-Clause
// The case generator (simulation/benchmark_case.h) is deterministic per case, covers every
// family in every heading and sense of turn, keeps its draws in their ranges, and the splits
// share no case.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "benchmark_files.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/simulation/benchmark_case.h"
#include "glidetrack/simulation/benchmark_spec.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;
using glidetrack::test::spec_with;

namespace {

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
      quadrants.insert(static_cast<int>(std::floor((std::atan2(r.P_dot[1], r.P_dot[0]) + kPi) / (kPi / 2))));
      (r.P_dot[2] > 0 ? descents : climbs) += 1;
    }
    if (c.family == ReferenceFamily::kHelix) {
      // Sense of turn: the sign of the vertical component of P_dot x P_ddot (NED: > 0 turns right).
      const double turn = r.P_dot[0] * r.P_ddot[1] - r.P_dot[1] * r.P_ddot[0];
      (turn > 0 ? right : left) += 1;
    }
    // The reference pitch stays inside the Euler-angle domain and the run length is the family's.
    for (double t = 0.0; t <= c.run.sim.duration; t += 10.0)
      ASSERT_LT(std::abs(c.reference->sample(t).P[3]), kPi / 2) << c.id;
    const double expected_T = spec.families[static_cast<std::size_t>(c.family)].duration;
    EXPECT_EQ(c.run.sim.duration, expected_T);
  }
  // Weights 1, 1, 0.5, 1, 1, 0.25, 0.25 of 5: every family within half of its expected count
  // (the ocean gliders' dive is not in the Miniglider's file).
  const double weights[kReferenceFamilies] = {1, 1, 0.5, 1, 1, 0.25, 0.25, 0};
  for (int f = 0; f < kReferenceFamilies; ++f) {
    const double expected = n * weights[f] / 5.0;
    if (expected == 0.0) {
      EXPECT_EQ(count[static_cast<ReferenceFamily>(f)], 0) << to_string(static_cast<ReferenceFamily>(f));
      continue;
    }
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

TEST(Benchmark, SeawingsCasesAreAtItsScale) {
  // Given Seawing's benchmark: the Miniglider's shapes 20 times larger at 8 times the speed, and
  // dives of 50-200 m
  const BenchmarkSpec spec =
      read_benchmark(ConfigNode::load_file(std::string(GLIDETRACK_SOURCE_DIR) + "/config/benchmarks/seawing.yaml"));
  EXPECT_EQ(spec.vehicle.name, "Seawing");
  int dives = 0;
  for (long k = 0; k < 200; ++k) {
    const BenchmarkCase c = generate_case(spec, Split::kTrain, k);
    // then every case starts at least 14 m deep (the 20 m top, less the start offset), moves at
    // the glider's speed, never descends or climbs more steeply than 45 deg, and has a current of
    // at most half its slowest speed
    const ReferenceSample r0 = c.reference->sample(0.0);
    EXPECT_GT(c.run.x0[kZ], 13.9) << c.id;
    EXPECT_LE(c.current_speed, 0.2);
    double z_min = 1e9, z_max = -1e9;
    for (double t = 0.0; t <= c.run.sim.duration; t += 5.0) {
      const ReferenceSample r = c.reference->sample(t);
      z_min = std::min(z_min, r.P[2]);
      z_max = std::max(z_max, r.P[2]);
      const double u = r.P_dot.head<2>().norm(), V = r.P_dot.head<3>().norm();
      if (c.family == ReferenceFamily::kStraight || c.family == ReferenceFamily::kHelix) {
        EXPECT_LT(std::atan2(std::abs(r.P_dot[2]), u), 45.0 * kRadPerDeg + 1e-9) << c.id;
      }
      EXPECT_LT(V, 0.6) << c.id << " " << c.description;
    }
    EXPECT_GE(z_min, 20.0 - 1e-6) << c.id;
    if (c.family == ReferenceFamily::kDive) {
      ++dives;
      // and a dive goes down by 50-200 m and back, less the few metres its rounded turns cut off
      EXPECT_GE(z_max - z_min, 0.95 * 50.0) << c.description;
      EXPECT_LE(z_max - z_min, 200.0 + 1e-6) << c.description;
      EXPECT_GT(r0.P_dot[2], 0.0) << c.description;
    }
    EXPECT_NE(c.family, ReferenceFamily::kFigureEight);
    // and the plant is perturbed in its rigid-body fields, not the lumped ones it does not have
    for (const auto& [name, f] : c.perturbation.scale) {
      EXPECT_NE(name, "m1");
      EXPECT_NE(name, "m_w");
    }
    EXPECT_EQ(c.perturbation.scale.size(), 15u + 8u + 3u + 1u);
  }
  EXPECT_GT(dives, 40);
}
