// SPDX-License-Identifier: BSD-3-Clause
// One mission flown by one guidance law (guidance/path_follower.h) on the simulation loop
// (loop/run_loop.h), with the metrics every run writes (docs/guidance.md, "Metrics"):
//   - RMS and maximum cross-track and vertical-track error (mission.h's y_e and e_v, of the
//     tracker every law shares), over every control instant;
//   - along-track progress (the path distance reached) and the time to finish;
//   - the waypoints reached and passed;
//   - pump, mass and turning-actuator travel, and the share of time each input is at a limit;
//   - feasibility against the current: a priori, per leg, from the current at the mid-depth of
//     the leg's profile (the glide's horizontal speed U must stem the cross current and leave a
//     progress speed of at least U / 10 along the leg; a loiter needs it into the current), and
//     as flown: the run ends as infeasible when the progress over the mission's progress
//     window falls below a tenth of U times the window.
// The run ends when the mission is done, at its time limit, as infeasible, or at a non-finite
// state or command (whose message names them); the log written up to then stays valid.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "glidetrack/guidance/path_follower.h"
#include "glidetrack/io/stop_reason.h"
#include "glidetrack/loop/log_layout.h"
#include "glidetrack/loop/simulation_settings.h"
#include "glidetrack/loop/water_current.h"
#include "glidetrack/simulation/actuator_use.h"

namespace glidetrack {

struct MissionMetrics {
  double rms_cross = 0.0, max_cross = 0.0;        ///< [m]
  double rms_vertical = 0.0, max_vertical = 0.0;  ///< [m]
  double progress = 0.0;        ///< path distance reached [m]
  double path_length = 0.0;     ///< of the legs and the loiter [m]
  double time = 0.0;            ///< flown [s]
  double time_to_finish = -1.0; ///< [s]; -1 if not finished
  int waypoints = 0;            ///< to reach: every waypoint but the first
  int reached = 0, passed = 0;
  double pump_travel = 0.0;     ///< sum |dm0| [kg]
  double mass_travel = 0.0;     ///< sum |drp1| [m]
  double turn_travel = 0.0;     ///< sum |d delta| or |d gamma| [rad]
  ActuatorUse use;              ///< per-minute travel, reversals and the share at a limit
  bool feasible_a_priori = true;
  bool feasible = true;         ///< a priori and as flown
  std::string infeasible_reason;  ///< why not, naming the leg
  long euler_limit_samples = 0;
};

struct MissionRunResult {
  StopReason reason = StopReason::kCompleted;  ///< kMissionComplete, kCompleted (time limit), kInfeasible, kNonFinite
  std::string message;
  MissionMetrics metrics;
};

/// The a priori feasibility of the path against the current model's steady part (its mean and
/// shear): empty if feasible, else why, naming the first leg that is not.
std::string mission_feasibility(const MissionPath& path, const GlideSchedule& glides, const CurrentModel& current);

/// The columns a mission log adds to the base columns: leg, s, cross, vertical, reached, then
/// the law's own: psi_cmd, theta_cmd and beta_hat, alpha_hat (ALOS) or y_int, z_int (ILOS);
/// chi_cmd, theta_cmd, crab, alpha (backstepping); s_ref, x_d, y_d, z_d, theta_d (path_parameter,
/// tracking).
struct MissionColumns {
  std::size_t leg = 0, s = 0, cross = 0, vertical = 0, reached = 0;
  std::size_t psi_cmd = 0, theta_cmd = 0, estimate_h = 0, estimate_v = 0;
  std::size_t s_ref = 0, x_d = 0, y_d = 0, z_d = 0, theta_d = 0;
  bool los = true;
  static MissionColumns add(LogLayout& layout, GuidanceLaw law);
  void fill(double* row, const PathFollower& f) const;
};

/// The layout of a mission log for a vehicle with these actuators and this law.
LogLayout mission_log_layout(const ActuatorLimits& limits, GuidanceLaw law);

/// Flies `path` with `law` on the plant `plant` (the controllers' model is `model`), from the
/// state x0 and actuator positions u0, in `current`, with the step, control period and limits
/// of `sim` (its duration is replaced by the mission's time limit, rounded down to whole
/// control periods). If `row` is set it is called with each log row of mission_log_layout().
/// Throws std::invalid_argument if the vehicle cannot fly the mission's glides.
MissionRunResult run_mission(const GliderModel& plant, const GliderModel& model, const MissionPath& path,
                             const PathFollowerConfig& law, const SimulationSettings& sim, const CurrentModel& current,
                             const Vector12& x0, const Input& u0,
                             const std::function<void(const LogRow&)>& row = nullptr);

}  // namespace glidetrack
