// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/benchmark_run.h"

#include <algorithm>
#include <filesystem>
#include <memory>

#include "glidetrack/control/controller.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/model/glider_model.h"
#include "glidetrack/references/feasibility.h"
#include "glidetrack/simulation/tracking.h"
#include "glidetrack/util/parallel.h"

namespace glidetrack {

FeasibilityLabel label_case(const BenchmarkSpec& spec, const BenchmarkCase& c) {
  FeasibilitySettings fs = spec.feasibility;
  fs.t_begin = 0.0;
  fs.t_end = c.run.sim.duration;
  const FeasibilityReport rep = check_feasibility(GliderModel(c.plant), spec.sim.limits, *c.reference, fs);
  FeasibilityLabel label;
  const double checked = static_cast<double>(rep.samples.size()) * fs.dt;
  label.flagged_share = checked > 0.0 ? std::min(1.0, rep.flagged_time / checked) : 0.0;
  label.feasible = label.flagged_share <= spec.max_flagged_share;
  label.issue = "none";
  double most = 0.0;
  for (FeasibilityIssue issue :
       {FeasibilityIssue::kNoSteadyGlide, FeasibilityIssue::kM0Range, FeasibilityIssue::kRp1Range,
        FeasibilityIssue::kM0Rate, FeasibilityIssue::kRp1Rate, FeasibilityIssue::kPitchNearVertical,
        FeasibilityIssue::kPitchMismatch}) {
    const double t = rep.time_with(issue);
    if (t > most) {
      most = t;
      label.issue = to_string(issue);
    }
  }
  return label;
}

ControllerOutcome fly_case(const BenchmarkSpec& spec, const BenchmarkCase& c, const ControllerSpec& controller,
                           const std::string& log_dir) {
  const GliderModel model(spec.vehicle);
  const GliderModel plant(c.plant);
  std::unique_ptr<Controller> law = make_controller(controller, model);
  std::unique_ptr<CsvLog> log;
  if (!log_dir.empty()) {
    const std::filesystem::path dir = std::filesystem::path(log_dir) / controller.name;
    std::filesystem::create_directories(dir);
    log = std::make_unique<CsvLog>((dir / "log.csv").string(), tracking_log_columns(c.run.sim.limits));
  }
  const TrackingResult t = run_tracking(plant, *law, *c.reference, c.run, log.get());
  if (log) log->close();
  ControllerOutcome o;
  o.e_rho = t.metrics.e_rho;
  o.e_z = t.metrics.e_z;
  o.final_e_rho = t.metrics.final_e_rho;
  o.max_e_rho = t.metrics.max_e_rho;
  o.completed = t.run.reason == StopReason::kCompleted;
  o.euler_limit_samples = t.run.euler_limit_samples;
  const ChannelUse& turn = c.run.sim.limits.delta.used ? t.actuators.delta : t.actuators.gamma;
  o.tail_at_limit = turn.at_limit;
  o.tail_travel = turn.travel_per_minute;
  o.rp1_travel = t.actuators.rp1.travel_per_minute;
  o.m0_travel = t.actuators.m0.travel_per_minute;
  return o;
}

CaseResult run_case(const BenchmarkSpec& spec, const BenchmarkCase& c, const std::string& log_dir) {
  CaseResult r;
  r.index = c.index;
  r.id = c.id;
  r.family = c.family;
  r.description = c.description;
  r.label = label_case(spec, c);
  r.offset = c.offset;
  r.depth_offset = c.depth_offset;
  r.heading_error = c.heading_error;
  r.current_speed = c.current_speed;
  for (const ControllerSpec& cs : spec.controllers) r.outcomes.push_back(fly_case(spec, c, cs, log_dir));
  return r;
}

std::vector<CaseResult> run_benchmark(const BenchmarkSpec& spec, Split split, const std::vector<long>& indices,
                                      int threads, const std::function<void()>& on_case_done) {
  std::vector<CaseResult> results(indices.size());
  parallel_for(indices.size(), threads, [&](std::size_t i) {
    results[i] = run_case(spec, generate_case(spec, split, indices[i]));
    if (on_case_done) on_case_done();
  });
  return results;
}

}  // namespace glidetrack
