// SPDX-License-Identifier: BSD-3-Clause
// `glidetrack parameters` prints the reference of every setting from the declarations, and
// docs/parameters.md is that output.
#include <gtest/gtest.h>

#include "cli_run.h"
#include "glidetrack/control/backstepping.h"
#include "glidetrack/control/pid.h"
#include "glidetrack/estimation/estimator.h"
#include "glidetrack/estimation/sensor_models.h"
#include "glidetrack/guidance/path_follower.h"

using namespace glidetrack::testing_cli;

TEST(CliParameters, TheCommittedReferencePageIsTheCommandsOutput) {
  // Given the command's output
  TempDir dir;
  const CliResult r = run_cli({"parameters"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Then docs/parameters.md holds exactly it
  EXPECT_EQ(r.out, read_text(std::string(GLIDETRACK_SOURCE_DIR) + "/docs/parameters.md"))
      << "docs/parameters.md is out of date: run `glidetrack parameters > docs/parameters.md`";
  // And every key of every schema has its row
  std::size_t rows = 0;
  for (const auto& table :
       {glidetrack::param_rows<glidetrack::BacksteppingConfig>(), glidetrack::param_rows<glidetrack::PidConfig>(),
        glidetrack::param_rows<glidetrack::PathFollowerConfig>(), glidetrack::param_rows<glidetrack::EstimatorParams>(),
        glidetrack::param_rows<glidetrack::SensorConfig>()})
    for (const glidetrack::ParamRow& row : table) {
      EXPECT_NE(r.out.find("`" + row.key + "`"), std::string::npos) << row.key;
      ++rows;
    }
  // and no other: one table line per row
  std::size_t lines = 0;
  for (std::size_t at = r.out.find("\n| `"); at != std::string::npos; at = r.out.find("\n| `", at + 1)) ++lines;
  for (std::size_t at = r.out.find("\n| **`"); at != std::string::npos; at = r.out.find("\n| **`", at + 1)) ++lines;
  EXPECT_EQ(lines, rows);
}
