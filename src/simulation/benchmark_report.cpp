// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/benchmark_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include "glidetrack/io/json.h"
#include "glidetrack/simulation/benchmark_case.h"
#include "glidetrack/simulation/tracking.h"
#include "glidetrack/util/format.h"
#include "glidetrack/util/parallel.h"

namespace glidetrack {

double nearest_rank_quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double rank = std::ceil(q * static_cast<double>(v.size()));
  const std::size_t i = static_cast<std::size_t>(std::max(1.0, rank)) - 1;
  return v[std::min(i, v.size() - 1)];
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double quantile(std::vector<double> v, double q) { return nearest_rank_quantile(std::move(v), q); }

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  long n = 0;
  for (double x : v)
    if (std::isfinite(x)) s += x, ++n;
  return n > 0 ? s / static_cast<double>(n) : kNaN;
}

std::string percent(double share) { return fixed(100.0 * share, 1) + " %"; }

}  // namespace

std::vector<double> ratios_to_best_other(const CaseResult& r, const std::vector<int>& among) {
  const std::size_t n = r.outcomes.size();
  auto error = [&](std::size_t i) {
    const ControllerOutcome& o = r.outcomes[i];
    return o.completed && std::isfinite(o.e_rho) ? o.e_rho : kInf;
  };
  std::vector<double> ratios(n, kNaN);
  for (std::size_t i = 0; i < n; ++i) {
    double best = kInf;
    bool any = false;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      if (!among.empty() && std::find(among.begin(), among.end(), static_cast<int>(j)) == among.end()) continue;
      any = true;
      best = std::min(best, error(j));
    }
    if (!any || (std::isinf(best) && std::isinf(error(i)))) continue;
    ratios[i] = best == 0.0 ? (error(i) == 0.0 ? 1.0 : kInf) : error(i) / best;
  }
  return ratios;
}

std::vector<long> worst_cases(const BenchmarkSpec& spec, const std::vector<CaseResult>& results) {
  std::vector<long> picked;
  for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
    std::vector<std::pair<double, long>> order;
    for (const CaseResult& r : results) {
      if (!r.label.feasible) continue;
      const double q = ratios_to_best_other(r)[c];
      if (!std::isnan(q)) order.emplace_back(q, r.index);
    }
    // Largest ratio first; ties by case index, so the pick is the same on every machine.
    std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    for (std::size_t k = 0; k < order.size() && k < static_cast<std::size_t>(spec.worst_cases); ++k)
      picked.push_back(order[k].second);
  }
  std::sort(picked.begin(), picked.end());
  picked.erase(std::unique(picked.begin(), picked.end()), picked.end());
  return picked;
}

namespace {

std::vector<int> baseline_indices(const BenchmarkSpec& spec) {
  std::vector<int> idx;
  for (const std::string& b : spec.baselines)
    for (std::size_t i = 0; i < spec.controllers.size(); ++i)
      if (spec.controllers[i].name == b) idx.push_back(static_cast<int>(i));
  return idx;
}

std::string joined(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

void controller_tables(std::ostringstream& o, const BenchmarkSpec& spec, const std::vector<const CaseResult*>& cases) {
  const std::size_t nc = spec.controllers.size();
  const std::vector<int> base = baseline_indices(spec);
  std::vector<std::vector<double>> e(nc), ratio(nc), ratio_base(nc), tail_lim(nc), tail_trav(nc), rp1_trav(nc),
      m0_trav(nc);
  std::vector<long> wins(nc, 0), nonfinite(nc, 0), euler(nc, 0), ranked(nc, 0), wins_base(nc, 0), ranked_base(nc, 0);
  for (const CaseResult* r : cases) {
    const std::vector<double> q = ratios_to_best_other(*r);
    const std::vector<double> qb = base.empty() ? std::vector<double>(nc, kNaN) : ratios_to_best_other(*r, base);
    for (std::size_t c = 0; c < nc; ++c) {
      const ControllerOutcome& out = r->outcomes[c];
      e[c].push_back(out.completed ? out.e_rho : kInf);
      if (!out.completed) ++nonfinite[c];
      if (out.euler_limit_samples > 0) ++euler[c];
      if (!std::isnan(q[c])) {
        ratio[c].push_back(q[c]);
        ++ranked[c];
        if (q[c] < 1.0) ++wins[c];
      }
      const bool is_base = std::find(base.begin(), base.end(), static_cast<int>(c)) != base.end();
      if (!is_base && !std::isnan(qb[c])) {
        ratio_base[c].push_back(qb[c]);
        ++ranked_base[c];
        if (qb[c] < 1.0) ++wins_base[c];
      }
      tail_lim[c].push_back(out.tail_at_limit);
      tail_trav[c].push_back(out.tail_travel);
      rp1_trav[c].push_back(out.rp1_travel * 1e3);
      m0_trav[c].push_back(out.m0_travel * 1e3);
    }
  }
  auto share = [](long k, long n) { return n > 0 ? percent(static_cast<double>(k) / static_cast<double>(n)) : "n/a"; };

  o << "RMS e_ρ [m] over the run (a run that turned non-finite counts as inf):\n\n"
    << "| controller | median | p90 | worst | mean of finite |\n|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < nc; ++c)
    o << "| " << spec.controllers[c].name << " | " << fixed(quantile(e[c], 0.5), 3) << " | "
      << fixed(quantile(e[c], 0.9), 3) << " | " << fixed(quantile(e[c], 1.0), 3) << " | " << fixed(mean_of(e[c]), 3)
      << " |\n";
  o << "\nRatio of RMS e_ρ to the best other controller on the same case (< 1: the controller wins the case):\n\n"
    << "| controller | median | p90 | worst | wins |\n|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < nc; ++c)
    o << "| " << spec.controllers[c].name << " | " << fixed(quantile(ratio[c], 0.5), 3) << " | "
      << fixed(quantile(ratio[c], 0.9), 3) << " | " << fixed(quantile(ratio[c], 1.0), 3) << " | "
      << share(wins[c], ranked[c]) << " |\n";
  if (!base.empty()) {
    o << "\nRatio of RMS e_ρ to min(" << joined(spec.baselines, ", ") << ") on the same case:\n\n"
      << "| controller | median | p90 | worst | wins |\n|---|---|---|---|---|\n";
    for (std::size_t c = 0; c < nc; ++c) {
      if (std::find(base.begin(), base.end(), static_cast<int>(c)) != base.end()) continue;
      o << "| " << spec.controllers[c].name << " | " << fixed(quantile(ratio_base[c], 0.5), 3) << " | "
        << fixed(quantile(ratio_base[c], 0.9), 3) << " | " << fixed(quantile(ratio_base[c], 1.0), 3) << " | "
        << share(wins_base[c], ranked_base[c]) << " |\n";
    }
  }
  const long n = static_cast<long>(cases.size());
  // The turning actuator: the tail, or the rolling mass of a vehicle without one.
  const bool tail = spec.sim.limits.delta.used;
  const std::string turn = tail ? "tail" : "roll";
  o << "\nFailures, and actuator use (median over the cases; " << turn << " share: mean share of control steps with "
    << (tail ? "δ" : "γ") << " at a range limit):\n\n"
    << "| controller | non-finite | Euler-angle limit | " << turn << " at a limit | " << turn
    << " travel [rad/min] | r_p1 travel [mm/min] | m0 travel [g/min] |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < nc; ++c)
    o << "| " << spec.controllers[c].name << " | " << nonfinite[c] << " (" << share(nonfinite[c], n) << ") | "
      << euler[c] << " (" << share(euler[c], n) << ") | " << percent(mean_of(tail_lim[c])) << " | "
      << fixed(quantile(tail_trav[c], 0.5), 2) << " | " << fixed(quantile(rp1_trav[c], 0.5), 2) << " | "
      << fixed(quantile(m0_trav[c], 0.5), 3) << " |\n";

  o << "\nMedian ratio to the best other controller, by family:\n\n| family | cases |";
  for (const ControllerSpec& c : spec.controllers) o << " " << c.name << " |";
  o << "\n|---|---|";
  for (std::size_t c = 0; c < nc; ++c) o << "---|";
  o << "\n";
  for (int f = 0; f < kReferenceFamilies; ++f) {
    std::vector<std::vector<double>> q(nc);
    long k = 0;
    for (const CaseResult* r : cases) {
      if (static_cast<int>(r->family) != f) continue;
      ++k;
      const std::vector<double> rq = ratios_to_best_other(*r);
      for (std::size_t c = 0; c < nc; ++c) q[c].push_back(rq[c]);
    }
    if (k == 0) continue;
    o << "| " << to_string(static_cast<ReferenceFamily>(f)) << " | " << k << " |";
    for (std::size_t c = 0; c < nc; ++c) o << " " << fixed(quantile(q[c], 0.5), 3) << " |";
    o << "\n";
  }
}

}  // namespace

std::string benchmark_summary(const BenchmarkSpec& spec, Split split, const std::vector<CaseResult>& results) {
  const SplitSettings& st = split_settings(spec, split);
  std::vector<const CaseResult*> feasible, infeasible;
  for (const CaseResult& r : results) (r.label.feasible ? feasible : infeasible).push_back(&r);
  std::vector<std::string> names;
  for (const ControllerSpec& c : spec.controllers) names.push_back(c.name);
  std::ostringstream o;
  o << "# " << spec.name << ": " << to_string(split) << " split\n\n";
  if (!spec.description.empty()) o << spec.description << "\n\n";
  o << results.size() << " cases drawn from seed " << st.seed << "; controllers " << joined(names, ", ") << ", every "
    << fixed(spec.sim.control_period, 3) << " s on the true state, RK4 at " << fixed(spec.sim.dt, 3)
    << " s. Benchmark file `" << std::filesystem::path(spec.file).filename().string()
    << "`; the cases are in cases.csv.\n\n"
    << "A case is feasible when the steady-glide check (docs/references.md) flags at most "
    << percent(spec.max_flagged_share) << " of its run, with its own plant: " << feasible.size() << " of "
    << results.size() << " cases are, " << infeasible.size() << " are not and are reported separately below.\n";
  o << "\n## Feasible cases (" << feasible.size() << ")\n\n";
  if (feasible.empty()) o << "None.\n";
  else controller_tables(o, spec, feasible);
  o << "\n## Infeasible cases (" << infeasible.size() << ")\n\n";
  if (infeasible.empty()) {
    o << "None.\n";
  } else {
    std::map<std::string, long> issues;
    for (const CaseResult* r : infeasible) ++issues[r->label.issue];
    o << "Issue covering most of the run:";
    bool first = true;
    for (const auto& [issue, k] : issues) o << (first ? " " : ", ") << issue << " " << k, first = false;
    o << ".\n\n";
    controller_tables(o, spec, infeasible);
  }
  const std::vector<long> worst = worst_cases(spec, results);
  o << "\n## Worst feasible cases\n\n";
  if (worst.empty()) {
    o << "None.\n";
  } else {
    o << "For each controller its " << spec.worst_cases
      << " feasible cases with the largest ratio to the best other controller; their paths are in worst_cases.png "
         "and their logs under worst/.\n\n| case | family | ";
    for (const ControllerSpec& c : spec.controllers) o << c.name << " e_ρ [m] | ";
    o << "shape |\n|---|---|";
    for (std::size_t c = 0; c < spec.controllers.size(); ++c) o << "---|";
    o << "---|\n";
    for (long k : worst) {
      const CaseResult& r = results[static_cast<std::size_t>(k)];
      o << "| " << r.id << " | " << to_string(r.family) << " | ";
      for (const ControllerOutcome& out : r.outcomes)
        o << (out.completed ? fixed(out.e_rho, 3) : "non-finite") << " | ";
      o << r.description << " |\n";
    }
  }
  return o.str();
}

std::string benchmark_cases_csv(const BenchmarkSpec& spec, Split split, const std::vector<CaseResult>& results) {
  const std::vector<int> base = baseline_indices(spec);
  std::ostringstream o;
  o << "split,case,id,family,feasible,flagged_share,issue,offset,depth_offset,heading_error,current_speed,controller,"
       "completed,euler_limit_samples,e_rho,e_z,final_e_rho,max_e_rho,ratio_best_other,ratio_baselines,"
    << (spec.sim.limits.delta.used ? "tail" : "roll") << "_at_limit,"
    << (spec.sim.limits.delta.used ? "tail" : "roll") << "_travel_per_min,rp1_travel_per_min,m0_travel_per_min,description\n";
  for (const CaseResult& r : results) {
    const std::vector<double> q = ratios_to_best_other(r);
    const std::vector<double> qb =
        base.empty() ? std::vector<double>(r.outcomes.size(), kNaN) : ratios_to_best_other(r, base);
    for (std::size_t c = 0; c < r.outcomes.size(); ++c) {
      const ControllerOutcome& x = r.outcomes[c];
      const bool is_base = std::find(base.begin(), base.end(), static_cast<int>(c)) != base.end();
      auto num = [](double v) { return std::isnan(v) ? std::string() : std::isinf(v) ? std::string("inf") : json_number(v); };
      o << to_string(split) << "," << r.index << "," << r.id << "," << to_string(r.family) << ","
        << (r.label.feasible ? 1 : 0) << "," << num(r.label.flagged_share) << "," << r.label.issue << ","
        << num(r.offset) << "," << num(r.depth_offset) << "," << num(r.heading_error) << "," << num(r.current_speed)
        << "," << spec.controllers[c].name << "," << (x.completed ? 1 : 0) << "," << x.euler_limit_samples << ","
        << num(x.e_rho) << "," << num(x.e_z) << "," << num(x.final_e_rho) << "," << num(x.max_e_rho) << ","
        << num(q[c]) << "," << (is_base ? std::string() : num(qb[c])) << "," << num(x.tail_at_limit) << ","
        << num(x.tail_travel) << "," << num(x.rp1_travel) << "," << num(x.m0_travel) << ",\"" << r.description
        << "\"\n";
    }
  }
  return o.str();
}

LogSet worst_case_logs(const BenchmarkSpec& spec, long cases) {
  const double controllers = static_cast<double>(spec.controllers.size());
  const double worst = std::min(static_cast<double>(cases), spec.worst_cases * controllers);
  long periods = 0;
  for (const FamilySettings& f : spec.families) {
    if (!(f.weight > 0.0)) continue;
    SimulationSettings s = spec.sim;
    s.duration = f.duration;
    periods = std::max(periods, control_periods(s));
  }
  return {worst * controllers, static_cast<double>(periods + 1), tracking_log_columns().size()};
}

std::string write_benchmark_report(const BenchmarkSpec& spec, Split split, const std::vector<CaseResult>& results,
                                   const std::vector<long>& worst, const std::filesystem::path& out, int threads,
                                   const std::function<void()>& on_log_done) {
  const std::string summary = benchmark_summary(spec, split, results);
  write_text_file((out / "summary.md").string(), summary);
  write_text_file((out / "cases.csv").string(), benchmark_cases_csv(spec, split, results));
  std::filesystem::remove_all(out / "worst");
  std::vector<std::string> dirs;
  for (long k : worst) {
    dirs.push_back((out / "worst" / results[static_cast<std::size_t>(k)].id).string());
    std::filesystem::create_directories(dirs.back());
  }
  parallel_for(worst.size(), threads, [&](std::size_t i) {
    run_case(spec, generate_case(spec, split, worst[i]), dirs[i]);
    if (on_log_done) on_log_done();
  });
  return summary;
}

}  // namespace glidetrack
