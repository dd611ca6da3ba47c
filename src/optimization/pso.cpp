// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/optimization/pso.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "glidetrack/util/parallel.h"
#include "glidetrack/util/random.h"

namespace glidetrack {

void validate(const PsoSettings& s) {
  if (s.particles < 2 || s.particles > kMaxParticles) throw std::invalid_argument("pso: particles must be in 2..10000");
  if (s.max_iterations < 0 || s.max_iterations > kMaxPsoIterations)
    throw std::invalid_argument("pso: max_iterations must be in 0..1000000");
  if (s.stagnation_iterations < 0) throw std::invalid_argument("pso: stagnation_iterations must be >= 0");
  if (!(std::isfinite(s.stagnation_tolerance) && s.stagnation_tolerance >= 0.0))
    throw std::invalid_argument("pso: stagnation_tolerance must be >= 0");
  for (double v : {s.inertia, s.cognitive, s.social})
    if (!(std::isfinite(v) && v >= 0.0)) throw std::invalid_argument("pso: inertia, cognitive, social must be >= 0");
  if (s.threads < 0 || s.threads > kMaxThreads) throw std::invalid_argument("pso: threads must be in 0..1024");
}

namespace {

// Evaluates cost at every row of `x` into `f`, on up to `threads` threads. Which thread
// evaluates a particle does not matter: f[i] depends on x[i] only.
void evaluate_all(const PsoCost& cost, const std::vector<Eigen::VectorXd>& x, std::vector<double>& f, int threads) {
  parallel_for(x.size(), threads, [&](std::size_t i) {
    const double c = cost(x[i]);
    f[i] = std::isfinite(c) ? c : std::numeric_limits<double>::infinity();
  });
}

double median(std::vector<double> v) {
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  const double hi = v[m];
  if (v.size() % 2) return hi;
  const double lo = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m));
  return 0.5 * (lo + hi);
}

}  // namespace

PsoResult minimize_pso(const PsoCost& cost, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                       const std::vector<Eigen::VectorXd>& starts, const PsoSettings& settings,
                       const std::function<void(const PsoIteration&)>& progress) {
  validate(settings);
  const Eigen::Index d = lower.size();
  if (d < 1 || upper.size() != d) throw std::invalid_argument("pso: bounds must be non-empty and of equal size");
  for (Eigen::Index j = 0; j < d; ++j)
    if (!(std::isfinite(lower[j]) && std::isfinite(upper[j]) && lower[j] < upper[j]))
      throw std::invalid_argument("pso: every lower bound must be below its upper bound");
  const std::size_t n = static_cast<std::size_t>(settings.particles);
  if (starts.size() > n) throw std::invalid_argument("pso: more start positions than particles");
  for (const Eigen::VectorXd& s : starts)
    if (s.size() != d || (s.array() < lower.array()).any() || (s.array() > upper.array()).any())
      throw std::invalid_argument("pso: every start position must lie inside the bounds");

  const int threads = resolve_thread_count(settings.threads);
  const Eigen::VectorXd width = upper - lower;
  const auto t0 = std::chrono::steady_clock::now();

  std::vector<Rng> rng;
  rng.reserve(n);
  for (std::size_t i = 0; i < n; ++i) rng.push_back(Rng::stream(settings.seed, i));
  std::vector<Eigen::VectorXd> x(n, Eigen::VectorXd(d)), v(n, Eigen::VectorXd(d)), pbest(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < d; ++j) {
      const double start = i < starts.size() ? starts[i][j] : rng[i].uniform(lower[j], upper[j]);
      x[i][j] = start;
      v[i][j] = 0.5 * (rng[i].uniform(lower[j], upper[j]) - start);
    }
  }
  std::vector<double> f(n), fbest(n);
  evaluate_all(cost, x, f, threads);
  pbest = x;
  fbest = f;
  std::size_t g = static_cast<std::size_t>(std::min_element(fbest.begin(), fbest.end()) - fbest.begin());

  PsoResult result;
  result.evaluations = static_cast<long>(n);
  auto record = [&](int it) {
    PsoIteration h;
    h.iteration = it;
    h.best_cost = fbest[g];
    h.median_cost = median(f);
    h.evaluations = result.evaluations;
    h.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    h.remaining_s = it > 0 ? h.elapsed_s / (it + 1) * (settings.max_iterations - it) : 0.0;
    result.history.push_back(h);
    if (progress) progress(h);
  };
  record(0);
  result.stop_reason = "iteration budget";

  for (int it = 1; it <= settings.max_iterations; ++it) {
    const Eigen::VectorXd gbest = pbest[g];
    for (std::size_t i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < d; ++j) {
        const double r1 = rng[i].uniform(), r2 = rng[i].uniform();
        double vj = settings.inertia * v[i][j] + settings.cognitive * r1 * (pbest[i][j] - x[i][j]) +
                    settings.social * r2 * (gbest[j] - x[i][j]);
        vj = std::clamp(vj, -width[j], width[j]);
        double xj = x[i][j] + vj;
        if (xj < lower[j] || xj > upper[j]) {
          xj = std::clamp(xj, lower[j], upper[j]);
          vj = 0.0;
        }
        x[i][j] = xj;
        v[i][j] = vj;
      }
    }
    evaluate_all(cost, x, f, threads);
    result.evaluations += static_cast<long>(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (f[i] < fbest[i]) {
        fbest[i] = f[i];
        pbest[i] = x[i];
      }
    }
    g = static_cast<std::size_t>(std::min_element(fbest.begin(), fbest.end()) - fbest.begin());
    record(it);
    const int k = settings.stagnation_iterations;
    if (k > 0 && it >= k) {
      const double before = result.history[static_cast<std::size_t>(it - k)].best_cost;
      if (before - fbest[g] <= settings.stagnation_tolerance * std::abs(fbest[g])) {
        result.stop_reason = "stagnation";
        break;
      }
    }
  }
  result.best = pbest[g];
  result.best_cost = fbest[g];
  return result;
}

}  // namespace glidetrack
