// SPDX-License-Identifier: BSD-3-Clause
// Controller presets read from YAML (config/controllers/*.yaml). A preset file holds
// named controllers:
//
//   controllers:
//     proposed:
//       type: backstepping          # backstepping | pid
//       law: full                   # full | simplified (Eq. 19)
//       yaw: sideslip               # sideslip | turn_rate | faithful
//       c: 0.3490658503988659       # pi/9; 0 gives the baseline design
//       gains: {k_z: 1, k_psi: 1, k_xi: 1, k1: 10, k2: 1, k3: 2}
//       sideslip: {k_psi: 0.15, k_r: 0.5, k_v: 0.5, tau_r: 1, tau_v: 1, v_min: 0.01}
//       regularisation: {eps0: 0.05, l: 0.15}
//     pid:
//       type: pid
//       yaw: {kp: 1, ki: 0.001, kd: 1}
//       pitch: {kp: 1, ki: 0, kd: 2}
//       depth: {kp: 1, ki: 0, kd: 10}
//       regularisation: {eps0: 0.05, l: 0.15}
//
// Each key is read, checked and documented as the ParamSchema of BacksteppingConfig or
// PidConfig declares it (docs/parameters.md lists every key with its unit, range, default and
// whether a preset must give it): `sideslip` only with yaw: sideslip and `turn_rate` only with
// yaw: turn_rate; `integral`, `glide_path`, `current_observer` and `regularisation` optional.
//
// Besides backstepping and pid, `type` may name a type a program registered with
// register_controller_type() before it read the file (docs/extending.md).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "glidetrack/control/backstepping.h"
#include "glidetrack/control/pid.h"
#include "glidetrack/io/config_reader.h"

namespace glidetrack {

/// Makes one instance of a registered controller type for the controllers' model. Called once
/// per run, possibly from several threads at once.
using ControllerFactory = std::function<std::unique_ptr<Controller>(const GliderModel& model)>;

/// Reads a preset of a registered type: every key but `type` (which is read already), failing
/// with ConfigError at the offending node (ConfigNode::fail); unread keys are rejected after it
/// returns. `name` is the preset's name and `limits` the actuator limits the law is told about.
/// Returns the factory of its instances.
using ControllerReader =
    std::function<ControllerFactory(const ConfigNode& node, const std::string& name, const ActuatorLimits& limits)>;

/// Adds a controller type that presets may name. std::invalid_argument if `type` is empty or
/// taken (backstepping, pid, or registered). Thread-safe; register before reading files.
void register_controller_type(const std::string& type, ControllerReader reader);

/// Every type `type:` accepts: backstepping, pid, then the registered ones in order of registration.
std::vector<std::string> controller_type_names();

struct ControllerSpec {
  enum class Type { kBackstepping, kPid, kRegistered };
  std::string name;
  Type type = Type::kBackstepping;
  BacksteppingConfig backstepping;
  PidConfig pid;
  std::string registered_type;  ///< kRegistered: the `type` of the preset
  ControllerFactory factory;    ///< kRegistered: makes the instances
};

/// Reads one named controller; `limits` are the actuator limits the law is told about.
ControllerSpec read_controller_spec(const ConfigNode& node, const std::string& name, const ActuatorLimits& limits);

/// Reads the named controllers from a preset file's `controllers` map.
std::vector<ControllerSpec> read_controller_presets(const ConfigNode& root, const std::vector<std::string>& names,
                                                    const ActuatorLimits& limits);

/// A controller instance for a spec; backstepping controllers refer to `model`.
std::unique_ptr<Controller> make_controller(const ControllerSpec& spec, const GliderModel& model);

}  // namespace glidetrack
