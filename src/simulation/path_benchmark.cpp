// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/path_benchmark.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "glidetrack/model/kinematics.h"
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

PathCase generate_path_case(const PathBenchmarkSpec& spec, Split split, long index) {
  Rng rng = Rng::stream((split == Split::kTrain ? spec.train : spec.test).seed, static_cast<std::uint64_t>(index));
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
      s.pump += r.metrics.pump_travel;
      s.baseline_pump += b.metrics.pump_travel;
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

std::string path_cases_csv(const PathBenchmarkSpec& spec, const std::vector<PathCaseResult>& results) {
  std::ostringstream o;
  o << "case,id,band,current_share,feasible_a_priori,law,reason,rms_cross,max_cross,rms_vertical,max_vertical,"
       "progress,path_length,time,time_to_finish,waypoints,reached,passed,pump_travel,mass_travel,turn_travel,"
       "m0_at_limit,rp1_at_limit,turn_at_limit\n";
  for (const PathCaseResult& c : results)
    for (std::size_t j = 0; j < spec.laws.size(); ++j) {
      const MissionRunResult& r = c.runs[j];
      const MissionMetrics& m = r.metrics;
      const double turn_limit = std::max(m.use.delta.at_limit, m.use.gamma.at_limit);
      o << c.index << ',' << c.id << ',' << to_string(c.band) << ',' << shortest_decimal(c.current_share) << ','
        << (c.feasible_a_priori ? 1 : 0) << ',' << spec.laws[j].name << ',' << to_string(r.reason) << ','
        << shortest_decimal(m.rms_cross) << ',' << shortest_decimal(m.max_cross) << ','
        << shortest_decimal(m.rms_vertical) << ',' << shortest_decimal(m.max_vertical) << ','
        << shortest_decimal(m.progress) << ',' << shortest_decimal(m.path_length) << ',' << shortest_decimal(m.time)
        << ',' << shortest_decimal(m.time_to_finish) << ',' << m.waypoints << ',' << m.reached << ',' << m.passed
        << ',' << shortest_decimal(m.pump_travel) << ',' << shortest_decimal(m.mass_travel) << ','
        << shortest_decimal(m.turn_travel) << ',' << shortest_decimal(m.use.m0.at_limit) << ','
        << shortest_decimal(m.use.rp1.at_limit) << ',' << shortest_decimal(turn_limit) << '\n';
    }
  return o.str();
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
      << ") | pump [kg] (" << spec.baseline << ") | complete | infeasible | non-finite | Euler limit |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const PathLawSummary& s : summarise(spec, results, band))
      o << "| " << s.law << " | " << s.cases << " | " << significant(s.median_rms_cross, 4) << " | "
        << fixed(s.median_ratio, 3) << " | " << fixed(s.p90_ratio, 3) << " | " << fixed(100.0 * s.better_share, 1)
        << " % | " << s.reached << " (" << s.baseline_reached << ") | " << fixed(s.pump, 2) << " ("
        << fixed(s.baseline_pump, 2) << ") | " << s.completed << " | " << s.infeasible_flown << " | " << s.non_finite
        << " | " << s.euler_limit << " |\n";
  }
  return o.str();
}

}  // namespace glidetrack
