// SPDX-License-Identifier: BSD-3-Clause
// Runs: open-loop scenarios (simulate), closed-loop tracking (run_tracking), study files of
// every kind (study) and a simulation study read for its parts (load_study). Logs come back as
// {CSV column name: numpy array}, the same numbers the CLI writes to log.csv.
#include <algorithm>
#include <cstdint>
#include <optional>

#include "bindings.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/loop/log_layout.h"
#include "glidetrack/io/scenario_file.h"
#include "glidetrack/loop/input_schedule.h"
#include "glidetrack/loop/run_loop.h"
#include "glidetrack/simulation/study.h"
#include "glidetrack/simulation/study_file.h"
#include "glidetrack/simulation/tracking.h"

namespace glidetrack::python {

namespace {

/// One run as Python sees it: the log by column, how the run ended, and the tracking metrics
/// (None for an open-loop run).
struct Run {
  py::dict log;
  std::vector<std::string> columns;
  SimulationResult result;
  py::object metrics = py::none();
};

Run tracking_run(const GliderModel& plant, Controller& controller, const Reference& reference,
                 const TrackingRunSettings& settings, const py::object& progress_callback) {
  validate(settings.sim);
  Progress progress(progress_callback, control_periods(settings.sim) + 1);
  std::vector<double> rows;
  TrackingResult r;
  {
    InterruptScope interruptible;
    r = run_tracking(plant, controller, reference, settings, rows,
                     progress.active() ? std::function<void(long)>([&progress](long n) { progress.report(n); })
                                       : nullptr);
  }
  progress.report(progress.total());
  progress.raise_if_failed();
  Run out;
  out.columns = tracking_log_columns(settings.sim.limits);
  out.log = columns_dict(out.columns, rows);
  out.result = r.run;
  out.metrics = py::cast(r.metrics);
  return out;
}

Run open_loop(const GliderModel& model, const std::vector<ScheduleRow>& inputs, const SimulationSettings& settings,
              const Vector12& x0, const Input& u0, const py::object& progress_callback) {
  const InputSchedule schedule(inputs);
  InputSchedule::Cursor cursor = schedule.cursor();
  LogLayout layout;
  const BaseColumns base = BaseColumns::add(layout, settings.limits);
  LogRow row(layout);
  std::vector<double> rows;
  rows.reserve(static_cast<std::size_t>(control_periods(settings) + 1) * layout.size());
  Run out;
  Progress progress(progress_callback, control_periods(settings) + 1);
  {
    InterruptScope interruptible;
    out.result = run_simulation(
        model, settings, x0, u0, [&](double t, const Vector12&, const Input&) { return cursor.at(t); },
        [&](double t, const Vector12& x, const Input& achieved, const Input& cmd) {
          base.fill(row.data(), t, x, achieved, cmd);
          rows.insert(rows.end(), row.data(), row.data() + row.size());
          progress.report(static_cast<long>(rows.size() / row.size()));
        });
  }
  progress.report(progress.total());
  progress.raise_if_failed();
  out.columns = layout.names();
  out.log = columns_dict(out.columns, rows);
  return out;
}

std::vector<ScheduleRow> schedule_rows(const Eigen::MatrixXd& inputs) {
  if (inputs.cols() != 4) throw py::value_error("expected inputs of shape (n, 4): rows [t, m0, rp1, delta]");
  std::vector<ScheduleRow> rows;
  for (Eigen::Index i = 0; i < inputs.rows(); ++i)
    rows.push_back({inputs(i, 0), Input{inputs(i, 1), inputs(i, 2), inputs(i, 3)}});
  return rows;
}

/// A simulation study file, read, with the models it builds its controllers on.
struct Study {
  SimulationStudy spec;
  std::shared_ptr<GliderModel> model;  // the controllers' model (the study's vehicle)
  std::shared_ptr<GliderModel> plant;  // the simulated vehicle
};

std::shared_ptr<Study> load_study(const std::string& path) {
  auto s = std::make_shared<Study>();
  s->spec = read_simulation_study(ConfigNode::load_file(resolve_config(path, "studies")));
  s->model = std::make_shared<GliderModel>(s->spec.vehicle);
  s->plant = std::make_shared<GliderModel>(s->spec.plant);
  return s;
}

// Runs every run of a study file and returns its results document (rms.json, or budget.json
// for an error budget) as Python objects; with `out`, writes the logs, the document and
// table.md there.
py::object run_and_report(const StudyFile& study, const std::string& out, int threads,
                          const py::object& progress_callback) {
  StudyReport report;
  // An error budget reports no jobs: its one step is the whole study.
  Progress progress(progress_callback, std::max<long>(1, static_cast<long>(study.jobs())));
  {
    InterruptScope interruptible;
    // The runs are C++ only (presets and file references), so other Python threads may run meanwhile.
    py::gil_scoped_release release;
    report = run_study_file(study, out, threads, [&progress] { progress.step(); });
    if (!out.empty()) write_study_report(report, out);
  }
  progress.report(progress.total());
  progress.raise_if_failed();
  return to_python(report.results);
}

// Run.to_csv: the log's columns as they are now, row by row through the library's log writer,
// so that the file is the CLI's log.csv.
void write_run_csv(const Run& r, const std::string& path) {
  std::vector<py::array_t<double, py::array::forcecast>> columns;
  for (const std::string& c : r.columns) {
    columns.push_back(py::array_t<double, py::array::forcecast>::ensure(r.log[py::str(c)]));
    if (!columns.back() || columns.back().ndim() != 1 || columns.back().shape(0) != columns.front().shape(0))
      throw py::value_error("Run.to_csv: log column '" + c + "' is not a 1-D array as long as the others");
  }
  CsvLog log(path, r.columns);
  std::vector<double> row(columns.size());
  const py::ssize_t rows = columns.empty() ? 0 : columns.front().shape(0);
  for (py::ssize_t i = 0; i < rows; ++i) {
    for (std::size_t j = 0; j < columns.size(); ++j) row[j] = columns[j].at(i);
    log.write_row(row.data(), row.size());
  }
  log.close();
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::enum_<IntegratorKind>(m, "IntegratorKind").value("RK4", IntegratorKind::kRk4).value("DOPRI5", IntegratorKind::kDopri5);
  copyable(py::class_<Dopri5Tolerances>(m, "Dopri5Tolerances", "Error tolerances of the Dormand-Prince integrator.")
      .def(py::init<>())
      .def_readwrite("abs", &Dopri5Tolerances::abs, "absolute error tolerance per step [-], in [1e-14, 1]")
      .def_readwrite("rel", &Dopri5Tolerances::rel, "relative error tolerance per step [-], in [1e-14, 1]"));
  copyable(py::class_<SimulationSettings>(m, "SimulationSettings", "Run length, integration and control rate.")
      .def(py::init([](double duration, double dt, double control_period, IntegratorKind integrator,
                       const ActuatorLimits& limits) {
             SimulationSettings s;
             s.duration = duration;
             s.dt = dt;
             s.control_period = control_period;
             s.integrator = integrator;
             s.limits = limits;
             return s;
           }),
           py::arg("duration") = 600.0, py::arg("dt") = 0.01, py::arg("control_period") = 0.01,
           py::arg("integrator") = IntegratorKind::kRk4, py::arg_v("limits", ActuatorLimits::paper(), "ActuatorLimits.paper()"))
      .def_readwrite("duration", &SimulationSettings::duration, "simulated time [s], > 0")
      .def_readwrite("dt", &SimulationSettings::dt, "integration step (RK4) or actuator update step (DOPRI5) [s]")
      .def_readwrite("control_period", &SimulationSettings::control_period,
                     "control update period [s], a whole multiple of dt")
      .def_readwrite("integrator", &SimulationSettings::integrator, "RK4 or DOPRI5 [-]")
      .def_readwrite("tolerances", &SimulationSettings::tolerances, "the DOPRI5 tolerances [-] (DOPRI5 only)")
      .def_readwrite("limits", &SimulationSettings::limits,
                     "ranges and rates of the simulated actuators [kg, m, rad and per s]; every command is clamped to "
                     "these ranges before it is logged and applied")
      .def_readwrite("current_I", &SimulationSettings::current_I, "steady uniform water current [m/s], NED (RK4 only)")
      .def("validate", [](const SimulationSettings& s) { validate(s); }));

  copyable(py::class_<TrackingRunSettings>(m, "TrackingRunSettings", "Settings, initial state and metric errors of a tracking run.")
      .def(py::init([](const SimulationSettings& sim, const Vector12& x0, const Input& u0, const ErrorSettings& errors) {
             return TrackingRunSettings{sim, x0, u0, errors};
           }),
           py::arg_v("sim", SimulationSettings{}, "SimulationSettings()"), py::arg("x0") = Vector12::Zero(), py::arg("u0") = Input{},
           py::arg("metric_errors") = ErrorSettings{})
      .def_readwrite("sim", &TrackingRunSettings::sim, "run length, steps and actuators [s, kg, m, rad]")
      .def_property(
          "x0", [](TrackingRunSettings& s) -> Vector12& { return s.x0; },
          [](TrackingRunSettings& s, const Vector12& x) { s.x0 = x; }, py::return_value_policy::reference_internal,
          "initial 12-state [m, rad, m/s, rad/s] in STATE_NAMES order (a writeable view)")
      .def_readwrite("u0", &TrackingRunSettings::u0, "initial actuator positions [kg, m, rad]")
      .def_readwrite("metric_errors", &TrackingRunSettings::metric_errors,
                     "the error settings the metrics are computed with [-]"));

  py::class_<TrackingMetrics>(m, "TrackingMetrics", "RMS errors over the logged samples (Table 2), end values.")
      .def_readonly("e_z", &TrackingMetrics::e_z, "RMS depth error [m]")
      .def_readonly("e_rho", &TrackingMetrics::e_rho, "RMS planar distance to the reference [m]")
      .def_readonly("e_theta", &TrackingMetrics::e_theta, "RMS pitch error [rad]")
      .def_readonly("xi", &TrackingMetrics::xi, "RMS of xi, Eq. (8) [rad]")
      .def_readonly("final_e_rho", &TrackingMetrics::final_e_rho, "e_rho at the last sample [m]")
      .def_readonly("max_e_rho", &TrackingMetrics::max_e_rho, "largest e_rho of the run [m]")
      .def_readonly("samples", &TrackingMetrics::samples, "logged samples the RMS values are over [-]")
      .def("as_dict", [](const TrackingMetrics& t) {
        py::dict d;
        d["e_z"] = t.e_z, d["e_rho"] = t.e_rho, d["e_theta"] = t.e_theta, d["xi"] = t.xi;
        d["final_e_rho"] = t.final_e_rho, d["max_e_rho"] = t.max_e_rho, d["samples"] = t.samples;
        return d;
      });

  py::class_<Run>(m, "Run",
                  "A finished run: log {column: array} with the CSV log's columns, metrics (tracking runs), "
                  "completed, message, t_end, control_steps, euler_limit_samples.")
      .def_readonly("log", &Run::log, "{CSV column: 1-D array}, each column in its own unit (docs/notation.md) [-]")
      .def_readonly("columns", &Run::columns, "the CSV log's column names, in order [-]")
      .def_readonly("metrics", &Run::metrics, "TrackingMetrics of a tracking run, None for an open-loop run [-]")
      .def("__getitem__", [](const Run& r, const std::string& c) { return r.log[py::str(c)]; })
      .def_property_readonly("completed", [](const Run& r) { return r.result.reason == StopReason::kCompleted; },
                             "the run reached its duration [-]")
      .def_property_readonly("message", [](const Run& r) { return r.result.message; },
                             "why the run stopped early, naming the time and variable; '' if it completed [-]")
      .def_property_readonly("t_end", [](const Run& r) { return r.result.t_end; }, "time of the last logged sample [s]")
      .def_property_readonly("control_steps", [](const Run& r) { return r.result.control_steps; },
                             "logged samples (rows of the log) [-]")
      .def_property_readonly("euler_limit_samples", [](const Run& r) { return r.result.euler_limit_samples; },
                             "samples at which |theta| had reached the Euler-angle limit [-]")
      .def_property_readonly("t_euler_limit", [](const Run& r) { return r.result.t_euler_limit; },
                             "time of the first such sample, -1 if none [s]")
      .def("array", [](const Run& r) {
        // (samples, columns), in the CSV column order.
        py::list cols;
        for (const std::string& c : r.columns) cols.append(r.log[py::str(c)]);
        return py::module_::import("numpy").attr("stack")(cols, py::arg("axis") = 1);
      })
      .def("to_csv", &write_run_csv, py::arg("path"),
           "Writes the log as the CLI's log.csv (same columns, same number format: byte for byte the CLI's file "
           "of the same run), which `glidetrack plot` reads; a column changed in `log` is written as it now is. "
           "LogWriteError if the file cannot be written.")
      .def("__repr__", [](const Run& r) {
        std::string out = "Run(completed=" + std::string(r.result.reason == StopReason::kCompleted ? "True" : "False");
        out += ", t_end=" + std::string(py::repr(py::float_(r.result.t_end)));
        out += ", rows=" + std::to_string(r.result.control_steps);
        out += ", columns=" + std::to_string(r.columns.size());
        if (!r.metrics.is_none()) out += ", e_rho=" + std::string(py::repr(r.metrics.attr("e_rho")));
        if (!r.result.message.empty()) out += ", message=" + std::string(py::repr(py::str(r.result.message)));
        return out + ")";
      });

  m.def("tracking_log_columns", &tracking_log_columns, py::arg_v("limits", ActuatorLimits::paper(), "ActuatorLimits.paper()"),
        "The columns of a tracking log of a vehicle with these actuators (delta for a tail, gamma for a rolling mass).");
  m.def("base_log_columns", &base_log_columns, py::arg_v("limits", ActuatorLimits::paper(), "ActuatorLimits.paper()"),
        "The base columns of a simulation log of a vehicle with these actuators.");
  m.def("run_tracking", &tracking_run, py::arg("plant"), py::arg("controller"), py::arg("reference"),
        py::arg_v("settings", TrackingRunSettings{}, "TrackingRunSettings()"), py::arg("progress") = py::none(),
        "One closed-loop run of `controller` (built-in or a Python subclass) on `reference` (likewise), the plant "
        "simulated with the model `plant`. Returns a Run with the log of `glidetrack study` and the metrics. "
        "progress(done, total), if given, gets the control steps done, at most ten times a second and at the end. "
        "Ctrl-C stops the run within a control step (KeyboardInterrupt); an exception of a Python controller or "
        "reference is raised as it is, with the simulated time in a note.");

  py::class_<Scenario>(m, "Scenario", "An open-loop scenario file (docs/scenarios.md).")
      .def_readonly("file", &Scenario::file, "the file it was read from [-]")
      .def_readonly("description", &Scenario::description, "its description [-]")
      .def_readonly("vehicle_file", &Scenario::vehicle_file, "the vehicle file it names [-]")
      .def_readwrite("vehicle", &Scenario::vehicle, "the vehicle's parameters [SI units, see VehicleParams]")
      .def_readwrite("settings", &Scenario::settings, "run length, steps and actuators [s, kg, m, rad]")
      .def_property(
          "x0", [](Scenario& s) -> Vector12& { return s.initial.x; }, [](Scenario& s, const Vector12& x) { s.initial.x = x; },
          py::return_value_policy::reference_internal,
          "initial 12-state [m, rad, m/s, rad/s] in STATE_NAMES order (a writeable view)")
      .def_property(
          "u0", [](Scenario& s) -> Input& { return s.initial.achieved; },
          [](Scenario& s, const Input& u) { s.initial.achieved = u; }, py::return_value_policy::reference_internal,
          "initial actuator positions [kg, m, rad]")
      .def_property_readonly("inputs", [](const Scenario& s) {
        Eigen::MatrixXd a(static_cast<Eigen::Index>(s.inputs.size()), 4);
        for (std::size_t i = 0; i < s.inputs.size(); ++i)
          a.row(static_cast<Eigen::Index>(i)) << s.inputs[i].t, s.inputs[i].u.m0, s.inputs[i].u.rp1, s.inputs[i].u.delta;
        py::object array = py::cast(a);
        array.attr("setflags")(py::arg("write") = false);  // a copy: writing to it would change nothing
        return array;
      }, "the input schedule, rows [t [s], m0 [kg], rp1 [m], delta [rad]] (read-only)")
      .def("__repr__", [](const Scenario& s) {
        return "Scenario(file=" + std::string(py::repr(py::str(s.file))) + ", vehicle=" +
               std::string(py::repr(py::str(s.vehicle.name))) + ", duration=" +
               std::string(py::repr(py::float_(s.settings.duration))) + ", inputs=" + std::to_string(s.inputs.size()) + ")";
      });
  m.def(
      "load_scenario", [](const std::string& path) { return load_scenario_file(resolve_config(path, "scenarios")); },
      py::arg("path"), "Reads a scenario file, or a shipped one by name (e.g. 'straight_glide').");
  m.def(
      "simulate",
      [](const py::object& scenario, const py::object& progress) {
        const Scenario sc = py::isinstance<Scenario>(scenario)
                                ? scenario.cast<Scenario>()
                                : load_scenario_file(resolve_config(scenario.cast<std::string>(), "scenarios"));
        const GliderModel model(sc.vehicle);
        return open_loop(model, sc.inputs, sc.settings, sc.initial.x, sc.initial.achieved, progress);
      },
      py::arg("scenario"), py::arg("progress") = py::none(),
      "The open-loop run of a scenario (a Scenario, a file, or a shipped name): the log `glidetrack simulate` writes. "
      "progress(done, total) as for run_tracking.");
  m.def(
      "simulate",
      [](const GliderModel& model, const Eigen::MatrixXd& inputs, const SimulationSettings& settings, const Vector12& x0,
         const Input& u0, const py::object& progress) {
        return open_loop(model, schedule_rows(inputs), settings, x0, u0, progress);
      },
      py::arg("model"), py::arg("inputs"), py::arg("settings"), py::arg("x0"), py::arg("u0") = Input{},
      py::arg("progress") = py::none(),
      "An open-loop run under the piecewise-constant inputs, rows [t, m0, rp1, delta] (first at t = 0).");

  py::class_<Study, std::shared_ptr<Study>>(m, "Study", "A simulation study file (kind: simulation), read.")
      .def_property_readonly("file", [](const Study& s) { return s.spec.file; }, "the file it was read from [-]")
      .def_property_readonly("name", [](const Study& s) { return s.spec.name; }, "its name [-]")
      .def_property_readonly("description", [](const Study& s) { return s.spec.description; }, "its description [-]")
      .def_readonly("model", &Study::model, "the controllers' model [-]")
      .def_readonly("plant", &Study::plant, "the simulated vehicle's model [-]")
      .def_property_readonly(
          "run", [](Study& s) -> TrackingRunSettings& { return s.spec.run; }, py::return_value_policy::reference_internal,
          "the TrackingRunSettings of every run [s, m, rad]; live: study.run.sim.duration = 5 changes the runs of "
          "run_all() and of run_tracking(..., study.run)")
      .def_property_readonly("trajectories",
                             [](const Study& s) {
                               py::dict d;
                               for (const auto& t : s.spec.trajectories)
                                 d[py::str(t.first)] = std::const_pointer_cast<Reference>(t.second);
                               return d;
                             }, "{name: Reference} of the study's trajectories [-]")
      .def_property_readonly("controllers",
                             [](const Study& s) {
                               std::vector<std::string> names;
                               for (const ControllerSpec& c : s.spec.controllers) names.push_back(c.name);
                               return names;
                             }, "the names of the study's controllers, in file order [-]")
      .def_property_readonly("paper", [](const Study& s) { return s.spec.paper; },
                             "the paper's values, {trajectory: {controller: {metric: value}}} [m, rad]")
      .def(
          "controller",
          [](const Study& s, const std::string& name) {
            for (const ControllerSpec& c : s.spec.controllers)
              if (c.name == name) return std::shared_ptr<Controller>(make_controller(c, *s.model));
            throw py::key_error("no controller '" + name + "' in the study");
          },
          py::arg("name"), py::keep_alive<0, 1>(), "A fresh instance of one of the study's controllers.")
      .def(
          "run_all",
          [](const Study& s, const std::string& out, int threads, const py::object& progress) {
            return run_and_report(StudyFile{s.spec}, out, threads, progress);
          },
          py::arg("out") = "", py::arg("threads") = 0, py::arg("progress") = py::none(),
          "Runs every (trajectory, controller) pair; returns what rms.json holds. With `out`, writes the logs, "
          "rms.json and table.md there as `glidetrack study --no-plots` does. progress(done, total) gets the runs done.")
      .def("__repr__", [](const Study& s) {
        py::list trajectories;
        for (const auto& t : s.spec.trajectories) trajectories.append(py::str(t.first));
        py::list controllers;
        for (const ControllerSpec& c : s.spec.controllers) controllers.append(py::str(c.name));
        return "Study(name=" + std::string(py::repr(py::str(s.spec.name))) + ", trajectories=" +
               std::string(py::repr(trajectories)) + ", controllers=" + std::string(py::repr(controllers)) + ")";
      });
  m.def("load_study", &load_study, py::arg("path"),
        "Reads a simulation study file, or a shipped one by name (e.g. 'paper_simulation').");
  m.def("study_kinds", &study_kinds, "The kinds a study file may name (kind:), each of which study() runs.");
  m.def(
      "study",
      [](const std::string& path, const std::string& out, int threads, std::optional<std::uint64_t> seed,
         const py::object& progress) {
        StudyFile study = read_study_file(ConfigNode::load_file(resolve_config(path, "studies")));
        if (seed) study.set_seed(*seed);
        return run_and_report(study, out, threads, progress);
      },
      py::arg("path"), py::arg("out") = "", py::arg("threads") = 0, py::arg("seed") = py::none(),
      py::arg("progress") = py::none(),
      "Runs a study file of any kind (a file, or a shipped name such as 'paper_simulation', 'paper_experiment' "
      "or 'experiment_error_budget') as `glidetrack study` does, and returns what the CLI writes to its results "
      "file: rms.json for a simulation study {trajectory: {controller: {e_z, e_rho, e_theta, xi, final_e_rho, "
      "max_e_rho, completed, euler_limit_samples}}} and for an experiment study {trajectory: {controller: "
      "{e_z: {mean, std}, ..., trials, completed, euler_limit_trials}}}; budget.json for an error budget {name, "
      "trials, controllers, trajectories, rows: [{name, feedback, compare_to, results}]}. With `out`, writes the "
      "logs, that file and table.md there as `glidetrack study --no-plots` does. threads 0: every core; the "
      "numbers do not depend on it. seed replaces the trials' seed of an experiment study or error budget "
      "(`--seed`); ValueError for a simulation study, which draws no random numbers. progress(done, total), if "
      "given, gets the runs (or trials) done, at most ten times a second and at the end; an error budget is one "
      "step. Ctrl-C stops it within a control step of each run (KeyboardInterrupt).");
}

}  // namespace glidetrack::python
