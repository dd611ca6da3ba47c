// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/path_benchmark.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "glidetrack/io/csv_log.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/io/scenario_file.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/simulation/mission_file.h"
#include "glidetrack/simulation/benchmark_case.h"
#include "glidetrack/simulation/plant.h"
#include "glidetrack/util/constants.h"
#include "glidetrack/util/format.h"
#include "glidetrack/util/parallel.h"
#include "glidetrack/util/random.h"

namespace glidetrack {

const char* to_string(CurrentBand band) {
  switch (band) {
    case CurrentBand::kWeak: return "weak";
    case CurrentBand::kModerate: return "moderate";
    case CurrentBand::kStrong: return "strong";
  }
  return "?";
}

namespace {

Eigen::Vector3d draw_current(Rng& rng, double max_speed) {
  const double speed = max_speed * rng.uniform();
  const double dir = rng.uniform(0.0, 2.0 * kPi);
  return {speed * std::cos(dir), speed * std::sin(dir), 0.0};
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

PathBenchmarkSpec read_path_benchmark(const ConfigNode& root) {
  root.allow_keys({"kind", "name", "description", "vehicle", "guidance", "laws", "baseline", "simulation",
                   "initial_speed", "splits", "missions", "current", "perturbation"});
  PathBenchmarkSpec s;
  s.file = root.file();
  root.get_choice("kind", {"path_benchmark"});
  s.name = root.get_string("name");
  s.description = root.get_string_or("description", "");
  s.vehicle = load_vehicle_file(root.get_file("vehicle"));

  const ConfigNode sim = root.at("simulation");
  sim.allow_keys({"integration", "control_period", "actuator_limits"});
  // Each case's run length is its mission's time limit, a whole number of control periods: the
  // settings are checked with a run of one period.
  s.sim = read_simulation_settings(sim, s.vehicle.actuators, sim.at("control_period"));
  sim.finish();
  if (s.sim.integrator != IntegratorKind::kRk4)
    sim.at("integration").fail("expected method: rk4 (the currents need it)");
  s.initial_speed = root.get_double("initial_speed", 0.0, 10.0);

  const ConfigNode guidance = ConfigNode::load_file(root.get_file("guidance"));
  std::vector<std::string> names;
  const ConfigNode laws = root.at("laws");
  for (const ConfigNode& e : laws.elements()) {
    const std::string n = e.as_string();
    if (std::find(names.begin(), names.end(), n) != names.end()) e.fail("expected each law once, got '" + n + "' again");
    names.push_back(n);
  }
  if (names.empty()) laws.fail("expected at least one law, got an empty sequence");
  s.laws = read_guidance_file(guidance, names, s.sim.limits);
  s.baseline = root.get_string("baseline");
  if (std::find(names.begin(), names.end(), s.baseline) == names.end())
    root.at("baseline").fail("expected one of the benchmark's laws, got '" + s.baseline + "'");

  read_splits(root.at("splits"), s.train, s.test);

  MissionDraws& d = s.missions;
  const ConfigNode m = root.at("missions");
  m.allow_keys({"length", "legs", "leg_length", "turn", "speed", "glide_angle", "depth_min", "band", "switch_radius",
                "progress_window", "time_factor", "offset", "heading_error"});
  d.length = m.get_double("length", 1e-3, 1e4);
  auto range = [&](const std::string& key, double lo, double hi, double& a, double& b) {
    const std::vector<double> v = m.get_vector(key, 2);
    if (!(v[0] >= lo && v[0] <= v[1] && v[1] <= hi))
      m.at(key).fail("expected [min, max] with " + shortest_decimal(lo) + " <= min <= max <= " + shortest_decimal(hi));
    a = v[0];
    b = v[1];
  };
  double legs_lo = 0.0, legs_hi = 0.0;
  range("legs", 1.0, 50.0, legs_lo, legs_hi);
  if (legs_lo != std::floor(legs_lo) || legs_hi != std::floor(legs_hi))
    m.at("legs").fail("expected whole numbers of legs");
  d.legs_min = static_cast<int>(legs_lo);
  d.legs_max = static_cast<int>(legs_hi);
  range("leg_length", 1e-3, 1e5, d.leg_min, d.leg_max);
  double turn_lo = 0.0, turn_hi = 0.0;
  range("turn", 0.0, 170.0, turn_lo, turn_hi);
  d.turn_min = turn_lo * kRadPerDeg;
  d.turn_max = turn_hi * kRadPerDeg;
  range("speed", 1e-4, 10.0, d.speed_min, d.speed_max);
  read_angle_range(m, "glide_angle", d.glide_min, d.glide_max);
  d.depth_min = m.get_double("depth_min", 0.0, 1e4);
  range("band", 1e-3, 1e4, d.band_min, d.band_max);
  d.switch_radius = m.get_double("switch_radius", 1e-3, 1e3);
  if (!(d.switch_radius < d.leg_min))
    m.at("switch_radius").fail("expected a switch radius below the shortest leg (" + shortest_decimal(d.leg_min) + " L)");
  d.progress_window = m.get_double("progress_window", 0.0, 1e7);
  d.time_factor = m.get_double("time_factor", 1.0, 100.0);
  d.offset = m.get_double("offset", 0.0, 1e3);
  d.heading_error = m.get_double("heading_error", 0.0, kPi);
  m.finish();

  const ConfigNode cur = root.at("current");
  cur.allow_keys({"share", "sheared_probability"});
  d.current_share = cur.get_double("share", 0.0, 2.0);
  d.sheared_probability = cur.get_double("sheared_probability", 0.0, 1.0);
  cur.finish();
  read_plant_spreads(root.at("perturbation"), s.plant, s.vehicle);

  // Every glide the draws can ask for exists for the model within the actuator ranges: the
  // corners of the speed and angle ranges, descending and climbing.
  const GliderModel model(s.vehicle);
  auto problem = [&](double V, double g, double sense) {
    const SteadyGlideResult r = inverse_steady_glide(model, sense * g, V);
    return r ? check_within_limits(*r.glide, s.sim.limits) : r.reason;
  };
  for (double V : {d.speed_min, d.speed_max})
    for (double g : {d.glide_min, d.glide_max})
      for (double sense : {-1.0, 1.0}) {
        const std::string why = problem(V, g, sense);
        if (why.empty()) continue;
        // The angle is to blame if the other end of the speed range cannot fly it either.
        const double other = V == d.speed_min ? d.speed_max : d.speed_min;
        m.at(problem(other, g, sense).empty() ? "speed" : "glide_angle")
            .fail("expected glides the vehicle holds: the " + std::string(sense < 0 ? "descending" : "climbing") +
                  " glide at " + significant(g / kRadPerDeg, 4, kInMessage) + " deg and " +
                  significant(V, 4, kInMessage) + " m/s: " + why);
      }
  root.finish();
  return s;
}

PathCase generate_path_case(const PathBenchmarkSpec& spec, Split split, long index) {
  Rng rng = Rng::stream(split_settings(spec, split).seed, static_cast<std::uint64_t>(index));
  const MissionDraws& d = spec.missions;
  const double L = d.length;
  PathCase c;
  c.index = index;
  char id[32];
  std::snprintf(id, sizeof id, "%s-%06ld", to_string(split), index);
  c.id = id;

  // The mission: legs turning either way from a random first heading, a yo-yo band.
  Mission& m = c.mission;
  const int legs = d.legs_min + static_cast<int>(std::floor(rng.uniform() * (d.legs_max - d.legs_min + 1)));
  const double heading0 = rng.uniform(0.0, 2.0 * kPi);
  double heading = heading0, shortest = 1e300, longest = 0.0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  m.waypoints.push_back(p);
  for (int k = 0; k < legs; ++k) {
    const double length = rng.uniform(d.leg_min, d.leg_max) * L;
    shortest = std::min(shortest, length / L);
    longest = std::max(longest, length / L);
    p += length * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
    m.waypoints.push_back(p);
    const double turn = rng.uniform(d.turn_min, d.turn_max);
    heading += rng.uniform() < 0.5 ? turn : -turn;
  }
  m.depth = MissionDepth::kYoyo;
  m.depth_min = d.depth_min;
  m.depth_max = d.depth_min + rng.uniform(d.band_min, d.band_max);
  m.glide_angle = rng.uniform(d.glide_min, d.glide_max);
  m.speed = rng.uniform(d.speed_min, d.speed_max);
  m.switching = SwitchRule::kRadius;
  m.switch_radius = d.switch_radius * L;
  m.progress_window = d.progress_window;
  const double U = m.speed * std::cos(m.glide_angle);
  double length = 0.0;
  for (std::size_t i = 1; i < m.waypoints.size(); ++i) length += (m.waypoints[i] - m.waypoints[i - 1]).norm();
  m.time_limit = std::ceil(d.time_factor * length / U);

  // The current: steady, or varying linearly down to the band's bottom.
  const Eigen::Vector3d top = draw_current(rng, d.current_share * U);
  const bool sheared = rng.uniform() < d.sheared_probability;
  const Eigen::Vector3d bottom = sheared ? draw_current(rng, d.current_share * U) : top;
  c.current = sheared ? CurrentModel::sheared(top, (bottom - top) / m.depth_max) : CurrentModel::steady(top);
  c.current_speed = top.norm();
  c.current_share = std::max(top.norm(), bottom.norm()) / U;
  c.band = c.current_share < 1.0 / 6.0 ? CurrentBand::kWeak
           : c.current_share < 1.0 / 3.0 ? CurrentBand::kModerate
                                          : CurrentBand::kStrong;

  // The start: off the first waypoint, heading off the first leg, at the top of the band.
  const double r = d.offset * L * rng.uniform(), bearing = rng.uniform(0.0, 2.0 * kPi);
  c.x0[kX] = r * std::cos(bearing);
  c.x0[kY] = r * std::sin(bearing);
  c.x0[kZ] = m.depth_min;
  c.x0[kPsi] = wrap_angle(heading0 + rng.uniform(-d.heading_error, d.heading_error));
  c.x0[kV1] = spec.initial_speed;

  c.plant = perturbed(spec.vehicle, draw_perturbation(spec.vehicle, spec.plant, rng));
  char text[160];
  std::snprintf(text, sizeof text, "%d legs %.0f-%.0f L, yo-yo %.3g-%.3g m at %.1f deg, %.3g m/s, current %.2f U%s",
                legs, shortest, longest, m.depth_min, m.depth_max, m.glide_angle / kRadPerDeg, m.speed,
                c.current_share, sheared ? " sheared" : "");
  c.description = text;
  return c;
}

PathCaseResult run_path_case(const PathBenchmarkSpec& spec, const PathCase& c) {
  PathCaseResult out;
  out.index = c.index;
  out.id = c.id;
  out.description = c.description;
  out.band = c.band;
  out.current_share = c.current_share;
  const GliderModel model(spec.vehicle), plant(c.plant);
  const MissionPath path(c.mission, c.x0[kZ]);
  for (const PathFollowerConfig& law : spec.laws) {
    MissionRunResult r = run_mission(plant, model, path, law, spec.sim, c.current, c.x0, Input{});
    out.feasible_a_priori = out.feasible_a_priori && r.metrics.feasible_a_priori;
    out.runs.push_back(std::move(r));
  }
  return out;
}

std::vector<PathCaseResult> run_path_benchmark(const PathBenchmarkSpec& spec, Split split,
                                               const std::vector<long>& indices, int threads,
                                               const std::function<void()>& on_case_done) {
  std::vector<PathCaseResult> results(indices.size());
  parallel_for(indices.size(), threads, [&](std::size_t i) {
    results[i] = run_path_case(spec, generate_path_case(spec, split, indices[i]));
    if (on_case_done) on_case_done();
  });
  return results;
}

std::vector<PathLawSummary> summarise(const PathBenchmarkSpec& spec, const std::vector<PathCaseResult>& results,
                                      int band) {
  std::size_t base = spec.laws.size();
  for (std::size_t j = 0; j < spec.laws.size(); ++j)
    if (spec.laws[j].name == spec.baseline) base = j;
  if (base == spec.laws.size()) throw std::invalid_argument("path benchmark: no law named " + spec.baseline);
  std::vector<PathLawSummary> out;
  for (std::size_t j = 0; j < spec.laws.size(); ++j) {
    PathLawSummary s;
    s.law = spec.laws[j].name;
    std::vector<double> rms, ratio;
    long better = 0;
    for (const PathCaseResult& c : results) {
      if (!c.feasible_a_priori || (band >= 0 && static_cast<int>(c.band) != band)) continue;
      const MissionRunResult& r = c.runs[j];
      const MissionRunResult& b = c.runs[base];
      ++s.cases;
      rms.push_back(r.metrics.rms_cross);
      if (b.metrics.rms_cross > 0.0) ratio.push_back(r.metrics.rms_cross / b.metrics.rms_cross);
      if (r.metrics.rms_cross < b.metrics.rms_cross) ++better;
      s.reached += r.metrics.reached;
      s.baseline_reached += b.metrics.reached;
      if (r.reason == StopReason::kMissionComplete && b.reason == StopReason::kMissionComplete) {
        ++s.both_completed;
        s.pump += r.metrics.pump_travel;
        s.baseline_pump += b.metrics.pump_travel;
        s.turn += r.metrics.turn_travel;
        s.baseline_turn += b.metrics.turn_travel;
      }
      s.non_finite += r.reason == StopReason::kNonFinite;
      s.euler_limit += r.metrics.euler_limit_samples > 0;
      s.infeasible_flown += r.reason == StopReason::kInfeasible;
      s.completed += r.reason == StopReason::kMissionComplete;
    }
    s.median_rms_cross = quantile(rms, 0.5);
    s.median_ratio = quantile(ratio, 0.5);
    s.p90_ratio = quantile(ratio, 0.9);
    s.better_share = s.cases > 0 ? static_cast<double>(better) / static_cast<double>(s.cases) : 0.0;
    out.push_back(s);
  }
  return out;
}

namespace {

const char* const kCaseColumns[] = {"case", "band_code", "current_share", "feasible_a_priori", "law_index",
                                    "reason_code", "rms_cross", "max_cross", "rms_vertical", "max_vertical",
                                    "progress", "path_length", "time", "time_to_finish", "waypoints", "reached",
                                    "passed", "pump_travel", "mass_travel", "turn_travel", "m0_at_limit",
                                    "rp1_at_limit", "turn_at_limit", "euler_limit_samples", "feasible"};

}  // namespace

std::string path_cases_csv(const PathBenchmarkSpec& spec, const std::vector<PathCaseResult>& results) {
  std::ostringstream o;
  o << "id,band,law,reason";
  for (const char* c : kCaseColumns) o << ',' << c;
  o << '\n';
  for (const PathCaseResult& c : results)
    for (std::size_t j = 0; j < spec.laws.size(); ++j) {
      const MissionRunResult& r = c.runs[j];
      const MissionMetrics& m = r.metrics;
      const double turn_limit = std::max(m.use.delta.at_limit, m.use.gamma.at_limit);
      o << c.id << ',' << to_string(c.band) << ',' << spec.laws[j].name << ',' << to_string(r.reason) << ','
        << c.index << ',' << static_cast<int>(c.band) << ',' << shortest_decimal(c.current_share) << ','
        << (c.feasible_a_priori ? 1 : 0) << ',' << j << ',' << static_cast<int>(r.reason) << ','
        << shortest_decimal(m.rms_cross) << ',' << shortest_decimal(m.max_cross) << ','
        << shortest_decimal(m.rms_vertical) << ',' << shortest_decimal(m.max_vertical) << ','
        << shortest_decimal(m.progress) << ',' << shortest_decimal(m.path_length) << ',' << shortest_decimal(m.time)
        << ',' << shortest_decimal(m.time_to_finish) << ',' << m.waypoints << ',' << m.reached << ',' << m.passed
        << ',' << shortest_decimal(m.pump_travel) << ',' << shortest_decimal(m.mass_travel) << ','
        << shortest_decimal(m.turn_travel) << ',' << shortest_decimal(m.use.m0.at_limit) << ','
        << shortest_decimal(m.use.rp1.at_limit) << ',' << shortest_decimal(turn_limit) << ','
        << m.euler_limit_samples << ',' << (m.feasible ? 1 : 0) << '\n';
    }
  return o.str();
}

std::vector<PathCaseResult> read_path_cases(const std::string& path, const PathBenchmarkSpec& spec, Split split) {
  const std::vector<std::string> cols(std::begin(kCaseColumns), std::end(kCaseColumns));
  const CsvTable t = read_csv(path, cols);
  std::vector<int> at;
  for (const std::string& c : cols) at.push_back(t.column(c));
  const long laws = static_cast<long>(spec.laws.size());
  std::vector<PathCaseResult> out;
  auto bad = [&](std::size_t r, const std::string& column, const std::string& what) {
    throw ConfigError(path, static_cast<int>(t.line_of(r)), column, what);
  };
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::vector<double>& v = t.rows[r];
    auto get = [&](int k) { return v[static_cast<std::size_t>(at[static_cast<std::size_t>(k)])]; };
    auto whole = [&](int k, double lo, double hi) {
      const double x = get(k);
      if (!(x >= lo && x <= hi && x == std::floor(x)))
        bad(r, kCaseColumns[k], "expected a whole number in [" + shortest_decimal(lo) + ", " + shortest_decimal(hi) +
                                    "], got " + shortest_decimal(x));
      return static_cast<long>(x);
    };
    auto non_negative = [&](int k) {
      const double x = get(k);
      if (!(x >= 0.0) || std::isinf(x)) bad(r, kCaseColumns[k], "expected a finite number >= 0, got " + shortest_decimal(x));
      return x;
    };
    const long index = whole(0, 0, static_cast<double>(kMaxBenchmarkCases));
    const long law = whole(4, 0, static_cast<double>(laws - 1));
    if (law == 0) {
      PathCaseResult c;
      c.index = index;
      char id[32];
      std::snprintf(id, sizeof id, "%s-%06ld", to_string(split), index);
      c.id = id;
      c.band = static_cast<CurrentBand>(whole(1, 0, kCurrentBands - 1));
      c.current_share = non_negative(2);
      c.feasible_a_priori = whole(3, 0, 1) == 1;
      out.push_back(c);
    } else if (out.empty() || out.back().index != index || static_cast<long>(out.back().runs.size()) != law) {
      bad(r, "law_index", "expected the laws of each case in order, from 0");
    }
    MissionRunResult run;
    run.reason = static_cast<StopReason>(whole(5, 0, static_cast<int>(StopReason::kInfeasible)));
    MissionMetrics& m = run.metrics;
    m.rms_cross = non_negative(6);
    m.max_cross = non_negative(7);
    m.rms_vertical = non_negative(8);
    m.max_vertical = non_negative(9);
    m.progress = non_negative(10);
    m.path_length = non_negative(11);
    m.time = non_negative(12);
    m.time_to_finish = get(13);
    if (!(std::isfinite(m.time_to_finish) && (m.time_to_finish >= 0.0 || m.time_to_finish == -1.0)))
      bad(r, kCaseColumns[13], "expected a time >= 0 or -1 (not finished), got " + shortest_decimal(m.time_to_finish));
    m.waypoints = static_cast<int>(whole(14, 0, 1e6));
    m.reached = static_cast<int>(whole(15, 0, m.waypoints));
    m.passed = static_cast<int>(whole(16, 0, m.waypoints));
    m.pump_travel = non_negative(17);
    m.mass_travel = non_negative(18);
    m.turn_travel = non_negative(19);
    m.use.m0.at_limit = non_negative(20);
    m.use.rp1.at_limit = non_negative(21);
    (spec.vehicle.actuators.delta.used ? m.use.delta : m.use.gamma).at_limit = non_negative(22);
    m.euler_limit_samples = whole(23, 0, 1e15);
    m.feasible = whole(24, 0, 1) == 1;
    m.feasible_a_priori = out.back().feasible_a_priori;
    out.back().runs.push_back(run);
  }
  for (const PathCaseResult& c : out)
    if (static_cast<long>(c.runs.size()) != laws)
      throw ConfigError(path, 0, "law_index", "expected " + std::to_string(laws) + " laws for case " + c.id);
  return out;
}

std::string path_report_md(const PathBenchmarkSpec& spec, Split split, const std::vector<PathCaseResult>& results) {
  std::ostringstream o;
  long feasible = 0;
  for (const PathCaseResult& c : results) feasible += c.feasible_a_priori;
  o << "# " << spec.name << ": " << to_string(split) << " split\n\n"
    << results.size() << " cases, " << feasible << " feasible against their current a priori; ratios are each "
    << "law's RMS cross-track error over " << spec.baseline << "'s, case by case.\n";
  for (int band = -1; band < kCurrentBands; ++band) {
    o << "\n## " << (band < 0 ? std::string("All feasible cases") : std::string("Current ") +
                                                                        to_string(static_cast<CurrentBand>(band)))
      << "\n\n| law | cases | median RMS y_e [m] | median ratio | p90 ratio | better | reached (" << spec.baseline
      << ") | both complete | pump [kg] (" << spec.baseline << ") | turn [rad] (" << spec.baseline
      << ") | complete | infeasible | non-finite | Euler limit |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const PathLawSummary& s : summarise(spec, results, band))
      o << "| " << s.law << " | " << s.cases << " | " << significant(s.median_rms_cross, 4) << " | "
        << fixed(s.median_ratio, 3) << " | " << fixed(s.p90_ratio, 3) << " | " << fixed(100.0 * s.better_share, 1)
        << " % | " << s.reached << " (" << s.baseline_reached << ") | " << s.both_completed << " | "
        << fixed(s.pump, 2) << " (" << fixed(s.baseline_pump, 2) << ") | " << fixed(s.turn, 1) << " ("
        << fixed(s.baseline_turn, 1) << ") | " << s.completed << " | " << s.infeasible_flown << " | " << s.non_finite
        << " | " << s.euler_limit << " |\n";
  }
  return o.str();
}

}  // namespace glidetrack
