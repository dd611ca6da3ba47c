// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/study_file.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "glidetrack/io/csv_log.h"
#include "glidetrack/io/json.h"
#include "glidetrack/io/stop_reason.h"

namespace glidetrack {

namespace {

template <typename... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <typename... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

const std::vector<std::string>& study_kinds() {
  static const std::vector<std::string> kinds = {"simulation", "experiment", "error_budget"};
  return kinds;
}

std::string StudyFile::kind() const { return study_kinds()[spec.index()]; }

const std::string& StudyFile::file() const {
  return std::visit([](const auto& s) -> const std::string& { return s.file; }, spec);
}

std::optional<std::uint64_t> StudyFile::seed() const {
  return std::visit(Overloaded{[](const SimulationStudy&) -> std::optional<std::uint64_t> { return std::nullopt; },
                               [](const ExperimentStudy& s) -> std::optional<std::uint64_t> { return s.seed; },
                               [](const ErrorBudget& b) -> std::optional<std::uint64_t> { return b.experiment.seed; }},
                    spec);
}

void StudyFile::set_seed(std::uint64_t seed) {
  std::visit(Overloaded{[](SimulationStudy&) {
                          throw std::invalid_argument(
                              "a simulation study draws no random numbers; a seed applies to experiment and "
                              "error_budget studies");
                        },
                        [&](ExperimentStudy& s) { s.seed = seed; }, [&](ErrorBudget& b) { b.experiment.seed = seed; }},
             spec);
}

const SimulationSettings& StudyFile::sim() const {
  return std::visit(
      Overloaded{[](const SimulationStudy& s) -> const SimulationSettings& { return s.run.sim; },
                 [](const ExperimentStudy& s) -> const SimulationSettings& { return s.settings.sim; },
                 [](const ErrorBudget& b) -> const SimulationSettings& { return b.experiment.settings.sim; }},
      spec);
}

std::size_t StudyFile::jobs() const {
  return std::visit(Overloaded{[](const SimulationStudy& s) { return s.trajectories.size() * s.controllers.size(); },
                               [](const ExperimentStudy& s) {
                                 return s.trajectories.size() * s.controllers.size() *
                                        static_cast<std::size_t>(s.trials);
                               },
                               [](const ErrorBudget&) { return std::size_t{0}; }},
                    spec);
}

const char* StudyFile::job_unit() const { return std::holds_alternative<SimulationStudy>(spec) ? "runs" : "trials"; }

LogSet StudyFile::logs() const {
  const double rows = static_cast<double>(control_periods(sim()) + 1);
  return std::visit(Overloaded{[&](const SimulationStudy&) {
                                 return LogSet{static_cast<double>(jobs()), rows, tracking_log_columns().size()};
                               },
                               [&](const ExperimentStudy& e) {
                                 return LogSet{static_cast<double>(jobs()), rows,
                                               experiment_log_columns(e.settings.sim.limits).size()};
                               },
                               [](const ErrorBudget&) { return LogSet{}; }},
                    spec);
}

const char* StudyFile::figure_script() const {
  static const char* const kScripts[] = {"plot_study.py", "plot_experiment.py", "plot_budget.py"};
  return kScripts[spec.index()];
}

StudyFile read_study_file(const ConfigNode& root) {
  const std::string kind = root.get_choice("kind", study_kinds());
  if (kind == "simulation") return StudyFile{read_simulation_study(root)};
  if (kind == "experiment") return StudyFile{read_experiment_study(root)};
  return StudyFile{read_error_budget(root)};
}

StudyReport run_study_file(const StudyFile& study, const std::string& out_dir, int threads,
                           const std::function<void()>& on_job_done) {
  StudyReport report;
  if (const auto* s = std::get_if<SimulationStudy>(&study.spec)) {
    const std::vector<StudyRun> runs = run_study(*s, out_dir, threads, on_job_done);
    report.results_name = "rms.json";
    report.results = rms_json(runs);
    report.table = table_markdown(*s, runs);
    for (const StudyRun& r : runs) {
      const bool completed = r.result.run.reason == StopReason::kCompleted;
      report.runs.push_back({r.trajectory, r.controller, -1, completed, completed ? "" : r.result.run.message,
                             r.result.run.control_steps, r.result.run.t_end, r.log_path});
      report.all_completed = report.all_completed && completed;
    }
    report.run_count = runs.size();
  } else if (const auto* e = std::get_if<ExperimentStudy>(&study.spec)) {
    const std::vector<ExperimentRun> runs = run_experiment_study(*e, out_dir, threads, on_job_done);
    report.results_name = "rms.json";
    report.results = experiment_rms_json(runs);
    report.table = experiment_table_markdown(*e, runs);
    const double period = e->settings.sim.control_period;
    for (const ExperimentRun& r : runs) {
      for (std::size_t k = 0; k < r.trials.size(); ++k) {
        const TrialMetrics& trial = r.trials[k];
        // A trial logs one sample per control cycle, at t = 0, T_c, 2 T_c, ...
        const long samples = trial.truth.samples;
        const double t_end = samples > 0 ? static_cast<double>(samples - 1) * period : 0.0;
        report.runs.push_back({r.trajectory, r.controller, static_cast<int>(k), trial.completed,
                               trial.completed ? "" : trial.message, samples, t_end, ""});
        report.all_completed = report.all_completed && trial.completed;
      }
      report.run_count += r.trials.size();
    }
  } else {
    const ErrorBudget& budget = std::get<ErrorBudget>(study.spec);
    const ErrorBudgetResult result = run_error_budget(budget, threads);
    report.results_name = "budget.json";
    report.results = error_budget_json(budget, result);
    report.table = error_budget_markdown(budget, result);
    for (const auto& row : result.cells)
      for (const auto& traj : row)
        for (const BudgetCell& cell : traj) {
          report.run_count += cell.trials.size();
          for (const TrialMetrics& t : cell.trials) report.all_completed = report.all_completed && t.completed;
        }
  }
  for (const StudyRunRecord& r : report.runs) {
    report.control_steps += r.control_steps;
    report.t_end = std::max(report.t_end, r.t_end);
  }
  return report;
}

Json study_run_results(const StudyReport& report, const std::filesystem::path& out_dir) {
  Json runs = Json::array();
  for (const StudyRunRecord& r : report.runs) {
    Json run = {{"trajectory", r.trajectory}, {"controller", r.controller}};
    if (r.trial >= 0) run["trial"] = r.trial;
    run["stop_reason"] = to_string(r.completed ? StopReason::kCompleted : StopReason::kNonFinite);
    run["control_steps"] = r.control_steps;
    run["t_end"] = r.t_end;
    if (!r.log_path.empty())
      run["log"] = std::filesystem::path(r.log_path).lexically_relative(out_dir).generic_string();
    runs.push_back(std::move(run));
  }
  return runs;
}

void write_study_report(const StudyReport& report, const std::string& out_dir) {
  const std::filesystem::path out(out_dir);
  std::filesystem::create_directories(out);
  write_json_file(out / report.results_name, report.results);
  write_text_file((out / "table.md").string(), report.table);
}

}  // namespace glidetrack
