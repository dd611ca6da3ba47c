// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/identification/identification_config.h"

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "glidetrack/identification/parameter_choice.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/util/format.h"

namespace glidetrack {

namespace {

// An optional integer in [lo, hi], range-checked before any narrowing to int.
long read_int(const ConfigNode& node, const std::string& key, long fallback, long lo, long hi) {
  return node.has(key) ? node.get_int(key, lo, hi) : fallback;
}

constexpr long kMaxLong = std::numeric_limits<long>::max();
constexpr double kMinReplayStep = 1e-5;  // [s], replay.max_step

double read_non_negative(const ConfigNode& node, const std::string& key, double fallback) {
  return node.has(key) ? node.get_non_negative(key) : fallback;
}

double read_positive(const ConfigNode& node, const std::string& key, double fallback) {
  return node.has(key) ? node.get_positive(key) : fallback;
}

void require_map(const ConfigNode& node, const std::string& what) {
  if (!node.is_map()) node.fail("expected " + what + ", got " + node.describe());
}

std::vector<ParameterChoice> read_parameters(const ConfigNode& node, const VehicleParams& start,
                                             const std::string& vehicle_file) {
  require_map(node, "a map of parameter name -> {min, max}");
  std::vector<ParameterChoice> out;
  for (const std::string& name : node.keys()) {
    const ConfigNode p = node.at(name);
    ParameterChoice c;
    c.name = name;
    try {
      c.index = vehicle_parameter_index(name);
    } catch (const std::invalid_argument& e) {
      p.fail(std::string("expected an identifiable parameter name: ") + e.what());
    }
    require_map(p, "a range {min, max}");
    p.allow_keys({"min", "max"});
    c.min = p.get_double("min");
    c.max = p.get_double("max");
    p.finish();
    if (!(c.min < c.max))
      p.fail("expected a range whose min is below its max, got min = " + significant(c.min, 9, kInMessage) +
             ", max = " + significant(c.max, 9, kInMessage));
    const VehicleParameterInfo& info = identifiable_parameters()[static_cast<std::size_t>(c.index)];
    // A field that does not enter this vehicle's equations would only add a flat direction.
    if (!describes(info, start.mass_model))
      p.fail("expected a parameter of " + vehicle_file + ", a " +
             (start.mass_model == MassModel::kRigidBody ? "rigid-body" : "lumped") + " vehicle: " + name +
             " belongs to the " +
             (info.scope == ParameterScope::kLumped ? "lumped model (mass_model: lumped)"
                                                    : "rigid-body model (mass_model: rigid_body)"));
    if (!acts_on(info, start))
      p.fail("expected a parameter that acts on " + vehicle_file + ": " + name +
             " multiplies the tail angle, and the vehicle has no tail");
    if (info.must_be_positive && !(c.min > 0.0))
      p.at("min").fail(std::string("expected min > 0: ") + name + " must stay positive, got " +
                       significant(c.min, 9, kInMessage));
    if (info.must_be_non_negative && c.min < 0.0)
      p.at("min").fail(std::string("expected min >= 0: ") + name + " cannot be negative, got " +
                       significant(c.min, 9, kInMessage));
    const double v = vehicle_parameter(start, c.index);
    if (!(v >= c.min && v <= c.max))
      p.fail("expected a range that contains the start value " + significant(v, 9, kInMessage) + " of " + vehicle_file +
             ", got [" + significant(c.min, 9, kInMessage) + ", " + significant(c.max, 9, kInMessage) + "]");
    out.push_back(c);
  }
  if (out.empty()) node.fail("expected at least one parameter to identify, got none");
  return out;
}

SensorNoise read_noise(const ConfigNode& node) {
  require_map(node, "a map {position, orientation, angular_rate}");
  node.allow_keys({"position", "orientation", "angular_rate"});
  SensorNoise n;
  n.position = read_non_negative(node, "position", n.position);
  n.orientation = read_non_negative(node, "orientation", n.orientation);
  n.angular_rate = read_non_negative(node, "angular_rate", n.angular_rate);
  node.finish();
  return n;
}

LogSource read_log(const ConfigNode& node) {
  require_map(node, "a map {name, file | synthetic, holdout}");
  node.allow_keys({"name", "file", "synthetic", "holdout"});
  LogSource s;
  s.name = node.get_string("name");
  if (s.name.empty() || s.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-") !=
                            std::string::npos)
    node.at("name").fail("expected a name of letters, digits, '_' and '-' (it names output files), got '" + s.name + "'");
  s.holdout = node.get_bool_or("holdout", false);
  const bool file = node.has("file"), synthetic = node.has("synthetic");
  if (file == synthetic) node.fail("expected exactly one of 'file' and 'synthetic'");
  if (file) {
    s.file = node.get_file("file");
  } else {
    const ConfigNode syn = node.at("synthetic");
    require_map(syn, "a map {scenario, seed, noise, body_velocity}");
    syn.allow_keys({"scenario", "seed", "noise", "body_velocity"});
    s.scenario = load_scenario_file(syn.get_file("scenario"));
    s.synthetic.seed = static_cast<std::uint64_t>(read_int(syn, "seed", 1, 0, kMaxLong));
    if (syn.has("noise")) s.synthetic.noise = read_noise(syn.at("noise"));
    s.synthetic.body_velocity = syn.get_bool_or("body_velocity", false);
    syn.finish();
  }
  node.finish();
  return s;
}

}  // namespace

IdentificationConfig load_identification_config(const std::string& path) {
  const ConfigNode root = ConfigNode::load_file(path);
  require_map(root, "a map");
  root.allow_keys(
      {"vehicle", "truth_vehicle", "parameters", "logs", "cost", "replay", "pso", "refinement", "identifiability"});
  IdentificationConfig c;
  c.file = path;
  c.vehicle_file = root.get_file("vehicle");
  c.start = load_vehicle_file(c.vehicle_file);
  if (root.has("truth_vehicle")) {
    c.truth_vehicle_file = root.get_file("truth_vehicle");
    c.truth = load_vehicle_file(c.truth_vehicle_file);
    // The truth columns compare field by field, so both must be the same kind of vehicle.
    const auto kind = [](const VehicleParams& v) {
      return std::string(v.mass_model == MassModel::kRigidBody ? "a rigid body" : "a lumped vehicle") +
             (v.actuators.delta.used ? " with a tail" : "") + (v.actuators.gamma.used ? " with a rolling mass" : "");
    };
    if (kind(*c.truth) != kind(c.start))
      root.at("truth_vehicle")
          .fail("expected a vehicle of the start vehicle's kind (" + kind(c.start) + ", " + c.vehicle_file +
                "), got " + kind(*c.truth));
  }
  c.parameters = read_parameters(root.at("parameters"), c.start, c.vehicle_file);

  const ConfigNode logs = root.at("logs");
  if (!logs.is_sequence()) logs.fail("expected a sequence of logs, got " + logs.describe());
  std::set<std::string> names;
  bool any_fit = false;
  for (const ConfigNode& e : logs.elements()) {
    LogSource s = read_log(e);
    if (!names.insert(s.name).second) e.at("name").fail("expected a unique log name, got '" + s.name + "' twice");
    any_fit = any_fit || !s.holdout;
    c.logs.push_back(std::move(s));
  }
  if (!any_fit) logs.fail("expected at least one log that is not a holdout");

  if (root.has("cost")) {
    const ConfigNode cost = root.at("cost");
    require_map(cost, "a map {weights}");
    cost.allow_keys({"weights"});
    const ConfigNode w = cost.at("weights");
    require_map(w, "a map {position, orientation, angular_velocity}");
    w.allow_keys({"position", "orientation", "angular_velocity"});
    c.weights.position = read_non_negative(w, "position", c.weights.position);
    c.weights.orientation = read_non_negative(w, "orientation", c.weights.orientation);
    c.weights.angular_velocity = read_non_negative(w, "angular_velocity", c.weights.angular_velocity);
    if (c.weights.position == 0.0 && c.weights.orientation == 0.0 && c.weights.angular_velocity == 0.0)
      w.fail("expected at least one weight > 0, got all 0");
    w.finish();
    cost.finish();
  }
  if (root.has("replay")) {
    const ConfigNode r = root.at("replay");
    require_map(r, "a map of replay settings");
    r.allow_keys({"max_step", "input_hold", "initial_state", "initial_window", "initial_fit_degree",
                  "estimate_initial_pose"});
    // At least 1e-5 s: each sample interval is split into steps of at most max_step, and a
    // step of 1e-9 s asks 10^8 of them per 0.1 s of log (docs/reliability.md, "Limits").
    if (r.has("max_step")) c.replay.max_step = r.get_double("max_step", kMinReplayStep, 10.0);
    if (r.has("input_hold"))
      c.replay.hold = r.get_choice("input_hold", {"sample", "midpoint"}) == "sample" ? InputHold::kSample
                                                                                   : InputHold::kMidpoint;
    if (r.has("initial_state"))
      c.replay.initial.source = r.get_choice("initial_state", {"measured", "steady_glide"}) == "measured"
                                    ? InitialStateSource::kMeasured
                                    : InitialStateSource::kSteadyGlide;
    c.replay.initial.window = read_non_negative(r, "initial_window", c.replay.initial.window);
    if (r.has("initial_fit_degree")) {
      const long d = r.get_int("initial_fit_degree");
      if (d != 1 && d != 2) r.at("initial_fit_degree").fail("expected 1 or 2, got " + std::to_string(d));
      c.replay.initial.degree = static_cast<int>(d);
    }
    c.replay.estimate_initial_pose = r.get_bool_or("estimate_initial_pose", c.replay.estimate_initial_pose);
    r.finish();
  }
  if (root.has("pso")) {
    const ConfigNode p = root.at("pso");
    require_map(p, "a map of swarm settings");
    p.allow_keys({"particles", "max_iterations", "stagnation_iterations", "stagnation_tolerance", "seed", "threads",
                  "inertia", "cognitive", "social"});
    PsoSettings& s = c.pso;
    s.particles = static_cast<int>(read_int(p, "particles", s.particles, 2, kMaxParticles));
    s.max_iterations = static_cast<int>(read_int(p, "max_iterations", s.max_iterations, 0, kMaxPsoIterations));
    s.stagnation_iterations =
        static_cast<int>(read_int(p, "stagnation_iterations", s.stagnation_iterations, 0, kMaxPsoIterations));
    s.stagnation_tolerance = read_non_negative(p, "stagnation_tolerance", s.stagnation_tolerance);
    s.seed = static_cast<std::uint64_t>(read_int(p, "seed", static_cast<long>(s.seed), 0, kMaxLong));
    s.threads = static_cast<int>(read_int(p, "threads", s.threads, 0, kMaxThreads));
    s.inertia = read_non_negative(p, "inertia", s.inertia);
    s.cognitive = read_non_negative(p, "cognitive", s.cognitive);
    s.social = read_non_negative(p, "social", s.social);
    p.finish();
  }
  if (root.has("refinement")) {
    const ConfigNode f = root.at("refinement");
    require_map(f, "a map {max_iterations, relative_tolerance}");
    f.allow_keys({"max_iterations", "relative_tolerance"});
    c.refinement.max_iterations =
        static_cast<int>(read_int(f, "max_iterations", c.refinement.max_iterations, 0, kMaxPsoIterations));
    c.refinement.relative_tolerance = read_non_negative(f, "relative_tolerance", c.refinement.relative_tolerance);
    f.finish();
  }
  if (root.has("identifiability")) {
    const ConfigNode i = root.at("identifiability");
    require_map(i, "a map {well_determined_rel_se, sensitivity_change, residual_variance}");
    i.allow_keys({"well_determined_rel_se", "sensitivity_change", "residual_variance"});
    c.identifiability.well_determined_rel_se =
        read_positive(i, "well_determined_rel_se", c.identifiability.well_determined_rel_se);
    // Absent: estimated from the residuals (the struct's 0).
    c.identifiability.residual_variance = read_positive(i, "residual_variance", c.identifiability.residual_variance);
    if (i.has("sensitivity_change"))
      c.identifiability.sensitivity_change = i.get_double("sensitivity_change", 1e-6, 0.5);
    i.finish();
  }
  root.finish();
  return c;
}

LogRequirements log_requirements(const IdentificationConfig& config) {
  LogRequirements req;
  req.position = config.weights.position > 0.0;
  req.angular_velocity = config.weights.angular_velocity > 0.0;
  req.delta = config.start.actuators.delta.used;
  req.gamma = config.start.actuators.gamma.used;
  return req;
}

}  // namespace glidetrack
