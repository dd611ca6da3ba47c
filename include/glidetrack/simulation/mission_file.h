// SPDX-License-Identifier: BSD-3-Clause
// Guidance files and mission files (docs/guidance.md, "Mission files"), read strictly: a
// missing, unknown or bad key is a ConfigError naming the file, the key path and the line.
//
// A guidance file (config/guidance/*.yaml) holds named guidance laws, as a preset file holds
// named controllers:
//
//   kind: guidance
//   controllers: ../controllers/seawing.yaml    # the presets path_parameter and tracking name
//   guidance:
//     alos:           {law: alos, los: {...}, filter: {...}, autopilot: {...}}
//     ilos:           {law: ilos, los: {...}, filter: {...}, autopilot: {...}}
//     backstepping:   {law: backstepping, course: {...}, autopilot: {...}}
//     path_parameter: {law: path_parameter, preset: recommended, speed: {distance: 10}}
//     tracking:       {law: tracking, preset: recommended}
//
// Each law is read through the ParamSchema of PathFollowerConfig (guidance/path_follower.h):
// los and filter only with alos and ilos, autopilot with alos, ilos and backstepping, course
// with backstepping, speed with path_parameter, and `preset` (a backstepping preset of the
// controllers file) with path_parameter and tracking; any other block is an error at its key.
// docs/parameters.md lists every key.
//
// A mission file (config/missions/*.yaml) names a vehicle, a guidance file and the laws to fly,
// and gives the run and the mission (guidance/mission.h):
//
//   description: ...                              # optional
//   vehicle: ../vehicles/seawing.yaml
//   guidance: ../guidance/seawing.yaml
//   laws: [alos, ilos, backstepping, tracking]    # optional; default: every law of the file
//   integration: {method: rk4, step: 0.05}        # [s]; as a scenario's, with control_period
//   control_period: 0.1                           # [s] (or control_rate [Hz]; actuator_limits optional)
//   start: {x: 0, y: 0, z: 5, psi: 0, speed: 0.2} # [m], [rad], body-x speed [m/s]; actuators at 0
//   current: {velocity: [0, 0.1, 0], shear: [0, 0, 0]}  # [m/s] at the surface, [1/s]; optional
//   mission:
//     speed: 0.4                                  # [m/s] the glides are set for
//     waypoints: [[0, 0], [1000, 0], [1000, 1000]]  # [x, y] rows [m], or [x, y, z] rows with depth: waypoints
//     depth: {yoyo: {min: 5, max: 100, glide_angle: 0.5236}}  # [m], [m], [rad]; or depth: waypoints
//     switching: {rule: radius, radius: 100}      # radius | normal_plane; [m]
//     loiter: {radius: 150, duration: 1800}       # optional; [m], [s]; after depth: waypoints
//                                                 # also yoyo: {min, max, glide_angle}
//     time_limit: 20000                           # [s], a whole number of control periods
//     progress_window: 2000                       # [s], optional (0, the default: no watchdog)
//
// What validate(Mission) and the glide schedule refuse is reported at the key that set it:
// a leg shorter than the switch radius at the waypoint ending it (mission.waypoints[2]), a
// glide the vehicle cannot fly at mission.depth.yoyo.glide_angle (or at the waypoint of a 3-D
// leg), a bad speed at mission.speed.
#pragma once

#include <string>
#include <vector>

#include "glidetrack/guidance/mission.h"
#include "glidetrack/guidance/path_follower.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/loop/simulation_settings.h"
#include "glidetrack/loop/water_current.h"
#include "glidetrack/model/vehicle_params.h"

namespace glidetrack {

/// The names of a guidance file's laws, in file order; ConfigError if it has no `guidance` map.
std::vector<std::string> guidance_law_names(const ConfigNode& root);

/// Reads the guidance file `root` and returns the laws `names` in that order (empty: every law,
/// in file order). Every law of the file is read and checked, so an error anywhere in it is
/// reported. `limits` are the actuator limits the presets are told about (ControllerSpec).
/// ConfigError at the guidance map for a name the file does not hold.
std::vector<PathFollowerConfig> read_guidance_file(const ConfigNode& root, const std::vector<std::string>& names,
                                                   const ActuatorLimits& limits);

/// Everything `glidetrack mission` needs, read from one mission file.
struct MissionFile {
  std::string file;          ///< the mission file, as given
  std::string description;   ///< optional free text
  std::string vehicle_file;  ///< resolved against the mission file's directory
  VehicleParams vehicle;
  std::string guidance_file;                      ///< resolved likewise
  std::vector<PathFollowerConfig> laws;           ///< the laws to fly: those `laws` lists, in its order, or every one
  std::vector<PathFollowerConfig> guidance_laws;  ///< every law of the guidance file, in file order
  SimulationSettings sim;                         ///< duration: the mission's time limit
  Vector12 x0 = Vector12::Zero();                 ///< start: position [m], heading [rad], body-x speed [m/s]
  Input u0;                                       ///< actuator positions at the start (all 0)
  CurrentModel current;                           ///< steady, sheared with depth or none
  Mission mission;                                ///< name: the file's name without .yaml
};

/// Reads a mission file's root map and the files it names, and rejects unknown keys. Every law
/// of the guidance file is checked against the mission (the glides it asks for exist within
/// the actuator ranges), so a run of any of them cannot fail on its input once it starts.
MissionFile read_mission_file(const ConfigNode& root);

/// Loads and reads a mission file.
MissionFile load_mission_file(const std::string& path);

}  // namespace glidetrack
