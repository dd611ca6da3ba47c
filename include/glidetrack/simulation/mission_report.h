// SPDX-License-Identifier: BSD-3-Clause
// The report of a mission flown by several guidance laws (`glidetrack mission`): metrics.csv,
// one row per law with every MissionMetrics field (simulation/mission_run.h), and metrics.md,
// the same as a table to read.
//
// metrics.csv columns, numbers exact (shortest round-trip decimals), SI units and radians:
//   law, guidance_law, stop_reason,                       the name, its law, why the run ended
//   rms_cross, max_cross, rms_vertical, max_vertical,     y_e and e_v [m]
//   progress, path_length, time, time_to_finish,          [m], [m], [s], [s] (-1: not finished)
//   waypoints, reached, passed,                           counts
//   pump_travel, mass_travel, turn_travel,                sum |dm0| [kg], |drp1| [m], |d delta| or |d gamma| [rad]
//   then for each input of the vehicle (m0, rp1, delta or gamma):
//   <u>_at_limit, <u>_at_rate_limit,                      shares of samples in [0, 1]
//   <u>_travel_per_min, <u>_reversals_per_min,            [unit/min], [1/min]
//   feasible_a_priori, feasible, euler_limit_samples,     1 or 0, 1 or 0, count
//   infeasible_reason, message                            quoted text
#pragma once

#include <string>
#include <vector>

#include "glidetrack/simulation/mission_file.h"
#include "glidetrack/simulation/mission_run.h"

namespace glidetrack {

/// One law's run of a mission.
struct MissionLawRun {
  std::string law;  ///< its name in the guidance file (the folder of its log)
  GuidanceLaw kind = GuidanceLaw::kAlos;
  MissionRunResult result;
};

/// The columns of metrics.csv for a vehicle with these actuators.
std::vector<std::string> mission_metrics_columns(const ActuatorLimits& limits);

/// metrics.csv: the header and one row per run.
std::string mission_metrics_csv(const std::vector<MissionLawRun>& runs, const ActuatorLimits& limits);

/// metrics.md: the mission, then a table of the runs' metrics.
std::string mission_metrics_markdown(const MissionFile& file, const std::vector<MissionLawRun>& runs);

}  // namespace glidetrack
