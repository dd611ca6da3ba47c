// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/mission_file.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <regex>
#include <stdexcept>

#include "glidetrack/io/value_bounds.h"
#include "glidetrack/control/controller_config.h"
#include "glidetrack/io/param_reader.h"
#include "glidetrack/io/scenario_file.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/simulation/study.h"
#include "glidetrack/util/constants.h"
#include "glidetrack/util/format.h"

namespace glidetrack {

namespace {

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

ConfigNode guidance_map(const ConfigNode& root) {
  const ConfigNode all = root.at("guidance", "a map of named guidance laws");
  if (!all.is_map()) all.fail("expected a map of named guidance laws, got " + all.describe());
  return all;
}

// The backstepping preset that a tracking law's `preset` names.
BacksteppingConfig read_preset(const ConfigNode& preset, const std::optional<ConfigNode>& presets,
                               const std::string& presets_file, const ActuatorLimits& limits) {
  if (!presets)
    preset.fail(
        "expected a file of controller presets at the top-level key `controllers` to take the preset from, "
        "got none");
  const std::string name = preset.as_string();
  std::vector<std::string> known;
  if (presets->has("controllers") && presets->at("controllers").is_map()) known = presets->at("controllers").keys();
  if (std::find(known.begin(), known.end(), name) == known.end())
    preset.fail("expected a controller preset of " + presets_file + " (" + join(known) + "), got '" + name + "'");
  const ControllerSpec spec = read_controller_presets(*presets, {name}, limits).front();
  if (spec.type != ControllerSpec::Type::kBackstepping)
    preset.fail(
        "expected a preset of type backstepping (path_parameter and tracking fly the proposed controller), "
        "got '" +
        name + "', which is not");
  return spec.backstepping;
}

}  // namespace

std::vector<std::string> guidance_law_names(const ConfigNode& root) { return guidance_map(root).keys(); }

std::vector<PathFollowerConfig> read_guidance_file(const ConfigNode& root, const std::vector<std::string>& names,
                                                   const ActuatorLimits& limits) {
  root.allow_keys({"kind", "description", "controllers", "guidance"});
  root.get_choice("kind", {"guidance"});
  root.get_string_or("description", "");
  std::optional<ConfigNode> presets;
  std::string presets_file;
  if (root.has("controllers")) {
    presets_file = root.get_file("controllers");
    presets = ConfigNode::load_file(presets_file);
  }
  const ConfigNode all = guidance_map(root);
  std::vector<PathFollowerConfig> laws;
  for (const std::string& key : all.keys()) {
    const ConfigNode n = all.at(key);
    require_folder_name(n, key, "a guidance law name");
    if (!n.is_map()) n.fail("expected a map {law, ...}, got " + n.describe());
    PathFollowerConfig c;
    c.name = key;
    // Every block as the schema declares it, each only with the laws that read it.
    read_params(n, c, {"preset"});
    const bool tracks = c.law == GuidanceLaw::kPathParameter || c.law == GuidanceLaw::kTracking;
    if (tracks)
      c.controller = read_preset(n.at("preset", "the name of a backstepping preset of the controllers file"), presets,
                                 presets_file, limits);
    else if (n.has("preset"))
      n.at("preset").fail("expected no preset (it is read only with law: path_parameter or tracking)");
    laws.push_back(c);
  }
  if (laws.empty()) all.fail("expected at least one guidance law, got none");
  root.finish();
  if (names.empty()) return laws;
  std::vector<PathFollowerConfig> out;
  for (const std::string& name : names) {
    const auto it = std::find_if(laws.begin(), laws.end(), [&](const PathFollowerConfig& c) { return c.name == name; });
    if (it == laws.end())
      all.fail("expected a guidance law named '" + name + "' (the file has " + join(all.keys()) + ")");
    out.push_back(*it);
  }
  return out;
}

namespace {

// The nodes of a mission file that a problem found later is reported at.
struct MissionNodes {
  ConfigNode mission;
  ConfigNode time_limit;
  ConfigNode waypoints;
  std::vector<ConfigNode> rows;
  ConfigNode depth;
  std::optional<ConfigNode> band;  // the yo-yo's min, max and glide_angle (the loiter's after 3-D waypoints)
  ConfigNode switching;
  std::optional<ConfigNode> loiter;
};

void read_band(const ConfigNode& band, Mission& m) {
  if (!band.is_map()) band.fail("expected a map {min, max, glide_angle} [m, m, rad], got " + band.describe());
  band.allow_keys({"min", "max", "glide_angle"});
  m.depth_min = band.get_double("min");
  m.depth_max = band.get_double("max");
  m.glide_angle = band.get_double("glide_angle");
}

// A problem validate(Mission) found (its message without "mission: "), at the key that set it.
[[noreturn]] void fail_mission(const MissionNodes& n, const Mission& m, const std::string& what) {
  std::smatch k;
  auto index = [&] { return std::stoul(k[1].str()); };
  const std::regex leg_length("^leg ([0-9]+) is .* not longer than the switch radius");
  const std::regex no_length("^leg ([0-9]+) has no horizontal length");
  const std::regex above("^waypoint ([0-9]+) is above the surface");
  if (std::regex_search(what, k, leg_length) && index() + 1 < n.rows.size())
    n.rows[index() + 1].fail("expected a leg longer than mission.switching.radius = " +
                             significant(m.switch_radius, 6, kInMessage) + " m, got: " + what);
  if (std::regex_search(what, k, no_length) && index() + 1 < n.rows.size())
    n.rows[index() + 1].fail("expected a waypoint apart from " + n.rows[index()].path() +
                             " in x or y, got the same x and y (" + what + ")");
  if (std::regex_search(what, k, above) && index() < n.rows.size()) {
    const ConfigNode z = n.rows[index()].elements()[2];
    z.fail("expected a depth z >= 0 [m] (z is down, 0 at the surface), got " + z.describe());
  }
  if (what.rfind("expected at least 2 waypoints", 0) == 0) n.waypoints.fail(what);
  if (what.rfind("expected a speed", 0) == 0) n.mission.at("speed").fail(what + " [m/s]");
  if (what.rfind("expected a switch radius", 0) == 0) n.switching.at("radius").fail(what + " [m]");
  if (what.rfind("a yo-yo needs", 0) == 0 && n.band) {
    const ConfigNode& b = *n.band;
    if (!(m.glide_angle > 0.0 && m.glide_angle < 0.5 * kPi))
      b.at("glide_angle").fail("expected a glide angle in (0, pi/2) [rad], got " + b.at("glide_angle").describe());
    if (!(m.depth_min >= 0.0)) b.at("min").fail("expected a depth >= 0 [m], got " + b.at("min").describe());
    b.at("max").fail("expected a depth greater than min = " + significant(m.depth_min, 6, kInMessage) + " m, got " +
                     b.at("max").describe());
  }
  if (what.rfind("expected a time limit", 0) == 0) n.time_limit.fail(what + " [s]");
  if (what.rfind("expected a progress window", 0) == 0 && n.mission.has("progress_window"))
    n.mission.at("progress_window").fail(what + " [s]");
  if (n.loiter && what.find("loiter") != std::string::npos)
    n.loiter->fail("expected a loiter that can be flown, got: " + what);
  n.mission.fail("expected a mission that validate() accepts, got: " + what);
}

// A glide the schedule cannot find, at the key that asked for it: "the yo-yo: ..." at the band's
// glide angle, "leg k: ..." at the waypoint that ends the 3-D leg.
[[noreturn]] void fail_glide(const MissionNodes& n, const std::string& what) {
  const std::string expectation =
      "expected glides the vehicle can fly within its actuator ranges at mission.speed, got: ";
  std::smatch k;
  if (what.rfind("the yo-yo", 0) == 0 && n.band) n.band->at("glide_angle").fail(expectation + what);
  if (std::regex_search(what, k, std::regex("^leg ([0-9]+):"))) {
    const std::size_t leg = std::stoul(k[1].str());
    if (leg + 1 < n.rows.size()) n.rows[leg + 1].fail(expectation + what);
  }
  n.mission.at("speed").fail(expectation + what);
}

Mission read_mission(const ConfigNode& root, const ConfigNode& node, double time_limit, MissionNodes& n) {
  Mission m;
  m.name = std::filesystem::path(root.file()).stem().string();
  m.speed = node.get_double("speed");
  m.time_limit = time_limit;
  m.progress_window = node.get_double_or("progress_window", 0.0);

  const char* const row_forms = "a sequence of rows [x, y] or [x, y, z] [m]";
  n.waypoints = node.at("waypoints", row_forms);
  if (!n.waypoints.is_sequence())
    n.waypoints.fail(std::string("expected ") + row_forms + ", got " + n.waypoints.describe());
  n.rows = n.waypoints.elements();
  std::size_t width = 0;
  for (std::size_t i = 0; i < n.rows.size(); ++i) {
    const ConfigNode& r = n.rows[i];
    const std::size_t w = r.is_sequence() ? r.elements().size() : 0;
    if (i == 0 && w != 2 && w != 3) r.fail("expected a row [x, y] or [x, y, z] [m], got " + r.describe());
    if (i == 0) width = w;
    if (w != width)
      r.fail("expected a row of " + std::to_string(width) + " numbers " + (width == 2 ? "[x, y]" : "[x, y, z]") +
             " as mission.waypoints[0] (every row alike), got " + r.describe());
    const std::vector<ConfigNode> e = r.elements();
    m.waypoints.emplace_back(e[0].as_double(), e[1].as_double(), width == 3 ? e[2].as_double() : 0.0);
  }

  const char* const depth_forms = "waypoints or a map {yoyo: {min, max, glide_angle}}";
  n.depth = node.at("depth", depth_forms);
  if (n.depth.is_map()) {
    n.depth.allow_keys({"yoyo"});
    if (width == 3)
      n.depth.fail(
          "expected depth: waypoints with rows [x, y, z] (a yo-yo sets the depth itself, from rows [x, y]), "
          "got a map");
    m.depth = MissionDepth::kYoyo;
    n.band = n.depth.at("yoyo", "a map {min, max, glide_angle}");
    read_band(*n.band, m);
  } else if (n.depth.is_scalar() && n.depth.as_string() == "waypoints") {
    if (width != 3)
      n.depth.fail(
          "expected depth: {yoyo: {min, max, glide_angle}} with rows [x, y] (depth: waypoints takes the "
          "depths of rows [x, y, z]), got 'waypoints'");
    m.depth = MissionDepth::kWaypoints;
  } else {
    n.depth.fail(std::string("expected ") + depth_forms + ", got " + n.depth.describe());
  }

  n.switching = node.at("switching", "a map {rule, radius}");
  if (!n.switching.is_map()) n.switching.fail("expected a map {rule, radius}, got " + n.switching.describe());
  n.switching.allow_keys({"rule", "radius"});
  m.switching = n.switching.get_choice("rule", {"radius", "normal_plane"}) == "radius" ? SwitchRule::kRadius
                                                                                       : SwitchRule::kNormalPlane;
  m.switch_radius = n.switching.get_double("radius");

  if (node.has("loiter")) {
    n.loiter = node.at("loiter");
    const ConfigNode& lo = *n.loiter;
    if (!lo.is_map()) lo.fail("expected a map {radius, duration}, got " + lo.describe());
    lo.allow_keys({"radius", "duration", "yoyo"});
    m.loiter_radius = lo.get_double("radius");
    if (!(m.loiter_radius > 0.0))
      lo.at("radius").fail("expected a loiter radius > 0 [m] (leave out loiter for none), got " +
                           lo.at("radius").describe());
    m.loiter_duration = lo.get_double("duration");
    if (!(m.loiter_duration > 0.0))
      lo.at("duration").fail("expected a loiter duration > 0 [s], got " + lo.at("duration").describe());
    if (m.depth == MissionDepth::kWaypoints) {
      // After 3-D waypoints the loiter yo-yos in a band of its own.
      n.band = lo.at("yoyo", "a map {min, max, glide_angle}: the band the loiter yo-yos in after depth: waypoints");
      read_band(*n.band, m);
    } else if (lo.has("yoyo")) {
      lo.at("yoyo").fail(
          "expected no yoyo: the loiter yo-yos in mission.depth.yoyo's band (it takes a band of its "
          "own only after depth: waypoints)");
    }
  }
  try {
    validate(m);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    fail_mission(n, m, what.rfind("mission: ", 0) == 0 ? what.substr(9) : what);
  }
  return m;
}

Vector12 read_start(const ConfigNode& st) {
  if (!st.is_map()) st.fail("expected a map {x, y, z, psi, speed}, got " + st.describe());
  st.allow_keys({"x", "y", "z", "psi", "speed"});
  Vector12 x0 = Vector12::Zero();
  x0[kX] = st.get_bounded("x", kMaxDistance, "m");
  x0[kY] = st.get_bounded("y", kMaxDistance, "m");
  x0[kZ] = st.get_non_negative("z");
  if (!(x0[kZ] <= kMaxDistance)) st.at("z").fail("expected a depth of at most " + shortest_decimal(kMaxDistance) + " m, got " + st.at("z").describe());
  x0[kPsi] = st.get_double("psi", -kPi, kPi);
  x0[kV1] = st.get_non_negative("speed");
  if (!(x0[kV1] <= kMaxSpeed)) st.at("speed").fail("expected a speed of at most " + shortest_decimal(kMaxSpeed) + " m/s, got " + st.at("speed").describe());
  return x0;
}

CurrentModel read_current(const ConfigNode& c, const SimulationSettings& sim) {
  if (!c.is_map()) c.fail("expected a map {velocity, shear}, got " + c.describe());
  c.allow_keys({"velocity", "shear"});
  const Eigen::Vector3d velocity = c.get_vector3("velocity", kMaxCurrentSpeed, "m/s");
  const Eigen::Vector3d shear =
      c.has("shear") ? c.get_vector3("shear", kMaxCurrentSpeed, "(m/s)/m") : Eigen::Vector3d::Zero();
  const CurrentModel model = CurrentModel::sheared(velocity, shear);
  if (model.kind != CurrentModel::Kind::kNone && sim.integrator != IntegratorKind::kRk4)
    c.fail("expected no current with integration.method dopri5 (a water current needs rk4)");
  return model;
}

// The laws the file names: each once, each a law of the guidance file (checked at this file's key).
std::vector<std::string> read_law_names(const ConfigNode& list, const std::vector<std::string>& known,
                                        const std::string& guidance_file) {
  if (!list.is_sequence()) list.fail("expected a sequence of law names, got " + list.describe());
  const std::vector<ConfigNode> elements = list.elements();
  if (elements.empty()) list.fail("expected at least one law name, got an empty sequence");
  std::vector<std::string> names;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const std::string name = elements[i].as_string();
    for (std::size_t j = 0; j < i; ++j)
      if (names[j] == name)
        elements[i].fail("expected each law once, got '" + name + "' again (first at " + elements[j].path() + ")");
    if (std::find(known.begin(), known.end(), name) == known.end())
      elements[i].fail("expected a guidance law of " + guidance_file + " (" + join(known) + "), got '" + name + "'");
    names.push_back(name);
  }
  return names;
}

}  // namespace

MissionFile read_mission_file(const ConfigNode& root) {
  root.allow_keys({"description", "vehicle", "guidance", "laws", "integration", "control_period", "control_rate",
                   "actuator_limits", "start", "current", "mission"});
  MissionFile f;
  f.file = root.file();
  f.description = root.get_string_or("description", "");
  f.vehicle_file = root.get_file("vehicle");
  f.vehicle = load_vehicle_file(f.vehicle_file);

  const ConfigNode node = root.at("mission", "a map {speed, waypoints, depth, switching, time_limit, ...}");
  if (!node.is_map())
    node.fail("expected a map {speed, waypoints, depth, switching, time_limit, ...}, got " + node.describe());
  node.allow_keys({"speed", "waypoints", "depth", "switching", "loiter", "time_limit", "progress_window"});
  MissionNodes n{node, node.at("time_limit", "a positive number [s]"), node, {}, node, {}, node, {}};
  f.sim = read_simulation_settings(root, f.vehicle.actuators, n.time_limit);

  f.guidance_file = root.get_file("guidance");
  const ConfigNode guidance = ConfigNode::load_file(f.guidance_file);
  std::vector<std::string> names;
  if (root.has("laws")) names = read_law_names(root.at("laws"), guidance_law_names(guidance), f.guidance_file);
  f.guidance_laws = read_guidance_file(guidance, {}, f.sim.limits);
  f.laws = names.empty() ? f.guidance_laws : std::vector<PathFollowerConfig>{};
  for (const std::string& name : names)
    for (const PathFollowerConfig& c : f.guidance_laws)
      if (c.name == name) f.laws.push_back(c);

  f.x0 = read_start(root.at("start", "a map {x, y, z, psi, speed}"));
  if (root.has("current")) f.current = read_current(root.at("current"), f.sim);
  f.mission = read_mission(root, node, f.sim.duration, n);
  root.finish();

  // What the vehicle cannot fly is refused here, at the key that asks for it, not in the run.
  const GliderModel model(f.vehicle);
  const MissionPath path(f.mission, f.x0[kZ]);
  try {
    const GlideSchedule glides(model, path, f.sim.limits);
  } catch (const std::invalid_argument& e) {
    fail_glide(n, e.what());
  }
  for (const PathFollowerConfig& law : f.guidance_laws) {
    try {
      const PathFollower follower(model, path, law, f.sim.limits);
    } catch (const std::invalid_argument& e) {
      guidance_map(guidance).at(law.name).fail(std::string("expected a law that can fly ") + f.file +
                                               ", got: " + e.what());
    }
  }
  return f;
}

MissionFile load_mission_file(const std::string& path) { return read_mission_file(ConfigNode::load_file(path)); }

}  // namespace glidetrack
