// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/benchmark_spec.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "glidetrack/io/value_bounds.h"
#include "glidetrack/io/scenario_file.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/references/feasibility.h"
#include "glidetrack/simulation/study.h"
#include "glidetrack/util/constants.h"
#include "glidetrack/util/format.h"

namespace glidetrack {

namespace {

const char* const kFamilyNames[kReferenceFamilies] = {"straight",     "yoyo",    "sawtooth", "helix", "waypoints",
                                                      "figure_eight", "ellipse", "dive"};

}  // namespace

void read_angle_range(const ConfigNode& ref, const std::string& key, double& lo, double& hi) {
  const std::vector<double> v = ref.get_vector(key, 2);
  if (!(v[0] > 0.0 && v[0] < v[1] && v[1] < 80.0))
    ref.at(key).fail("expected glide angles [min, max] in degrees with 0 < min < max < 80");
  lo = v[0] * kRadPerDeg;
  hi = v[1] * kRadPerDeg;
}

void read_splits(const ConfigNode& splits, SplitSettings& train, SplitSettings& test) {
  splits.allow_keys({"train", "test"});
  for (Split sp : {Split::kTrain, Split::kTest}) {
    const ConfigNode n = splits.at(to_string(sp));
    n.allow_keys({"seed", "cases"});
    SplitSettings& st = sp == Split::kTrain ? train : test;
    st.seed = static_cast<std::uint64_t>(n.get_int("seed", 0, std::numeric_limits<long>::max()));
    st.cases = n.get_int("cases", 1, kMaxBenchmarkCases);
    n.finish();
  }
  if (train.seed == test.seed)
    splits.at("test").at("seed").fail("expected a seed other than the train split's (" + std::to_string(train.seed) +
                                      "), so that the splits are disjoint");
  splits.finish();
}

void read_plant_spreads(const ConfigNode& pert, CaseDraws& d, const VehicleParams& vehicle) {
  pert.allow_keys({"hydrodynamics", "masses", "inertias", "m_w", "r_w3"});
  d.hydrodynamics = pert.get_double("hydrodynamics", 0.0, 0.9);
  d.masses = pert.get_double("masses", 0.0, 0.9);
  d.inertias = pert.get_double("inertias", 0.0, 0.9);
  d.m_w = pert.get_double("m_w", 0.0, 0.9);
  if (d.m_w > 0.0 && vehicle.mass_model == MassModel::kRigidBody)
    pert.at("m_w").fail("expected 0: a rigid-body vehicle has no m_w (its masses are where they are)");
  d.r_w3 = pert.get_double("r_w3", 0.0, 0.9);
  pert.finish();
}

const char* to_string(ReferenceFamily family) { return kFamilyNames[static_cast<int>(family)]; }

const char* to_string(Split split) { return split == Split::kTrain ? "train" : "test"; }

Split split_from_string(const std::string& name) {
  if (name == "train") return Split::kTrain;
  if (name == "test") return Split::kTest;
  throw std::invalid_argument("expected a split train or test, got '" + name + "'");
}

const SplitSettings& split_settings(const BenchmarkSpec& spec, Split split) {
  return split == Split::kTrain ? spec.train : spec.test;
}

SplitSettings& split_settings(BenchmarkSpec& spec, Split split) {
  return split == Split::kTrain ? spec.train : spec.test;
}

void set_split_seed(SplitSettings& settings, const SplitSettings& other, Split split, std::uint64_t seed) {
  const Split other_split = split == Split::kTrain ? Split::kTest : Split::kTrain;
  if (seed == other.seed)
    throw std::invalid_argument("expected a seed other than the " + std::string(to_string(other_split)) +
                                " split's (" + std::to_string(seed) + "), so that the splits share no case");
  settings.seed = seed;
}

void set_split_seed(BenchmarkSpec& spec, Split split, std::uint64_t seed) {
  const Split other = split == Split::kTrain ? Split::kTest : Split::kTrain;
  set_split_seed(split_settings(spec, split), split_settings(spec, other), split, seed);
}

BenchmarkSpec read_benchmark(const ConfigNode& root) {
  root.allow_keys({"kind", "name", "description", "vehicle", "controller_presets", "controllers", "baselines",
                   "simulation", "initial_v_body", "metrics", "splits", "families", "references", "start", "perturbation",
                   "current",
                   "feasibility", "report"});
  BenchmarkSpec s;
  s.file = root.file();
  root.get_choice("kind", {"benchmark"});
  s.name = root.get_string("name");
  s.description = root.get_string_or("description", "");
  s.vehicle = load_vehicle_file(root.get_file("vehicle"));

  const ConfigNode sim = root.at("simulation");
  sim.allow_keys({"duration", "integration", "control_period", "control_rate", "actuator_limits"});
  s.sim = read_simulation_settings(sim, s.vehicle.actuators);
  sim.finish();
  if (root.has("initial_v_body")) s.initial_v_B = root.get_vector3("initial_v_body");

  const ConfigNode metrics = root.at("metrics");
  metrics.allow_keys({"xi_c"});
  s.metric_errors.c = metrics.get_double("xi_c", 0.0, kPi / 2 - 1e-9);
  metrics.finish();

  const std::string presets_path = root.get_file("controller_presets");
  const ConfigNode presets = ConfigNode::load_file(presets_path);
  const std::vector<std::string> names = read_controller_names(root.at("controllers"), presets, presets_path);
  s.controllers = read_controller_presets(presets, names, s.sim.limits);
  if (root.has("baselines")) {
    const ConfigNode b = root.at("baselines");
    for (const ConfigNode& e : b.elements()) {
      const std::string n = e.as_string();
      if (std::find(names.begin(), names.end(), n) == names.end())
        e.fail("expected one of the benchmark's controllers, got '" + n + "'");
      if (std::find(s.baselines.begin(), s.baselines.end(), n) != s.baselines.end())
        e.fail("expected each baseline once, got '" + n + "' again");
      s.baselines.push_back(n);
    }
    if (s.baselines.empty()) b.fail("expected at least one controller name, got an empty sequence");
  }

  read_splits(root.at("splits"), s.train, s.test);

  const ConfigNode fam = root.at("families");
  std::vector<std::string> fam_keys(kFamilyNames, kFamilyNames + kReferenceFamilies);
  fam.allow_keys(fam_keys);
  double total_weight = 0.0;
  for (int i = 0; i < kReferenceFamilies; ++i) {
    FamilySettings& f = s.families[static_cast<std::size_t>(i)];
    f.duration = s.sim.duration;
    f.weight = 0.0;
    if (!fam.has(kFamilyNames[i])) continue;
    const ConfigNode n = fam.at(kFamilyNames[i]);
    n.allow_keys({"weight", "duration"});
    f.weight = n.get_non_negative("weight");
    if (n.has("duration")) {
      f.duration = n.get_positive("duration");
      SimulationSettings check = s.sim;
      check.duration = f.duration;
      try {
        validate(check);
        const double periods = f.duration / s.sim.control_period;
        if (std::abs(periods - std::round(periods)) > 1e-9 * periods)
          throw std::invalid_argument("the duration must be a whole number of control periods");
      } catch (const std::invalid_argument& e) {
        n.at("duration").fail(std::string("expected a valid run length: ") + e.what());
      }
    }
    n.finish();
    // The weights are drawn from by their sum: a sum that overflows to inf would pick the
    // last family every time.
    total_weight += f.weight;
    if (!std::isfinite(total_weight))
      n.at("weight").fail("expected weights whose sum is finite, got " + n.at("weight").describe() +
                          ", which makes the sum of the families' weights overflow");
  }
  if (!(total_weight > 0.0)) fam.fail("expected at least one family with a weight > 0");
  fam.finish();

  if (root.has("references")) {
    const ConfigNode ref = root.at("references");
    ref.allow_keys({"length_scale", "speed_scale", "descent", "climb", "dive_depth"});
    ReferenceScale& sc = s.scale;
    if (ref.has("length_scale")) sc.length = ref.get_double("length_scale", 1e-3, 1e3);
    if (ref.has("speed_scale")) sc.speed = ref.get_double("speed_scale", 1e-3, 1e3);
    if (ref.has("descent")) read_angle_range(ref, "descent", sc.descent_min, sc.descent_max);
    if (ref.has("climb")) read_angle_range(ref, "climb", sc.climb_min, sc.climb_max);
    if (ref.has("dive_depth")) {
      const std::vector<double> v = ref.get_vector("dive_depth", 2);
      if (!(v[0] > 0.0 && v[0] <= v[1]))
        ref.at("dive_depth").fail("expected [min, max] depths in metres with 0 < min <= max");
      sc.dive_min = v[0];
      sc.dive_max = v[1];
    }
    ref.finish();
  }

  CaseDraws& d = s.draws;
  const ConfigNode start = root.at("start");
  start.allow_keys({"offset", "depth_offset", "heading_error"});
  d.offset = start.get_double("offset", 0.0, kMaxDistance);
  d.depth_offset = start.get_double("depth_offset", 0.0, kMaxDistance);
  d.heading_error = start.get_double("heading_error", 0.0, kPi);
  start.finish();
  read_plant_spreads(root.at("perturbation"), d, s.vehicle);
  const ConfigNode cur = root.at("current");
  cur.allow_keys({"probability", "speed"});
  d.current_probability = cur.get_double("probability", 0.0, 1.0);
  d.current_speed = cur.get_double("speed", 0.0, 1.0);
  cur.finish();
  if (d.current_speed > 0.0 && d.current_probability > 0.0 && s.sim.integrator != IntegratorKind::kRk4)
    cur.at("speed").fail("expected 0 with the dopri5 integrator (a water current needs rk4)");

  const ConfigNode feas = root.at("feasibility");
  feas.allow_keys({"step", "max_flagged_share", "pitch_tolerance", "theta_margin"});
  s.feasibility.dt = feas.get_positive("step");
  // Each case's check takes duration / step samples of about 200 bytes: bounded as the
  // feasibility command bounds them (docs/reliability.md, "Limits").
  for (int i = 0; i < kReferenceFamilies; ++i) {
    const FamilySettings& f = s.families[static_cast<std::size_t>(i)];
    if (f.weight > 0.0 && !(f.duration / s.feasibility.dt <= kMaxFeasibilitySamples))
      feas.at("step").fail("expected a step giving at most " + std::to_string(static_cast<long>(kMaxFeasibilitySamples)) +
                           " samples over a case (duration / step), got " + feas.at("step").describe() + " over " +
                           shortest_decimal(f.duration) + " s of family " + kFamilyNames[i]);
  }
  s.max_flagged_share = feas.get_double("max_flagged_share", 0.0, 1.0);
  s.feasibility.pitch_tolerance = feas.get_double_or("pitch_tolerance", s.feasibility.pitch_tolerance);
  s.feasibility.theta_margin = feas.get_double_or("theta_margin", s.feasibility.theta_margin);
  feas.finish();

  const ConfigNode rep = root.at("report");
  rep.allow_keys({"worst_cases"});
  s.worst_cases = static_cast<int>(rep.get_int("worst_cases", 0, 20));
  rep.finish();
  root.finish();
  return s;
}

}  // namespace glidetrack
