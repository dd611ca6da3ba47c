// SPDX-License-Identifier: BSD-3-Clause
// Every (trajectory, trial) pair of an experiment study (and of its error budget) and every case
// of a benchmark split draws from its own random stream, for every count a file may ask for.
// (That case k is the same whatever else the split holds: simulation/test_benchmark.cpp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "glidetrack/simulation/experiment.h"

using namespace glidetrack;

namespace {

// The seeds of every pair of a study of n_traj trajectories with n_trials trials each.
std::vector<std::uint64_t> study_seeds(std::uint64_t seed, long n_traj, long n_trials) {
  std::vector<std::uint64_t> s;
  s.reserve(static_cast<std::size_t>(n_traj * n_trials));
  for (long ti = 0; ti < n_traj; ++ti)
    for (long k = 0; k < n_trials; ++k) s.push_back(trial_seed(seed, ti, k));
  return s;
}

bool all_distinct(std::vector<std::uint64_t> v) {
  std::sort(v.begin(), v.end());
  return std::adjacent_find(v.begin(), v.end()) == v.end();
}

}  // namespace

TEST(TrialSeeds, TheLastTrialOfATrajectoryIsNotTheFirstOfTheNext) {
  // Given a study whose trajectories hold more than 1000 trials (the earlier pairing id,
  // trajectory * 1000 + trial, gave trial 1000 of the first the seed of trial 0 of the second)
  // Then every trial near the old boundary has its own seed
  for (long k : {0L, 999L, 1000L, 1001L, kMaxTrials - 1})
    for (long ti : {0L, 1L, 2L})
      for (long tj : {0L, 1L, 2L})
        for (long m : {0L, 999L, 1000L, 1001L, kMaxTrials - 1})
          if (ti != tj || k != m) {
            EXPECT_NE(trial_seed(2021, ti, k), trial_seed(2021, tj, m)) << ti << "," << k;
          }
}

TEST(TrialSeeds, EveryPairOfAStudyAtTheLimitsHasItsOwnSeed) {
  // Given the largest studies a file may describe (kMaxTrialJobs trials in all, at most
  // kMaxTrials per trajectory), in the shapes that stretch each bound
  for (const auto& [n_traj, n_trials] :
       std::vector<std::pair<long, long>>{{kMaxTrialJobs / kMaxTrials, kMaxTrials},
                                          {kMaxTrialJobs, 1},
                                          {kMaxTrialJobs / 100, 100},
                                          {kMaxTrialJobs / 999, 999}}) {
    // Then no two of its trials share a seed
    EXPECT_TRUE(all_distinct(study_seeds(2021, n_traj, n_trials))) << n_traj << " x " << n_trials;
  }
}

TEST(TrialSeeds, ATrialsSeedDependsOnItsPairOnly) {
  // Adding trials or trajectories leaves every other trial's seed as it was
  EXPECT_EQ(trial_seed(7, 1, 3), trial_seed(7, 1, 3));
  EXPECT_EQ(study_seeds(7, 2, 10)[13], trial_seed(7, 1, 3));
  EXPECT_EQ(study_seeds(7, 5, 40)[43], trial_seed(7, 1, 3));
}

TEST(TrialSeeds, PairsBeyondTheLimitsAreRefused) {
  EXPECT_THROW(trial_seed(1, 0, kMaxTrials), std::invalid_argument);
  EXPECT_THROW(trial_seed(1, kMaxTrialJobs, 0), std::invalid_argument);
  EXPECT_THROW(trial_seed(1, -1, 0), std::invalid_argument);
  EXPECT_THROW(trial_seed(1, 0, -1), std::invalid_argument);
}

TEST(StreamIds, DistinctIdsOfOneSeedGiveDistinctStreams) {
  // Given the stream ids of a benchmark split (case k draws from id k) and of a study's pairs:
  // every id from 0 to 10^6, and the ids at the top of the pair range
  std::vector<std::uint64_t> first;
  first.reserve(1100000);
  for (std::uint64_t id = 0; id < 1000000; ++id) first.push_back(Rng::stream(1001, id).next_u64());
  const std::uint64_t top = static_cast<std::uint64_t>(kMaxTrialJobs) * static_cast<std::uint64_t>(kMaxTrials);
  for (std::uint64_t id = top - 100000; id < top; ++id) first.push_back(Rng::stream(1001, id).next_u64());
  // Then each stream starts with a number of its own
  EXPECT_TRUE(all_distinct(first));
}
