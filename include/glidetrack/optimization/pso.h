// SPDX-License-Identifier: BSD-3-Clause
// Particle swarm optimisation over a box, as used in Sec. 5.2 of the paper (after Poli,
// Kennedy & Blackwell 2007, "Particle swarm optimization: an overview", Swarm Intelligence 1).
//
// Global-best swarm with the constriction coefficients of Clerc & Kennedy (2002), the
// standard values quoted by Poli et al. (2007, Sec. 3.1): chi = 0.72984 with
// c1 = c2 = 2.05, i.e. inertia 0.72984 and acceleration 0.72984 * 2.05 = 1.49618:
//   v <- w v + c1 r1 (p_best - x) + c2 r2 (g_best - x),  x <- x + v,  r1, r2 ~ U[0, 1) per dimension.
// Velocities are limited to the box width; a particle that leaves the box is put back on
// its face with that velocity component zeroed. The swarm is synchronous: g_best is updated
// after every particle of an iteration has been evaluated, in particle order (ties keep the
// lower index). Every particle draws its random numbers from its own stream
// Rng::stream(seed, particle index), so the result depends on the seed only, never on the
// number of threads.
//
// The swarm knows only a cost of a vector: identification (Sec. 5.2) and the benchmark's gain
// tuning both use it, so it sits below them and depends on util alone.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace glidetrack {

/// Limits of a swarm: its size (memory), its iteration budget (history), its threads.
inline constexpr long kMaxParticles = 10000;
inline constexpr long kMaxPsoIterations = 1000000;
inline constexpr long kMaxThreads = 1024;

struct PsoSettings {
  int particles = 100;        ///< swarm size (paper: 100), 2..kMaxParticles
  int max_iterations = 100;   ///< iteration budget after the initial evaluation, 0..kMaxPsoIterations
  /// Stop when the best cost has improved by less than stagnation_tolerance * |best| over the
  /// last stagnation_iterations iterations (0 disables the test).
  int stagnation_iterations = 30;
  double stagnation_tolerance = 1e-6;
  double inertia = 0.72984;   ///< w = chi
  double cognitive = 1.49618; ///< c1 = chi * 2.05
  double social = 1.49618;    ///< c2 = chi * 2.05
  std::uint64_t seed = 1;
  int threads = 0;            ///< worker threads, 0..kMaxThreads; 0 = std::thread::hardware_concurrency()
};

/// Throws std::invalid_argument naming the first field out of range.
void validate(const PsoSettings& s);

/// One line of the convergence history. Iteration 0 is the initial swarm.
struct PsoIteration {
  int iteration = 0;
  double best_cost = 0.0;    ///< best cost found so far
  double median_cost = 0.0;  ///< median cost of the swarm's current positions
  long evaluations = 0;      ///< cost evaluations so far
  double elapsed_s = 0.0;    ///< wall time since the start [s]
  double remaining_s = 0.0;  ///< estimated wall time to the iteration budget [s]
};

struct PsoResult {
  Eigen::VectorXd best;             ///< best position found
  double best_cost = 0.0;
  std::vector<PsoIteration> history;
  long evaluations = 0;
  std::string stop_reason;          ///< "iteration budget" or "stagnation"
};

/// Cost of a position; called concurrently from several threads, so it must be thread-safe.
using PsoCost = std::function<double(const Eigen::VectorXd&)>;

/// Minimises cost over [lower, upper] (lower < upper elementwise). The first particles start
/// at `starts` (each inside the box; at most `particles` of them), the rest uniformly in the
/// box; initial velocities are (U(box) - x0) / 2 (Zambrano-Bigiarini et al. 2013, SPSO 2011).
/// A non-finite cost counts as +infinity. progress, if set, is called after every iteration.
PsoResult minimize_pso(const PsoCost& cost, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                       const std::vector<Eigen::VectorXd>& starts, const PsoSettings& settings,
                       const std::function<void(const PsoIteration&)>& progress = {});

}  // namespace glidetrack
