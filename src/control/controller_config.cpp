// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/control/controller_config.h"

#include <mutex>
#include <stdexcept>
#include <utility>

#include "glidetrack/io/param_reader.h"

namespace glidetrack {

namespace {

const char* const kBuiltInTypes[] = {"backstepping", "pid"};

struct Registry {
  std::mutex mutex;
  std::vector<std::pair<std::string, ControllerReader>> types;  // in order of registration
};

Registry& registry() {
  static Registry r;
  return r;
}

ControllerReader registered_reader(const std::string& type) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& t : r.types)
    if (t.first == type) return t.second;
  return {};
}

}  // namespace

void register_controller_type(const std::string& type, ControllerReader reader) {
  if (type.empty()) throw std::invalid_argument("a controller type needs a name");
  if (!reader) throw std::invalid_argument("controller type '" + type + "' has no reader");
  for (const char* b : kBuiltInTypes)
    if (type == b) throw std::invalid_argument("controller type '" + type + "' is built in");
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& t : r.types)
    if (t.first == type) throw std::invalid_argument("controller type '" + type + "' is already registered");
  r.types.emplace_back(type, std::move(reader));
}

std::vector<std::string> controller_type_names() {
  std::vector<std::string> names(std::begin(kBuiltInTypes), std::end(kBuiltInTypes));
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& t : r.types) names.push_back(t.first);
  return names;
}

ControllerSpec read_controller_spec(const ConfigNode& node, const std::string& name, const ActuatorLimits& limits) {
  ControllerSpec spec;
  spec.name = name;
  const std::string type = node.get_choice("type", controller_type_names());
  if (const ControllerReader reader = registered_reader(type)) {
    spec.type = ControllerSpec::Type::kRegistered;
    spec.registered_type = type;
    try {
      spec.factory = reader(node, name, limits);
    } catch (const std::invalid_argument& e) {
      node.fail(e.what());  // a value the type's own checks refuse, reported at the preset
    }
    if (!spec.factory) node.fail("expected the reader of type '" + type + "' to give a controller factory");
    node.finish();
    return spec;
  }
  // The preset's settings, each read and checked as its schema declares (ParamSchema of
  // PidConfig and BacksteppingConfig).
  if (type == "pid") {
    spec.type = ControllerSpec::Type::kPid;
    spec.pid.name = name;
    read_params(node, spec.pid, {"type"});
    spec.pid.limits = limits;
    if (!limits.delta.used && !limits.gamma.used)
      node.fail("expected a vehicle with a tail or a rolling mass for the yaw loop; its actuators have neither");
  } else {
    spec.type = ControllerSpec::Type::kBackstepping;
    spec.backstepping.name = name;
    read_params(node, spec.backstepping, {"type"});
    spec.backstepping.limits = limits;
    // A yaw channel needs the actuator it steers with.
    if (!limits.delta.used && !limits.gamma.used)
      node.fail("expected a vehicle with a tail or a rolling mass to steer with; its actuators have neither");
    if (!limits.delta.used && spec.backstepping.yaw != YawChannel::kTurnRate)
      node.at("yaw").fail("expected yaw: turn_rate: the vehicle has no tail, and sideslip and faithful steer with "
                          "one (turn_rate turns by rolling the movable mass)");
  }
  node.finish();
  return spec;
}

std::vector<ControllerSpec> read_controller_presets(const ConfigNode& root, const std::vector<std::string>& names,
                                                    const ActuatorLimits& limits) {
  const ConfigNode all = root.at("controllers");
  if (!all.is_map()) all.fail("expected a map of named controllers, got " + all.describe());
  std::vector<ControllerSpec> specs;
  for (const std::string& key : all.keys()) {
    // Every preset is read and checked, so an error anywhere in the file is reported.
    ControllerSpec s = read_controller_spec(all.at(key), key, limits);
    for (const std::string& n : names)
      if (n == key) specs.push_back(s);
  }
  for (const std::string& n : names) {
    bool found = false;
    for (const auto& s : specs) found = found || s.name == n;
    if (!found) all.fail("expected a controller named '" + n + "'");
  }
  // Keep the order the caller asked for.
  std::vector<ControllerSpec> ordered;
  for (const std::string& n : names)
    for (const auto& s : specs)
      if (s.name == n) ordered.push_back(s);
  return ordered;
}

std::unique_ptr<Controller> make_controller(const ControllerSpec& spec, const GliderModel& model) {
  if (spec.type == ControllerSpec::Type::kRegistered) {
    std::unique_ptr<Controller> c = spec.factory(model);
    if (!c) throw std::runtime_error("controller type '" + spec.registered_type + "' made no controller");
    return c;
  }
  if (spec.type == ControllerSpec::Type::kPid) {
    const ActuatorLimits& l = spec.pid.limits;
    if (l.delta.used || !l.gamma.used) return std::make_unique<PidController>(spec.pid);
    return std::make_unique<PidController>(spec.pid, roll_turn_signs(model));
  }
  return std::make_unique<BacksteppingController>(model, spec.backstepping);
}

}  // namespace glidetrack
