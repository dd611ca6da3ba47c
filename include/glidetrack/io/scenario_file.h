// SPDX-License-Identifier: BSD-3-Clause
// Scenario files for `glidetrack simulate` (config/scenarios/*.yaml; every key is documented
// in docs/scenarios.md). A scenario names a vehicle file, an initial state, an open-loop input
// schedule, the run length, the integrator, the control period and optional actuator limits:
//
//   vehicle: ../vehicles/miniglider.yaml        # relative to this file
//   duration: 600                               # [s]
//   integration: {method: rk4, step: 0.01}      # rk4 | dopri5; [s]
//   control_period: 0.1                         # [s] (or control_rate [Hz])
//   actuator_limits: {delta: {min: -1, max: 1}} # optional, overrides ActuatorLimits::paper()
//   initial_state:
//     steady_glide: {m0: 0.02, rp1: 0.02}       # [kg], [m]; or an explicit state
//   inputs:                                     # piecewise constant, t strictly increasing from 0
//     - {t: 0, m0: 0.02, rp1: 0.005, delta: 0}  # [s], [kg], [m], [rad]
//
// The readers below are reusable by other file formats (tracking studies): each takes the
// node that holds its keys and throws ConfigError naming file, key path and line.
#pragma once

#include <string>
#include <vector>

#include "glidetrack/actuators/actuators.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/model/glider_model.h"
#include "glidetrack/model/vehicle_params.h"
#include "glidetrack/loop/input_schedule.h"
#include "glidetrack/loop/simulation_settings.h"

namespace glidetrack {

/// State and actuator positions at t = 0.
struct InitialCondition {
  Vector12 x = Vector12::Zero();  ///< state of Eq. (1)
  Input achieved;                 ///< actuator positions at t = 0
};

/// Everything `simulate` needs, read from one scenario file.
struct Scenario {
  std::string file;          ///< the scenario file, as given
  std::string description;   ///< optional free text
  std::string vehicle_file;  ///< resolved against the scenario's directory
  VehicleParams vehicle;
  SimulationSettings settings;
  InitialCondition initial;
  std::vector<ScheduleRow> inputs;  ///< valid for InputSchedule
};

/// Reads an `actuator_limits` map: optional channels m0 [kg, kg/s], rp1 [m, m/s],
/// delta [rad, rad/s], each with optional min, max, rate overriding `base`.
/// Requires min < max and rate > 0 per channel.
ActuatorLimits read_actuator_limits(const ConfigNode& node, const ActuatorLimits& base = ActuatorLimits::paper());

/// Reads, from the map `node`: duration [s], integration {method, step [s], tolerances {abs, rel}},
/// exactly one of control_period [s] / control_rate [Hz], and the optional actuator_limits.
/// The control period must be a whole multiple of the step and the duration a whole number
/// of control periods. Other keys of `node` are left to the caller (and its finish()).
SimulationSettings read_simulation_settings(const ConfigNode& node, const ActuatorLimits& vehicle_actuators);
/// The same for a file whose run length is a key of its own elsewhere (a mission's
/// `mission.time_limit`): `node` holds the keys above but duration, and `duration` is the node
/// of the run length [s], at which its checks are reported (by its key path).
SimulationSettings read_simulation_settings(const ConfigNode& node, const ActuatorLimits& vehicle_actuators,
                                            const ConfigNode& duration);

/// Reads an `initial_state` map: either
///   steady_glide: {m0 [kg], rp1 [m]}, optional position [m] (default [0, 0, 0]), psi [rad] (default 0)
/// solved with solve_steady_glide (delta = 0; the actuators start at m0, rp1, 0), or the explicit
///   position [m], euler [rad] (|theta| < pi/2), v_body [m/s], w_body [rad/s], inputs {m0, rp1, delta}.
InitialCondition read_initial_state(const ConfigNode& node, const GliderModel& model);

/// Reads an `inputs` sequence of rows {t [s], m0 [kg], rp1 [m], delta [rad]}: at least one row,
/// the first at t = 0, t strictly increasing.
std::vector<ScheduleRow> read_input_schedule(const ConfigNode& node, const ActuatorLimits& actuators);
/// The inputs of a vehicle with these actuators from a map {m0, rp1[, delta][, gamma]} that may
/// also hold the keys `others` (left to the caller): delta where it has a tail, gamma where it
/// has a rolling mass; ConfigError at an input of an actuator it does not have.
Input read_inputs(const ConfigNode& node, const ActuatorLimits& actuators, const std::vector<std::string>& others = {});
/// "m0, rp1, delta" or "m0, rp1, gamma": the inputs a vehicle with these actuators takes.
std::string input_keys(const ActuatorLimits& actuators);

/// Reads a whole scenario file's root map and rejects unknown keys. Also requires the initial
/// actuator positions to lie within the actuator limits and every row time to be <= duration.
Scenario read_scenario(const ConfigNode& root);

/// Loads and reads a scenario file (and the vehicle file it names).
Scenario load_scenario_file(const std::string& path);

}  // namespace glidetrack
