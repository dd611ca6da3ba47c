// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/mission_report.h"

#include <sstream>

#include "glidetrack/util/format.h"

namespace glidetrack {

namespace {

// The inputs of the vehicle, as the log names them, with their use.
std::vector<std::pair<const char*, const ChannelUse ActuatorUse::*>> channels(const ActuatorLimits& limits) {
  std::vector<std::pair<const char*, const ChannelUse ActuatorUse::*>> out;
  if (limits.m0.used) out.emplace_back("m0", &ActuatorUse::m0);
  if (limits.rp1.used) out.emplace_back("rp1", &ActuatorUse::rp1);
  if (limits.delta.used) out.emplace_back("delta", &ActuatorUse::delta);
  if (limits.gamma.used) out.emplace_back("gamma", &ActuatorUse::gamma);
  return out;
}

// A CSV text field: quoted, with quotes doubled.
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

const char* const kChannelFields[] = {"at_limit", "at_rate_limit", "travel_per_min", "reversals_per_min"};

}  // namespace

std::vector<std::string> mission_metrics_columns(const ActuatorLimits& limits) {
  std::vector<std::string> c = {
      "law",          "guidance_law", "stop_reason", "rms_cross",   "max_cross",      "rms_vertical",
      "max_vertical", "progress",     "path_length", "time",        "time_to_finish", "waypoints",
      "reached",      "passed",       "pump_travel", "mass_travel", "turn_travel"};
  for (const auto& ch : channels(limits))
    for (const char* f : kChannelFields) c.push_back(std::string(ch.first) + "_" + f);
  for (const char* k : {"feasible_a_priori", "feasible", "euler_limit_samples", "infeasible_reason", "message"})
    c.emplace_back(k);
  return c;
}

std::string mission_metrics_csv(const std::vector<MissionLawRun>& runs, const ActuatorLimits& limits) {
  std::ostringstream o;
  const std::vector<std::string> columns = mission_metrics_columns(limits);
  for (std::size_t i = 0; i < columns.size(); ++i) o << (i ? "," : "") << columns[i];
  o << "\n";
  for (const MissionLawRun& r : runs) {
    const MissionMetrics& m = r.result.metrics;
    auto num = [&](double v) { o << "," << shortest_decimal(v); };
    o << r.law << "," << to_string(r.kind) << "," << to_string(r.result.reason);
    for (double v : {m.rms_cross, m.max_cross, m.rms_vertical, m.max_vertical, m.progress, m.path_length, m.time,
                     m.time_to_finish})
      num(v);
    o << "," << m.waypoints << "," << m.reached << "," << m.passed;
    for (double v : {m.pump_travel, m.mass_travel, m.turn_travel}) num(v);
    for (const auto& ch : channels(limits)) {
      const ChannelUse& u = m.use.*ch.second;
      for (double v : {u.at_limit, u.at_rate_limit, u.travel_per_minute, u.reversals_per_minute}) num(v);
    }
    o << "," << (m.feasible_a_priori ? 1 : 0) << "," << (m.feasible ? 1 : 0) << "," << m.euler_limit_samples << ","
      << quoted(m.infeasible_reason) << "," << quoted(r.result.message) << "\n";
  }
  return o.str();
}

std::string mission_metrics_markdown(const MissionFile& file, const std::vector<MissionLawRun>& runs) {
  const Mission& m = file.mission;
  const ActuatorLimits& limits = file.sim.limits;
  const char* turn = limits.delta.used ? "delta" : "gamma";
  std::ostringstream o;
  o << "# Mission " << m.name << "\n\n";
  if (!file.description.empty()) o << file.description << "\n\n";
  o << "Vehicle `" << file.vehicle_file << "`, guidance `" << file.guidance_file << "`: " << m.waypoints.size() - 1
    << " legs, " << (m.depth == MissionDepth::kYoyo ? "yo-yo " : "depths of the waypoints")
    << (m.depth == MissionDepth::kYoyo ? significant(m.depth_min, 4) + "-" + significant(m.depth_max, 4) + " m" : "")
    << ", " << significant(m.speed, 4) << " m/s, switch radius " << significant(m.switch_radius, 4) << " m"
    << (m.loiter_radius > 0.0
            ? ", loiter " + significant(m.loiter_radius, 4) + " m for " + significant(m.loiter_duration, 6) + " s"
            : std::string())
    << "; time limit " << significant(m.time_limit, 6) << " s.\n\n";
  o << "| law | end | RMS y_e [m] | max y_e [m] | RMS e_v [m] | max e_v [m] | reached | passed | progress | "
       "time [s] | pump [kg] | mass [m] | "
    << turn << " [rad] | m0 at limit | rp1 at limit | " << turn << " at limit | feasible |\n";
  o << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const MissionLawRun& r : runs) {
    const MissionMetrics& x = r.result.metrics;
    const ChannelUse& u = limits.delta.used ? x.use.delta : x.use.gamma;
    const double share = x.path_length > 0.0 ? x.progress / x.path_length : 0.0;
    o << "| " << r.law << " | " << to_string(r.result.reason) << " | " << fixed(x.rms_cross, 3) << " | "
      << fixed(x.max_cross, 3) << " | " << fixed(x.rms_vertical, 3) << " | " << fixed(x.max_vertical, 3) << " | "
      << x.reached << "/" << x.waypoints << " | " << x.passed << " | " << fixed(100.0 * share, 0) << " % | "
      << fixed(x.time, 0) << " | " << fixed(x.pump_travel, 3) << " | " << fixed(x.mass_travel, 3) << " | "
      << fixed(x.turn_travel, 1) << " | " << fixed(x.use.m0.at_limit, 3) << " | " << fixed(x.use.rp1.at_limit, 3)
      << " | " << fixed(u.at_limit, 3) << " | " << (x.feasible ? "yes" : "no") << " |\n";
  }
  bool any = false;
  for (const MissionLawRun& r : runs) {
    if (r.result.metrics.infeasible_reason.empty()) continue;
    if (!any) o << "\nInfeasible:\n\n";
    any = true;
    o << "- " << r.law << ": " << r.result.metrics.infeasible_reason << "\n";
  }
  o << "\nEnd: mission_complete (every waypoint and the loiter done), completed (the time limit), infeasible (no "
       "progress against the current over the progress window), non_finite. At limit: the share of control steps "
       "an input spent at an end of its range. Every field, exact: metrics.csv.\n";
  return o.str();
}

}  // namespace glidetrack
