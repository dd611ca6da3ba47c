// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>

#include "glidetrack/optimization/pso.h"

using namespace glidetrack;

namespace {

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double e : v) x[i++] = e;
  return x;
}

double shifted_sphere(const Eigen::VectorXd& x) {
  const Eigen::VectorXd c = vec({0.3, -1.2, 2.5, 0.01}).head(x.size());
  return (x - c).squaredNorm();
}

double rosenbrock(const Eigen::VectorXd& x) {
  return 100.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2);
}

}  // namespace

TEST(Pso, FindsTheMinimumOfAShiftedSphere) {
  PsoSettings s;
  s.particles = 30;
  s.max_iterations = 150;
  s.stagnation_iterations = 0;
  const PsoResult r = minimize_pso(shifted_sphere, vec({-5, -5, -5, -5}), vec({5, 5, 5, 5}), {}, s);
  EXPECT_LT(r.best_cost, 1e-8);
  EXPECT_EQ(r.evaluations, 30L * 151L);
  EXPECT_EQ(r.stop_reason, "iteration budget");
  // The best cost never increases from one iteration to the next
  for (std::size_t i = 1; i < r.history.size(); ++i) EXPECT_LE(r.history[i].best_cost, r.history[i - 1].best_cost);
}

TEST(Pso, FindsTheRosenbrockValley) {
  PsoSettings s;
  s.particles = 40;
  s.max_iterations = 200;
  s.stagnation_iterations = 0;
  const PsoResult r = minimize_pso(rosenbrock, vec({-2, -1}), vec({2, 3}), {}, s);
  EXPECT_NEAR(r.best[0], 1.0, 1e-2);
  EXPECT_NEAR(r.best[1], 1.0, 2e-2);
}

TEST(Pso, TheResultDependsOnTheSeedOnlyNotOnTheThreadCount) {
  // Given the same problem and seed on 1, 2 and 5 threads
  PsoSettings s;
  s.particles = 25;
  s.max_iterations = 40;
  s.seed = 42;
  std::vector<PsoResult> runs;
  for (int threads : {1, 2, 5}) {
    s.threads = threads;
    runs.push_back(minimize_pso(rosenbrock, vec({-2, -1}), vec({2, 3}), {}, s));
  }
  // Then the best point and every history entry agree bit for bit
  for (const PsoResult& r : runs) {
    EXPECT_EQ(r.best, runs[0].best);
    ASSERT_EQ(r.history.size(), runs[0].history.size());
    for (std::size_t i = 0; i < r.history.size(); ++i) {
      EXPECT_EQ(r.history[i].best_cost, runs[0].history[i].best_cost);
      EXPECT_EQ(r.history[i].median_cost, runs[0].history[i].median_cost);
    }
  }
  // and another seed gives another swarm
  s.seed = 43;
  const PsoResult other = minimize_pso(rosenbrock, vec({-2, -1}), vec({2, 3}), {}, s);
  EXPECT_NE(other.history[0].median_cost, runs[0].history[0].median_cost);
}

TEST(Pso, TheStartParticleIsEvaluatedFirst) {
  // Given a start position at the minimum
  PsoSettings s;
  s.particles = 10;
  s.max_iterations = 5;
  const Eigen::VectorXd c = vec({0.3, -1.2});
  const PsoResult r = minimize_pso(shifted_sphere, vec({-5, -5}), vec({5, 5}), {c}, s);
  // Then the initial swarm already holds it, and it stays the best
  EXPECT_EQ(r.history[0].best_cost, 0.0);
  EXPECT_EQ(r.best, c);
}

TEST(Pso, ParticlesNeverLeaveTheBox) {
  // Given a minimum outside the box
  std::atomic<int> outside{0};
  const Eigen::VectorXd lo = vec({0, 0}), hi = vec({1, 1});
  const PsoCost cost = [&](const Eigen::VectorXd& x) {
    if ((x.array() < lo.array()).any() || (x.array() > hi.array()).any()) ++outside;
    return (x - vec({3, -2})).squaredNorm();
  };
  PsoSettings s;
  s.particles = 20;
  s.max_iterations = 60;
  s.stagnation_iterations = 0;
  const PsoResult r = minimize_pso(cost, lo, hi, {}, s);
  // Then no evaluation falls outside, and the best point is the nearest corner
  EXPECT_EQ(outside.load(), 0);
  EXPECT_NEAR(r.best[0], 1.0, 1e-9);
  EXPECT_NEAR(r.best[1], 0.0, 1e-9);
}

TEST(Pso, AFlatCostStopsOnStagnation) {
  PsoSettings s;
  s.particles = 8;
  s.max_iterations = 100;
  s.stagnation_iterations = 10;
  const PsoResult r = minimize_pso([](const Eigen::VectorXd&) { return 1.0; }, vec({0}), vec({1}), {}, s);
  EXPECT_EQ(r.stop_reason, "stagnation");
  EXPECT_EQ(r.history.back().iteration, 10);
}

TEST(Pso, NonFiniteCostsCountAsInfinite) {
  // Given a cost that is NaN on half of the box
  const PsoCost cost = [](const Eigen::VectorXd& x) {
    return x[0] < 0.0 ? std::numeric_limits<double>::quiet_NaN() : std::pow(x[0] - 0.5, 2);
  };
  PsoSettings s;
  s.particles = 20;
  s.max_iterations = 50;
  const PsoResult r = minimize_pso(cost, vec({-1}), vec({1}), {}, s);
  EXPECT_NEAR(r.best[0], 0.5, 1e-4);
  for (const PsoIteration& h : r.history) EXPECT_FALSE(std::isnan(h.median_cost));
}

TEST(Pso, BadBoundsAndStartsAreRefused) {
  PsoSettings s;
  EXPECT_THROW(minimize_pso(shifted_sphere, vec({1, 0}), vec({1, 1}), {}, s), std::invalid_argument);
  EXPECT_THROW(minimize_pso(shifted_sphere, vec({0, 0}), vec({1, 1}), {vec({2, 0})}, s), std::invalid_argument);
  s.particles = 1;
  EXPECT_THROW(minimize_pso(shifted_sphere, vec({0, 0}), vec({1, 1}), {}, s), std::invalid_argument);
}

TEST(Pso, DefaultCoefficientsAreTheConstrictionValues) {
  // Clerc & Kennedy (2002) as quoted by Poli et al. (2007): chi = 2 / |2 - phi - sqrt(phi^2 - 4 phi)|, phi = 4.1
  const double phi = 4.1;
  const double chi = 2.0 / std::abs(2.0 - phi - std::sqrt(phi * phi - 4.0 * phi));
  const PsoSettings s;
  EXPECT_NEAR(s.inertia, chi, 1e-5);
  EXPECT_NEAR(s.cognitive, chi * 2.05, 1e-5);
  EXPECT_NEAR(s.social, chi * 2.05, 1e-5);
  EXPECT_EQ(s.particles, 100);
}
