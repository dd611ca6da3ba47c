// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/control/controller_config.h"

#include <mutex>
#include <stdexcept>
#include <utility>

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

PidGains read_pid_gains(const ConfigNode& n) {
  n.allow_keys({"kp", "ki", "kd"});
  PidGains g{n.get_non_negative("kp"), n.get_non_negative("ki"), n.get_non_negative("kd")};
  n.finish();
  return g;
}

void read_regularisation(const ConfigNode& node, ErrorSettings& e) {
  if (!node.has("regularisation")) return;
  const ConfigNode r = node.at("regularisation");
  r.allow_keys({"eps0", "l"});
  e.eps0 = r.get_positive("eps0");
  e.l = r.get_positive("l");
  if (!(e.l > e.eps0)) r.at("l").fail("expected l > eps0 = " + std::to_string(e.eps0) + " m");
  r.finish();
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
  if (type == "pid") {
    node.allow_keys({"type", "yaw", "pitch", "depth", "regularisation"});
    spec.type = ControllerSpec::Type::kPid;
    PidConfig& c = spec.pid;
    c.name = name;
    c.yaw = read_pid_gains(node.at("yaw"));
    c.pitch = read_pid_gains(node.at("pitch"));
    c.depth = read_pid_gains(node.at("depth"));
    read_regularisation(node, c.errors);
    c.limits = limits;
    node.finish();
    return spec;
  }
  node.allow_keys({"type", "law", "yaw", "c", "gains", "sideslip", "turn_rate", "integral", "glide_path", "current_observer",
                   "regularisation"});
  spec.type = ControllerSpec::Type::kBackstepping;
  BacksteppingConfig& c = spec.backstepping;
  c.name = name;
  c.law = node.get_choice("law", {"full", "simplified"}) == "full" ? BacksteppingLaw::kFull
                                                                    : BacksteppingLaw::kSimplified;
  const std::string yaw = node.get_choice("yaw", {"sideslip", "turn_rate", "faithful"});
  c.yaw = yaw == "sideslip" ? YawChannel::kSideslip : yaw == "turn_rate" ? YawChannel::kTurnRate : YawChannel::kFaithful;
  c.errors.c = node.get_double("c", 0.0, 1.5707963267948966 - 1e-9);
  const ConfigNode g = node.at("gains");
  g.allow_keys({"k_z", "k_psi", "k_xi", "k1", "k2", "k3"});
  c.gains = {g.get_positive("k_z"), g.get_positive("k_psi"), g.get_positive("k_xi"),
             g.get_positive("k1"),  g.get_positive("k2"),    g.get_positive("k3")};
  g.finish();
  if (c.yaw == YawChannel::kSideslip) {
    const ConfigNode s = node.at("sideslip");
    s.allow_keys({"k_psi", "k_r", "k_v", "tau_r", "tau_v", "v_min"});
    c.sideslip = {s.get_positive("k_psi"), s.get_positive("k_r"),   s.get_positive("k_v"),
                  s.get_positive("tau_r"), s.get_positive("tau_v"), s.get_positive("v_min")};
    s.finish();
  } else if (node.has("sideslip")) {
    node.at("sideslip").fail("expected no sideslip gains with yaw: " + yaw);
  }
  if (c.yaw == YawChannel::kTurnRate) {
    const ConfigNode r = node.at("turn_rate");
    r.allow_keys({"k_psi", "heading_distance", "tail_budget", "v_min", "lookahead", "tail_filter"});
    c.turn_rate = {r.get_positive("k_psi"),        r.get_positive("heading_distance"),
                   r.get_double("tail_budget", 1e-6, 1.0), r.get_positive("v_min"),
                   r.get_non_negative("lookahead"), r.get_non_negative("tail_filter")};
    r.finish();
  } else if (node.has("turn_rate")) {
    node.at("turn_rate").fail("expected no turn_rate gains with yaw: " + yaw);
  }
  if (node.has("integral")) {
    const ConfigNode n = node.at("integral");
    n.allow_keys({"depth", "depth_max", "cross_track", "cross_max", "v_min"});
    IntegralGains& ig = c.integral;
    ig.depth = n.get_non_negative("depth");
    ig.depth_max = n.get_positive("depth_max");
    ig.cross_track = n.get_non_negative("cross_track");
    ig.cross_max = n.get_positive("cross_max");
    ig.v_min = n.get_positive("v_min");
    if (!(ig.depth < c.gains.k1 * c.gains.k_z))
      n.at("depth").fail("expected a depth integral gain below k1 * k_z = " + std::to_string(c.gains.k1 * c.gains.k_z) +
                         " (the depth error dynamics are Hurwitz only then)");
    if (ig.cross_track > 0.0 && c.yaw != YawChannel::kTurnRate)
      n.at("cross_track").fail("expected cross_track: 0 with yaw: " + yaw + " (it acts through the turn-rate channel)");
    n.finish();
  }
  if (node.has("glide_path")) {
    const ConfigNode n = node.at("glide_path");
    n.allow_keys({"k_t", "k_i", "max_ratio", "fold_margin", "depth_allowance", "depth_return", "min_depth"});
    GlidePathGains& gp = c.glide_path;
    gp.k_t = n.get_non_negative("k_t");
    gp.k_i = n.get_non_negative("k_i");
    gp.max_ratio = n.get_double("max_ratio", 1e-6, 0.99);
    gp.fold_margin = n.get_double("fold_margin", 0.0, 10.0);
    if (n.has("depth_allowance")) gp.depth_allowance = n.get_non_negative("depth_allowance");
    if (n.has("depth_return")) gp.depth_return = n.get_double("depth_return", 1e-3, 1e6);
    if (n.has("min_depth")) gp.min_depth = n.get_double("min_depth", -1e4, 1e4);
    n.finish();
  }
  if (node.has("current_observer")) {
    const ConfigNode n = node.at("current_observer");
    n.allow_keys({"time_constant", "max_speed"});
    c.current_observer.time_constant = n.get_non_negative("time_constant");
    if (n.has("max_speed")) c.current_observer.max_speed = n.get_positive("max_speed");
    if (c.current_observer.active() && c.yaw != YawChannel::kTurnRate)
      n.at("time_constant").fail("expected time_constant: 0 with yaw: " + yaw + " (the observer steers the turn-rate channel)");
    n.finish();
  }
  read_regularisation(node, c.errors);
  c.limits = limits;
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
  if (spec.type == ControllerSpec::Type::kPid) return std::make_unique<PidController>(spec.pid);
  return std::make_unique<BacksteppingController>(model, spec.backstepping);
}

}  // namespace glidetrack
