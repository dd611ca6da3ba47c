// SPDX-License-Identifier: BSD-3-Clause
// The problem a run file sets (identification/identification.h, identification_problem): the
// CLI and the Python module both start from it, so a run file means the same problem to both.
#include <gtest/gtest.h>

#include <string>

#include "glidetrack/identification/identification.h"
#include "glidetrack/identification/identification_config.h"

using namespace glidetrack;

TEST(IdentificationProblem, IsTheRunFilesStartVehicleParametersAndSettingsWithoutItsLogs) {
  // Given a run file that sets its own swarm, polish and replay,
  const IdentificationConfig config = load_identification_config(std::string(GLIDETRACK_SOURCE_DIR) +
                                                                 "/tests/data/identification/quick_synthetic.yaml");
  ASSERT_EQ(config.pso.particles, 12);
  // when its problem is made,
  const IdentificationProblem p = identification_problem(config);
  // then it holds the file's start vehicle, parameters and every setting,
  EXPECT_EQ(p.start.name, config.start.name);
  EXPECT_EQ(p.start.m1, config.start.m1);
  EXPECT_EQ(p.start.hydro.C_D0, config.start.hydro.C_D0);
  ASSERT_EQ(p.parameters.size(), 4u);
  for (std::size_t i = 0; i < p.parameters.size(); ++i) {
    EXPECT_EQ(p.parameters[i].name, config.parameters[i].name);
    EXPECT_EQ(p.parameters[i].index, config.parameters[i].index);
    EXPECT_EQ(p.parameters[i].min, config.parameters[i].min);
    EXPECT_EQ(p.parameters[i].max, config.parameters[i].max);
  }
  EXPECT_EQ(p.weights.position, config.weights.position);
  EXPECT_EQ(p.weights.orientation, config.weights.orientation);
  EXPECT_EQ(p.weights.angular_velocity, config.weights.angular_velocity);
  EXPECT_EQ(p.replay.max_step, config.replay.max_step);
  EXPECT_EQ(p.replay.hold, config.replay.hold);
  EXPECT_EQ(p.replay.estimate_initial_pose, config.replay.estimate_initial_pose);
  EXPECT_EQ(p.pso.particles, 12);
  EXPECT_EQ(p.pso.max_iterations, 5);
  EXPECT_EQ(p.pso.seed, 3u);
  EXPECT_EQ(p.pso.threads, config.pso.threads);
  EXPECT_EQ(p.refinement.max_iterations, 3);
  EXPECT_EQ(p.refinement.relative_tolerance, config.refinement.relative_tolerance);
  EXPECT_EQ(p.identifiability.well_determined_rel_se, config.identifiability.well_determined_rel_se);
  EXPECT_EQ(p.identifiability.sensitivity_change, config.identifiability.sensitivity_change);
  // and no log: reading or simulating them is the caller's.
  EXPECT_EQ(config.logs.size(), 2u);
  EXPECT_TRUE(p.logs.empty());
}
