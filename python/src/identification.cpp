// SPDX-License-Identifier: BSD-3-Clause
// Trajectory identification of Sec. 5.2 from an identification run file, as `glidetrack identify`.
#include <algorithm>
#include <filesystem>
#include <optional>

#include "bindings.h"
#include "glidetrack/identification/flight_log.h"
#include "glidetrack/identification/identification.h"
#include "glidetrack/identification/identification_config.h"
#include "glidetrack/identification/identification_report.h"
#include "glidetrack/identification/synthetic_log.h"
#include "glidetrack/model/vehicle_parameters.h"
#include "glidetrack/util/interrupt.h"

namespace glidetrack::python {

namespace {

py::dict replay_errors(const ReplayErrors& e) {
  py::dict d;
  d["position"] = e.position;
  d["orientation"] = e.orientation;
  d["angular_velocity"] = e.angular_velocity;
  d["diverged"] = e.diverged;
  d["samples"] = e.samples;
  return d;
}

py::dict identify_file(const std::string& path, const std::string& out, std::optional<int> threads,
                       std::optional<std::uint64_t> seed, std::optional<int> particles,
                       std::optional<int> max_iterations, const py::object& progress_callback) {
  const std::string file = resolve_config(path, "identification");
  const IdentificationConfig config = load_identification_config(file);
  IdentificationProblem problem = identification_problem(config);
  if (threads) problem.pso.threads = *threads;
  if (seed) problem.pso.seed = *seed;
  if (particles) problem.pso.particles = *particles;
  if (max_iterations) problem.pso.max_iterations = *max_iterations;
  validate(problem.pso);
  const LogRequirements req = log_requirements(config);
  for (const LogSource& src : config.logs) {
    if (src.scenario) {
      // A synthetic log is simulated in memory, and written under out/logs as the CLI does.
      const CsvTable table = synthetic_log(*src.scenario, src.synthetic);
      std::string where = src.name;
      if (!out.empty()) {
        std::filesystem::create_directories(std::filesystem::path(out) / "logs");
        where = (std::filesystem::path(out) / "logs" / (src.name + ".csv")).string();
        write_csv_table(table, where);
      }
      problem.logs.push_back({src.name, src.holdout, flight_log_from_table(table, where, req)});
    } else {
      problem.logs.push_back({src.name, src.holdout, read_flight_log(src.file, req)});
    }
  }
  IdentificationResult result;
  Progress progress(progress_callback, problem.pso.max_iterations);
  {
    InterruptScope interruptible;
    py::gil_scoped_release release;
    result = identify(problem, [&progress](const PsoIteration& it) {
      check_interrupt();  // the replays check it too, before every control step
      progress.report(std::min<long>(it.iteration, progress.total() - 1));
    });
  }
  progress.report(progress.total());
  progress.raise_if_failed();
  if (!out.empty()) {
    std::filesystem::create_directories(out);
    write_identification_outputs(out, file, problem, result, config.truth ? &*config.truth : nullptr,
                                 result.pso.history.empty() ? 0.0 : result.pso.history.back().elapsed_s);
  }
  py::dict d;
  d["identified"] = result.identified;
  d["swarm_best"] = result.swarm_best;
  d["cost_start"] = result.cost_start;
  d["cost_swarm"] = result.cost_swarm;
  d["cost_identified"] = result.cost_identified;
  d["evaluations"] = result.pso.evaluations;
  d["stop_reason"] = result.pso.stop_reason;
  py::list params;
  for (const ParameterResult& p : result.parameters) {
    py::dict q;
    q["name"] = p.choice.name;
    q["unit"] = p.unit;
    q["min"] = p.choice.min;
    q["max"] = p.choice.max;
    q["start"] = p.start;
    q["swarm"] = p.swarm;
    q["identified"] = p.identified;
    q["std_error"] = p.identifiability.std_error;
    q["relative_std_error"] = p.identifiability.relative_std_error;
    q["well_determined"] = p.identifiability.well_determined;
    if (config.truth) q["truth"] = vehicle_parameter(*config.truth, p.choice.index);
    params.append(q);
  }
  d["parameters"] = params;
  py::list logs;
  for (const LogResult& l : result.logs) {
    py::dict q;
    q["name"] = l.name;
    q["holdout"] = l.holdout;
    q["samples"] = l.samples;
    q["cost_start"] = l.cost_start;
    q["cost_identified"] = l.cost_identified;
    q["errors_start"] = replay_errors(l.errors_start);
    q["errors_identified"] = replay_errors(l.errors_identified);
    logs.append(q);
  }
  d["logs"] = logs;
  py::list history;
  for (const PsoIteration& h : result.pso.history) history.append(py::make_tuple(h.iteration, h.best_cost));
  d["history"] = history;
  return d;
}

}  // namespace

void bind_identification(py::module_& m) {
  m.def("identify", &identify_file, py::arg("path"), py::arg("out") = "", py::arg("threads") = py::none(),
        py::arg("seed") = py::none(), py::arg("particles") = py::none(), py::arg("max_iterations") = py::none(),
        py::arg("progress") = py::none(),
        "PSO identification (Sec. 5.2) of an identification run file, or a shipped one by name (e.g. "
        "'miniglider_synthetic'). threads, seed, particles, max_iterations override the file's pso settings. "
        "Returns {identified: VehicleParams, cost_start, cost_identified, parameters: [...], logs: [...], history}; "
        "with `out`, writes the files `glidetrack identify --no-plots` writes there. progress(done, total), if given, "
        "gets the swarm iterations done of max_iterations, at most ten times a second and at the end (a swarm that "
        "stops early ends at done == total too). Ctrl-C stops it (KeyboardInterrupt).");
}

}  // namespace glidetrack::python
