// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/tuning.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "glidetrack/util/format.h"
#include "glidetrack/util/parallel.h"

namespace glidetrack {

namespace {

// The ratio a run that did not complete counts as: far worse than any that did.
constexpr double kFailedRatio = 1e3;

// The numeric settings of a preset by key path, as its type's ParamSchema declares them; those
// of a block the preset does not read (a yaw channel's gains under another channel) are left out.
std::vector<NumberRef> parameters_of(ControllerSpec& spec) {
  switch (spec.type) {
    case ControllerSpec::Type::kBackstepping:
      return numbers_of(spec.backstepping);
    case ControllerSpec::Type::kPid:
      return numbers_of(spec.pid);
    default: return {};
  }
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// The feasible cases among the first n of the train split, generated once.
std::vector<BenchmarkCase> tuning_cases(const TuningSpec& spec, int threads) {
  std::vector<BenchmarkCase> all(static_cast<std::size_t>(spec.cases));
  std::vector<char> feasible(all.size(), 0);
  parallel_for(all.size(), threads, [&](std::size_t i) {
    all[i] = generate_case(spec.benchmark, Split::kTrain, static_cast<long>(i));
    feasible[i] = label_case(spec.benchmark, all[i]).feasible ? 1 : 0;
  });
  std::vector<BenchmarkCase> out;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (feasible[i]) out.push_back(std::move(all[i]));
  return out;
}

// Best baseline RMS e_rho of each case (NaN where every baseline failed).
std::vector<double> baseline_errors(const TuningSpec& spec, const std::vector<BenchmarkCase>& cases, int threads) {
  std::vector<const ControllerSpec*> baselines;
  for (const std::string& name : spec.benchmark.baselines)
    for (const ControllerSpec& c : spec.benchmark.controllers)
      if (c.name == name) baselines.push_back(&c);
  std::vector<double> best(cases.size(), std::numeric_limits<double>::quiet_NaN());
  parallel_for(cases.size(), threads, [&](std::size_t i) {
    for (const ControllerSpec* b : baselines) {
      const ControllerOutcome o = fly_case(spec.benchmark, cases[i], *b);
      if (o.completed && std::isfinite(o.e_rho) && !(o.e_rho >= best[i])) best[i] = o.e_rho;
    }
  });
  return best;
}

// Score of one candidate, its cases flown one after another (the swarm is what runs in parallel).
TuningScore score(const TuningSpec& spec, const ControllerSpec& candidate, const std::vector<BenchmarkCase>& cases,
                  const std::vector<double>& baseline) {
  std::vector<double> ratio;
  TuningScore s;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (!(std::isfinite(baseline[i]) && baseline[i] > 0.0)) continue;
    const ControllerOutcome o = fly_case(spec.benchmark, cases[i], candidate);
    const bool ok = o.completed && std::isfinite(o.e_rho);
    if (!ok) ++s.failed;
    ratio.push_back(ok ? o.e_rho / baseline[i] : kFailedRatio);
  }
  s.cases = static_cast<long>(ratio.size());
  if (ratio.empty()) {
    s.cost = std::numeric_limits<double>::infinity();
    return s;
  }
  long wins = 0;
  for (double r : ratio) wins += r < 1.0 ? 1 : 0;
  s.wins = static_cast<double>(wins) / static_cast<double>(ratio.size());
  s.median = nearest_rank_quantile(ratio, 0.5);
  s.p90 = nearest_rank_quantile(ratio, 0.9);
  s.worst = nearest_rank_quantile(ratio, 1.0);
  const TuningObjective& w = spec.objective;
  s.cost = w.median * s.median + w.p90 * s.p90 + w.losses * (1.0 - s.wins);
  return s;
}

}  // namespace

std::vector<std::string> tunable_parameters(const ControllerSpec& spec) {
  ControllerSpec copy = spec;
  std::vector<std::string> names;
  for (const NumberRef& n : parameters_of(copy)) names.push_back(n.key);
  return names;
}

double& tunable_parameter(ControllerSpec& spec, const std::string& path) {
  for (const NumberRef& n : parameters_of(spec))
    if (path == n.key) return *n.value;
  throw std::invalid_argument("a tunable parameter of the preset (one of: " + joined(tunable_parameters(spec)) + ")");
}

TuningSpec read_tuning(const ConfigNode& root) {
  root.allow_keys({"kind", "name", "description", "benchmark", "cases", "split", "controller_presets", "preset",
                   "parameters", "objective", "pso"});
  if (root.get_string("kind") != "tuning") root.at("kind").fail("expected kind: tuning");
  TuningSpec s;
  s.file = root.file();
  s.name = root.get_string("name");
  s.description = root.get_string_or("description", "");
  const ConfigNode bench_root = ConfigNode::load_file(root.get_file("benchmark"));
  s.benchmark = read_benchmark(bench_root);
  if (s.benchmark.baselines.empty())
    root.at("benchmark").fail("expected a benchmark file with `baselines`, the controllers a candidate is ranked against");
  // Gains are tuned on train only: the test split stays unseen.
  if (root.has("split") && root.get_string("split") != "train")
    root.at("split").fail("expected split: train (the test split is for reporting only)");
  s.cases = root.get_int("cases", 1, s.benchmark.train.cases);
  const ConfigNode presets = ConfigNode::load_file(root.get_file("controller_presets"));
  const std::string preset = root.get_string("preset");
  s.preset = read_controller_presets(presets, {preset}, s.benchmark.sim.limits).front();
  if (s.preset.type == ControllerSpec::Type::kRegistered)
    root.at("preset").fail("expected a backstepping or pid preset (a registered type has no named parameters)");

  const ConfigNode params = root.at("parameters");
  if (!params.is_map() || params.keys().empty())
    params.fail("expected a map from parameter path to [lower, upper]");
  for (const std::string& path : params.keys()) {
    const ConfigNode p = params.at(path);
    double start = 0.0;
    try {
      start = tunable_parameter(s.preset, path);
    } catch (const std::invalid_argument& e) {
      p.fail(std::string("expected ") + e.what());
    }
    const std::vector<double> box = params.get_vector(path, 2);
    if (!(box[0] < box[1])) p.fail("expected [lower, upper] with lower < upper");
    if (!(start >= box[0] && start <= box[1]))
      p.fail("expected a box that holds the preset's own value " + significant(start, 17, kInMessage));
    s.parameters.push_back({path, box[0], box[1]});
  }
  if (root.has("objective")) {
    const ConfigNode o = root.at("objective");
    o.allow_keys({"median", "p90", "losses"});
    s.objective.median = o.get_non_negative("median");
    s.objective.p90 = o.get_non_negative("p90");
    s.objective.losses = o.get_non_negative("losses");
    o.finish();
  }
  const ConfigNode pso = root.at("pso");
  pso.allow_keys({"particles", "iterations", "seed"});
  s.pso.particles = static_cast<int>(pso.get_int("particles", 2, kMaxParticles));
  s.pso.max_iterations = static_cast<int>(pso.get_int("iterations", 0, kMaxPsoIterations));
  s.pso.seed = static_cast<std::uint64_t>(pso.get_int("seed", 0, std::numeric_limits<long>::max()));
  s.pso.stagnation_iterations = 0;
  pso.finish();
  root.finish();
  return s;
}

ControllerSpec tuned_preset(const TuningSpec& spec, const Eigen::VectorXd& values) {
  ControllerSpec c = spec.preset;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i)
    tunable_parameter(c, spec.parameters[i].path) = values[static_cast<Eigen::Index>(i)];
  if (c.type == ControllerSpec::Type::kBackstepping) validate(c.backstepping);
  if (c.type == ControllerSpec::Type::kPid) validate(c.pid);
  return c;
}

TuningResult tune_controller(const TuningSpec& spec, int threads,
                             const std::function<void(const PsoIteration&)>& progress) {
  TuningResult r;
  const std::vector<BenchmarkCase> cases = tuning_cases(spec, threads);
  r.feasible_cases = static_cast<long>(cases.size());
  const std::vector<double> baseline = baseline_errors(spec, cases, threads);
  const Eigen::Index n = static_cast<Eigen::Index>(spec.parameters.size());
  Eigen::VectorXd lower(n), upper(n);
  r.start.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const TunedParameter& p = spec.parameters[static_cast<std::size_t>(i)];
    lower[i] = p.lower;
    upper[i] = p.upper;
    ControllerSpec c = spec.preset;
    r.start[i] = tunable_parameter(c, p.path);
  }
  const PsoCost cost = [&](const Eigen::VectorXd& x) {
    ControllerSpec candidate;
    try {
      candidate = tuned_preset(spec, x);
    } catch (const std::invalid_argument&) {
      return std::numeric_limits<double>::infinity();  // a combination the law refuses
    }
    return score(spec, candidate, cases, baseline).cost;
  };
  PsoSettings settings = spec.pso;
  settings.threads = threads;
  r.pso = minimize_pso(cost, lower, upper, {r.start}, settings, progress);
  r.best = r.pso.best;
  r.start_score = score(spec, tuned_preset(spec, r.start), cases, baseline);
  r.best_score = score(spec, tuned_preset(spec, r.best), cases, baseline);
  return r;
}

std::string tuning_summary(const TuningSpec& spec, const TuningResult& r) {
  std::ostringstream o;
  o << "# Tuning: " << spec.name << "\n\n";
  if (!spec.description.empty()) o << spec.description << "\n\n";
  o << "Preset `" << spec.preset.name << "` tuned on the feasible cases among the first " << spec.cases
    << " of the train split of `" << spec.benchmark.name << "` (seed " << spec.benchmark.train.seed << "): "
    << r.feasible_cases << " cases. Ranked against min(" << joined(spec.benchmark.baselines)
    << ") on each case; cost = " << spec.objective.median << " median + " << spec.objective.p90 << " p90 + "
    << spec.objective.losses << " (share of cases lost) of the RMS e_ρ ratio. Particle swarm of "
    << spec.pso.particles << " particles, " << r.pso.history.size() - 1 << " iterations, seed " << spec.pso.seed
    << ", " << r.pso.evaluations << " evaluations. The test split was not flown.\n\n";
  o << "Values to 6 digits; tuned.yaml has them exact.\n\n";
  o << "| parameter | lower | upper | preset | tuned |\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const TunedParameter& p = spec.parameters[i];
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    o << "| " << p.path << " | " << significant(p.lower, 6) << " | " << significant(p.upper, 6) << " | "
      << significant(r.start[k], 6) << " | " << significant(r.best[k], 6) << " |\n";
  }
  o << "\nOn the tuning cases:\n\n| | cost | median ratio | p90 ratio | worst ratio | wins | failed runs |\n"
       "|---|---|---|---|---|---|---|\n";
  for (const auto& [label, s] : {std::pair<const char*, const TuningScore&>{"preset", r.start_score},
                                 std::pair<const char*, const TuningScore&>{"tuned", r.best_score}})
    o << "| " << label << " | " << fixed(s.cost, 4) << " | " << fixed(s.median, 3) << " | " << fixed(s.p90, 3)
      << " | " << fixed(s.worst, 3) << " | " << fixed(100.0 * s.wins, 1) << " % | " << s.failed << " |\n";
  return o.str();
}

std::string tuning_values_yaml(const TuningSpec& spec, const TuningResult& r) {
  std::ostringstream o;
  o << "# Tuned values of preset " << spec.preset.name << " (" << spec.file << "), by parameter path\n";
  o << "preset: " << spec.preset.name << "\nvalues:\n";
  for (std::size_t i = 0; i < spec.parameters.size(); ++i)
    o << "  " << spec.parameters[i].path << ": " << significant(r.best[static_cast<Eigen::Index>(i)], 17, kInMessage)
      << "\n";
  return o.str();
}

std::string tuning_history_csv(const TuningResult& r) {
  std::ostringstream o;
  o << "iteration,best_cost,median_cost,evaluations\n";
  // 17 digits, which read back exactly.
  for (const PsoIteration& it : r.pso.history)
    o << it.iteration << "," << significant(it.best_cost, 17, kInMessage) << ","
      << significant(it.median_cost, 17, kInMessage) << "," << it.evaluations << "\n";
  return o.str();
}

}  // namespace glidetrack
