// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/io/scenario_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "glidetrack/io/value_bounds.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/model/steady_glide.h"
#include "glidetrack/util/constants.h"
#include "glidetrack/util/format.h"

namespace glidetrack {

namespace {

constexpr double kHalfPi = kPi / 2;
constexpr const char* kSettingsKeys[] = {"duration", "integration", "control_period", "control_rate",
                                         "actuator_limits"};

ChannelLimits read_channel(const ConfigNode& node, const ChannelLimits& base, const char* unit) {
  if (!node.is_map()) node.fail("expected a map {min, max, rate}, got " + node.describe());
  node.allow_keys({"min", "max", "rate"});
  ChannelLimits c = base;
  c.min = node.get_double_or("min", base.min);
  c.max = node.get_double_or("max", base.max);
  if (node.has("rate")) c.rate = node.get_positive("rate");
  if (!(c.min < c.max)) {
    const ConfigNode& at = node.has("max") ? node.at("max") : node.at("min");
    at.fail("expected min < max, got min = " + significant(c.min, 6, kInMessage) + " " + unit +
            ", max = " + significant(c.max, 6, kInMessage) + " " + unit);
  }
  node.finish();
  return c;
}

// Checks that an actuator position lies in its channel's range, at the key that set it.
void require_in_range(const ConfigNode& at, double v, const ChannelLimits& c, const char* channel,
                      const char* unit) {
  if (v < c.min || v > c.max)
    at.fail(std::string("expected a value within the ") + channel + " actuator range [" +
            significant(c.min, 6, kInMessage) + ", " + significant(c.max, 6, kInMessage) + "] " + unit + ", got " +
            at.describe());
}

}  // namespace

ActuatorLimits read_actuator_limits(const ConfigNode& node, const ActuatorLimits& base) {
  if (!node.is_map()) node.fail("expected a map of channels (m0, rp1, delta, gamma), got " + node.describe());
  node.allow_keys({"m0", "rp1", "delta", "gamma"});
  ActuatorLimits l = base;
  const std::pair<const char*, ChannelLimits ActuatorLimits::*> channels[] = {
      {"m0", &ActuatorLimits::m0}, {"rp1", &ActuatorLimits::rp1}, {"delta", &ActuatorLimits::delta},
      {"gamma", &ActuatorLimits::gamma}};
  const char* const units[] = {"kg", "m", "rad", "rad"};
  for (int i = 0; i < 4; ++i) {
    const auto& [key, member] = channels[i];
    if (!node.has(key)) continue;
    if (!(base.*member).used)
      node.at(key).fail(std::string("expected limits only for the vehicle's actuators: it has no ") + key);
    l.*member = read_channel(node.at(key), base.*member, units[i]);
  }
  node.finish();
  return l;
}

namespace {

// The settings of `node`, with the run length `duration` [s] read already from the node
// `duration_at`, which the messages call `duration_name`.
SimulationSettings read_settings(const ConfigNode& node, const ActuatorLimits& vehicle_actuators, double duration,
                                 const ConfigNode& duration_at, const std::string& duration_name) {
  SimulationSettings s;
  s.limits = vehicle_actuators;
  s.duration = duration;

  const ConfigNode integ = node.at("integration");
  if (!integ.is_map()) integ.fail("expected a map {method, step}, got " + integ.describe());
  integ.allow_keys({"method", "step", "tolerances"});
  const std::string method =
      integ.get_choice("method", {integrator_name(IntegratorKind::kRk4), integrator_name(IntegratorKind::kDopri5)});
  s.integrator = method == integrator_name(IntegratorKind::kRk4) ? IntegratorKind::kRk4 : IntegratorKind::kDopri5;
  s.dt = integ.get_positive("step");
  if (integ.has("tolerances")) {
    const ConfigNode tol = integ.at("tolerances");
    if (s.integrator != IntegratorKind::kDopri5)
      tol.fail("expected tolerances only with method dopri5, got them with method " + method);
    if (!tol.is_map()) tol.fail("expected a map {abs, rel}, got " + tol.describe());
    tol.allow_keys({"abs", "rel"});
    // Below kMinDopri5Tolerance a double cannot hold the error estimate: the step collapses.
    if (tol.has("abs")) s.tolerances.abs = tol.get_double("abs", kMinDopri5Tolerance, 1.0);
    if (tol.has("rel")) s.tolerances.rel = tol.get_double("rel", kMinDopri5Tolerance, 1.0);
    tol.finish();
  }
  integ.finish();
  if (s.dt > s.duration) {
    const ConfigNode step = integ.at("step");
    step.fail("expected a step <= " + duration_name + " = " + significant(s.duration, 6, kInMessage) + " s, got " +
              step.describe());
  }

  const bool has_period = node.has("control_period");
  const bool has_rate = node.has("control_rate");
  if (has_period == has_rate) {
    if (has_period)
      node.at("control_rate").fail("expected either control_period or control_rate, got both");
    const std::string key = node.path().empty() ? "control_period" : node.path() + ".control_period";
    throw ConfigError(node.file(), node.line(), key,
                      "expected control_period [s] or control_rate [Hz] (required key), got neither");
  }
  const ConfigNode ctrl = has_period ? node.at("control_period") : node.at("control_rate");
  if (has_period) {
    s.control_period = node.get_positive("control_period");
  } else {
    s.control_period = 1.0 / node.get_positive("control_rate");
  }
  // Compared as doubles: a tiny (even subnormal) step makes the ratio huge or infinite.
  const double ratio = s.control_period / s.dt;
  if (!(ratio <= kMaxSubstepsPerControl + 0.5)) {
    const ConfigNode step = integ.at("step");
    step.fail("expected a step of at least control period / " + significant(kMaxSubstepsPerControl, 6, kInMessage) +
              " = " + significant(s.control_period / kMaxSubstepsPerControl, 6, kInMessage) + " s (at most " +
              significant(kMaxSubstepsPerControl, 6, kInMessage) + " steps per control period), got " +
              step.describe());
  }
  const double whole = std::round(ratio);
  if (whole < 1.0 || std::abs(ratio - whole) > 1e-9 * ratio)
    ctrl.fail(
        "expected a control period that is a whole multiple of integration.step = " + significant(s.dt, 6, kInMessage) +
        " s, got a period of " + significant(s.control_period, 6, kInMessage) + " s");
  if (s.control_period > s.duration)
    ctrl.fail("expected a control period <= " + duration_name + " = " + significant(s.duration, 6, kInMessage) +
              " s, got " + significant(s.control_period, 6, kInMessage) + " s");
  // The log ends exactly at `duration` only if the run is a whole number of control periods.
  const double periods = s.duration / s.control_period;
  if (!(periods <= kMaxControlPeriods + 0.5))
    duration_at.fail("expected at most " + significant(kMaxControlPeriods, 6, kInMessage) + " control periods (" +
                     duration_name + " <= " + significant(kMaxControlPeriods * s.control_period, 6, kInMessage) +
                     " s), got " + duration_at.describe() + " s");
  if (std::abs(periods - std::round(periods)) > 1e-9 * periods)
    duration_at.fail("expected a whole number of control periods (" + significant(s.control_period, 6, kInMessage) +
                     " s), got " + duration_at.describe() + " s");

  if (node.has("actuator_limits")) s.limits = read_actuator_limits(node.at("actuator_limits"), vehicle_actuators);
  // Every condition of validate() is checked above at its key; this keeps the two in step.
  try {
    validate(s);
  } catch (const std::invalid_argument& e) {
    node.fail(std::string("expected valid simulation settings, got: ") + e.what());
  }
  return s;
}

}  // namespace

SimulationSettings read_simulation_settings(const ConfigNode& node, const ActuatorLimits& vehicle_actuators) {
  for (const char* key : kSettingsKeys) node.has(key);  // known keys of the shared map
  const double duration = node.get_positive("duration");
  return read_settings(node, vehicle_actuators, duration, node.at("duration"), "duration");
}

SimulationSettings read_simulation_settings(const ConfigNode& node, const ActuatorLimits& vehicle_actuators,
                                            const ConfigNode& duration) {
  for (const char* key : kSettingsKeys)
    if (std::string(key) != "duration") node.has(key);  // known keys of the shared map
  const double T = duration.as_double();
  if (!(T > 0.0)) duration.fail("expected a positive number [s], got " + duration.describe());
  return read_settings(node, vehicle_actuators, T, duration, duration.path());
}

std::string input_keys(const ActuatorLimits& actuators) {
  std::string k = "m0, rp1";
  if (actuators.delta.used) k += ", delta";
  if (actuators.gamma.used) k += ", gamma";
  return k;
}

Input read_inputs(const ConfigNode& node, const ActuatorLimits& actuators, const std::vector<std::string>& others) {
  if (!node.is_map()) node.fail("expected a map {" + input_keys(actuators) + "}, got " + node.describe());
  std::vector<std::string> keys = others;
  for (const char* k : {"m0", "rp1", "delta", "gamma"}) keys.emplace_back(k);
  node.allow_keys(keys);
  // An input of an actuator the vehicle does not have is a mistake, not a value to ignore.
  if (!actuators.delta.used && node.has("delta"))
    node.at("delta").fail("expected no delta: the vehicle has no tail (its inputs are " + input_keys(actuators) + ")");
  if (!actuators.gamma.used && node.has("gamma"))
    node.at("gamma").fail("expected no gamma: the vehicle has no rolling mass (its inputs are " +
                          input_keys(actuators) + ")");
  Input u;
  u.m0 = node.get_double("m0");
  u.rp1 = node.get_double("rp1");
  if (actuators.delta.used) u.delta = node.get_double("delta");
  if (actuators.gamma.used) u.gamma = node.get_double("gamma");
  return u;
}

InitialCondition read_initial_state(const ConfigNode& node, const GliderModel& model) {
  if (!node.is_map()) node.fail("expected a map (steady_glide or an explicit state), got " + node.describe());
  node.allow_keys({"steady_glide", "position", "psi", "euler", "v_body", "w_body", "inputs"});
  InitialCondition ic;
  if (node.has("steady_glide")) {
    for (const char* key : {"euler", "v_body", "w_body", "inputs"}) {
      if (node.has(key))
        node.at(key).fail(std::string("expected either steady_glide or an explicit state, got steady_glide and ") + key);
    }
    const ConfigNode sg = node.at("steady_glide");
    if (!sg.is_map()) sg.fail("expected a map {m0, rp1}, got " + sg.describe());
    sg.allow_keys({"m0", "rp1"});
    const double m0 = sg.get_double("m0");
    const double rp1 = sg.get_double("rp1");
    sg.finish();
    const Eigen::Vector3d p =
        node.has("position") ? node.get_vector3("position", kMaxDistance, "m") : Eigen::Vector3d::Zero();
    const double psi = node.get_double_or("psi", 0.0);
    const SteadyGlideResult r = solve_steady_glide(model, m0, rp1);
    if (!r) sg.fail("expected inputs (m0, rp1) that have a steady glide, got none: " + r.reason);
    ic.x = r.glide->state(p, psi);
    ic.achieved = Input{m0, rp1, 0.0};
  } else {
    ic.x.segment<3>(0) = node.get_vector3("position", kMaxDistance, "m");
    const Eigen::Vector3d euler = node.get_vector3("euler");
    if (!(std::abs(euler[1]) < kHalfPi))
      node.at("euler").elements()[1].fail("expected a pitch theta with |theta| < pi/2 (Euler angles are singular there), got " +
                                          node.at("euler").elements()[1].describe());
    ic.x.segment<3>(3) = euler;
    ic.x.segment<3>(6) = node.get_vector3("v_body", kMaxBodyRate, "m/s");
    ic.x.segment<3>(9) = node.get_vector3("w_body", kMaxBodyRate, "rad/s");
    const ConfigNode u = node.at("inputs");
    ic.achieved = read_inputs(u, model.params().actuators);
    u.finish();
  }
  node.finish();
  return ic;
}

std::vector<ScheduleRow> read_input_schedule(const ConfigNode& node, const ActuatorLimits& actuators) {
  const std::string row_form = "{t, " + input_keys(actuators) + "}";
  if (!node.is_sequence()) node.fail("expected a sequence of rows " + row_form + ", got " + node.describe());
  const std::vector<ConfigNode> rows = node.elements();
  if (rows.empty()) node.fail("expected at least one row " + row_form + ", got an empty sequence");
  std::vector<ScheduleRow> out;
  out.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ConfigNode& r = rows[i];
    if (!r.is_map()) r.fail("expected a row " + row_form + ", got " + r.describe());
    ScheduleRow row;
    row.u = read_inputs(r, actuators, {"t"});
    row.t = r.get_double("t");
    if (i == 0 && row.t != 0.0) r.at("t").fail("expected 0 (the schedule starts at t = 0), got " + r.at("t").describe());
    if (i > 0 && !(row.t > out.back().t))
      r.at("t").fail("expected a time greater than " + rows[i - 1].path() +
                     ".t = " + significant(out.back().t, 6, kInMessage) + " s (times strictly increase), got " +
                     r.at("t").describe());
    r.finish();
    out.push_back(row);
  }
  return out;
}

Scenario read_scenario(const ConfigNode& root) {
  Scenario sc;
  root.allow_keys({"description", "vehicle", "duration", "integration", "control_period", "control_rate",
                   "actuator_limits", "initial_state", "inputs"});
  sc.file = root.file();
  sc.description = root.get_string_or("description", "");

  sc.vehicle_file = root.get_file("vehicle");
  sc.vehicle = load_vehicle_file(sc.vehicle_file);

  sc.settings = read_simulation_settings(root, sc.vehicle.actuators);
  const GliderModel model(sc.vehicle);
  const ConfigNode init = root.at("initial_state");
  sc.initial = read_initial_state(init, model);
  sc.inputs = read_input_schedule(root.at("inputs"), sc.vehicle.actuators);
  root.finish();

  // The actuators cannot start outside their range.
  const ActuatorLimits& lim = sc.settings.limits;
  if (init.has("steady_glide")) {
    const ConfigNode sg = init.at("steady_glide");
    require_in_range(sg.at("m0"), sc.initial.achieved.m0, lim.m0, "m0", "kg");
    require_in_range(sg.at("rp1"), sc.initial.achieved.rp1, lim.rp1, "rp1", "m");
  } else {
    const ConfigNode u = init.at("inputs");
    require_in_range(u.at("m0"), sc.initial.achieved.m0, lim.m0, "m0", "kg");
    require_in_range(u.at("rp1"), sc.initial.achieved.rp1, lim.rp1, "rp1", "m");
    if (lim.delta.used) require_in_range(u.at("delta"), sc.initial.achieved.delta, lim.delta, "delta", "rad");
    if (lim.gamma.used) require_in_range(u.at("gamma"), sc.initial.achieved.gamma, lim.gamma, "gamma", "rad");
  }
  // A row after the end of the run would never act: almost certainly a mistake.
  const std::vector<ConfigNode> rows = root.at("inputs").elements();
  for (std::size_t i = 0; i < sc.inputs.size(); ++i) {
    if (sc.inputs[i].t > sc.settings.duration)
      rows[i].at("t").fail("expected a time <= duration = " + significant(sc.settings.duration, 6, kInMessage) +
                           " s, got " + rows[i].at("t").describe());
  }
  return sc;
}

Scenario load_scenario_file(const std::string& path) { return read_scenario(ConfigNode::load_file(path)); }

}  // namespace glidetrack
