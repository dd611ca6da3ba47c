// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/experiment.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "glidetrack/io/value_bounds.h"
#include "glidetrack/loop/log_layout.h"
#include "glidetrack/loop/plant_simulator.h"
#include "glidetrack/loop/run_loop.h"
#include "glidetrack/io/scenario_file.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/references/reference_reader.h"
#include "glidetrack/simulation/study.h"
#include "glidetrack/util/format.h"
#include "glidetrack/util/parallel.h"

namespace glidetrack {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kMetricNames[] = {"e_z", "e_rho", "e_theta", "xi"};
// The trial's water current draws from this stream of the trial's seed; the sensors draw from
// theirs (SensorStreamId, 1 to 4).
constexpr std::uint64_t kCurrentStream = 1000;

TrackingErrors errors_of(const Vector12& x, const ReferenceSample& r, const ErrorSettings& s) {
  return tracking_errors(x[kX], x[kY], x[kZ], x[kTheta], x[kPsi], r.P[0], r.P[1], r.P[2], r.P[3], s);
}

// The columns of a trial log (experiment_log_columns()), made only for a trial that logs.
struct TrialLog {
  explicit TrialLog(const ActuatorLimits& limits) : base(BaseColumns::add(layout, limits)) {}
  LogLayout layout;
  BaseColumns base;
  TrackingColumns tracking = TrackingColumns::add(layout);
  StateColumns estimate = StateColumns::add(layout, "_hat");
  MeasurementColumns measurements = MeasurementColumns::add(layout);
  EstimatorHealthColumns health = EstimatorHealthColumns::add(layout);
  CurrentColumns current = CurrentColumns::add(layout);
  LogRow row{layout};
};

double metric(const TrackingMetrics& m, const std::string& name) {
  if (name == "e_z") return m.e_z;
  if (name == "e_rho") return m.e_rho;
  if (name == "e_theta") return m.e_theta;
  return m.xi;
}

}  // namespace

std::vector<std::string> experiment_log_columns(const ActuatorLimits& limits) { return TrialLog(limits).layout.names(); }

Eigen::Matrix<double, 3, 12> CommandSensitivity::rms() const {
  if (samples == 0) return Eigen::Matrix<double, 3, 12>::Zero();
  return (sum_sq / static_cast<double>(samples)).cwiseSqrt();
}

void CommandSensitivity::add(const Controller& controller, const State& fed, const ReferenceSample& ref, double t,
                             const ControlContext& ctx) {
  // Steps of the one-at-a-time perturbation, per element of Eq. (1).
  constexpr double kSensitivityStep[12] = {1e-3, 1e-3, 1e-3, 1e-4, 1e-4, 1e-4, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5};
  for (int j = 0; j < 12; ++j) {
    const double h = kSensitivityStep[j];
    State sp = fed, sm = fed;
    sp.x[j] += h;
    sm.x[j] -= h;
    const Input up = controller.clone()->compute(sp, ref, t, ctx);
    const Input um = controller.clone()->compute(sm, ref, t, ctx);
    const Eigen::Vector3d d((up.m0 - um.m0) / (2 * h), (up.rp1 - um.rp1) / (2 * h), (up.delta - um.delta) / (2 * h));
    if (d.allFinite()) sum_sq.col(j) += d.cwiseAbs2();
  }
  ++samples;
}

TrialMetrics run_trial(const ExperimentSettings& st, Controller& controller, const Reference& reference,
                       std::uint64_t seed, CsvLog* log, CommandSensitivity* sensitivity) {
  validate(st.sim);
  // The water of a trial is st.current alone; a second, steady current in st.sim would be
  // ignored by the loop below, so it is refused.
  if (!st.sim.current_I.isZero(0.0))
    throw std::invalid_argument("an experiment trial's current is ExperimentSettings::current; sim.current_I must be zero");
  const GliderModel model(st.model);
  const GliderModel plant_model(st.plant);
  const std::unique_ptr<Estimator> estimator = make_estimator(model, st.estimator);
  SensorSuite sensors(st.sensors, st.tank, seed);
  ControlCycle cycle(controller, reference, st.sim.limits, st.sim.control_period, estimator.get(), st.feedback);
  PlantSimulator plant(plant_model, PlantSettings::of(st.sim),
                       WaterCurrent(st.current, Rng::stream(seed, kCurrentStream), st.sim.dt));
  std::optional<TrialLog> trial_log;
  if (log) {
    trial_log.emplace(st.sim.limits);
    if (log->columns() != trial_log->row.size()) throw std::invalid_argument("run_trial: log has the wrong columns");
  }

  // Start at P_d(0), level, heading along the reference's horizontal velocity.
  const ReferenceSample r0 = reference.sample(0.0);
  State truth;
  truth.x.head<3>() = r0.P.head<3>();
  truth.x[kPsi] = std::hypot(r0.P_dot[0], r0.P_dot[1]) > 0.0 ? std::atan2(r0.P_dot[1], r0.P_dot[0]) : 0.0;
  truth.x.segment<3>(6) = st.initial_v_B;
  cycle.reset(truth, Input{});
  plant.reset(truth.x, Input{});

  const double period = st.sim.control_period;
  TrackingMetricsAccumulator acc_truth, acc_est;
  ActuatorUseAccumulator acc_use(st.sim.limits);
  double s_pos = 0.0;
  Vector12 s_err = Vector12::Zero();
  TrialMetrics out;
  long k = 0;
  // At each control instant the sensors sample the plant, the estimator fuses what arrived since
  // the last one (the sensors sample between the instants too), and the controller acts on the
  // estimate, with the inputs the actuators report (position feedback, Sec. 5.1).
  auto policy = [&](double t, const Vector12& x, const Input& achieved) {
    truth.x = x;
    cycle.receive(sensors.sample(t, x));
    cycle.observe(k == 0 ? 0.0 : period, achieved, &truth);
    if (sensitivity && k % std::max(1, sensitivity->stride) == 0)
      sensitivity->add(cycle.controller(), cycle.fed(), reference.sample(t), t, ControlContext{achieved, period});
    ++k;
    return cycle.act(t, achieved).command;
  };
  auto sink = [&](double t, const Vector12& x, const Input& achieved, const Input& command, bool plant_limit) {
    const Estimate& est = estimator->estimate();
    const ReferenceSample& ref = cycle.result().reference;
    const TrackingErrors e = errors_of(x, ref, st.metric_errors);
    const bool euler_limit = plant_limit || euler_domain_left(est.x.x[kTheta]);
    if (euler_limit) ++out.euler_limit_samples;
    acc_truth.add(e);
    acc_est.add(errors_of(est.x.x, ref, st.metric_errors));
    s_pos += (est.x.x.head<3>() - x.head<3>()).squaredNorm();
    Vector12 err = est.x.x - x;
    for (int a = kPhi; a <= kPsi; ++a) err[a] = wrap_angle(err[a]);
    s_err += err.cwiseAbs2();
    acc_use.add(t, achieved);
    out.max_abs_theta = std::max(out.max_abs_theta, std::abs(x[kTheta]));
    if (est.health.dead_reckoning) ++out.dead_reckoning_samples;
    if (trial_log) {
      double* row = trial_log->row.data();
      trial_log->base.fill(row, t, x, achieved, command);
      trial_log->tracking.fill(row, ref, e, euler_limit);
      trial_log->estimate.fill(row, est.x.x);
      trial_log->measurements.fill(row, cycle.measurements());
      trial_log->health.fill(row, est.health);
      trial_log->current.fill(row, plant.current());
      log->write_row(row, trial_log->row.size());
    }
  };
  const SimulationResult run = run_loop(plant, st.sim, policy, sink,
                                        [&](double ti) { cycle.receive(sensors.sample(ti, plant.state())); });
  out.completed = run.reason == StopReason::kCompleted;
  out.message = run.message;
  out.truth = acc_truth.result();
  out.estimated = acc_est.result();
  out.actuators = acc_use.result();
  out.position_rms_estimation_error =
      out.truth.samples > 0 ? std::sqrt(s_pos / static_cast<double>(out.truth.samples)) : kNaN;
  out.estimate_error_rms = out.truth.samples > 0
                               ? Vector12((s_err / static_cast<double>(out.truth.samples)).cwiseSqrt())
                               : Vector12::Constant(kNaN);
  if (log) log->flush();
  return out;
}

std::uint64_t trial_seed(std::uint64_t study_seed, long trajectory, long trial) {
  if (!(trial >= 0 && trial < kMaxTrials && trajectory >= 0 && trajectory < kMaxTrialJobs))
    throw std::invalid_argument("trial_seed: expected a trial in [0, " + std::to_string(kMaxTrials) +
                                ") and a trajectory in [0, " + std::to_string(kMaxTrialJobs) + ")");
  const auto id = static_cast<std::uint64_t>(trajectory) * static_cast<std::uint64_t>(kMaxTrials) +
                  static_cast<std::uint64_t>(trial);
  return Rng::stream(study_seed, id).next_u64();
}

ExperimentStudy read_experiment_study(const ConfigNode& root) {
  root.allow_keys({"kind",           "name",     "description",  "vehicle",        "plant",        "controller_presets",
                   "controllers",    "duration", "integration",  "control_period", "control_rate", "actuator_limits",
                   "initial_v_body", "tank",     "sensors",      "estimator",      "current",      "trials",
                   "seed",           "metrics",  "trajectories", "paper",        "feedback"});
  ExperimentStudy s;
  s.file = root.file();
  root.get_choice("kind", {"experiment"});
  s.name = root.get_string("name");
  s.description = root.get_string_or("description", "");
  ExperimentSettings& e = s.settings;
  e.model = load_vehicle_file(root.get_file("vehicle"));
  e.plant = e.model;
  if (root.has("plant")) e.plant = read_plant(root.at("plant"), e.model);
  e.sim = read_simulation_settings(root, e.model.actuators);
  if (root.has("feedback"))
    e.feedback = root.get_choice("feedback", {"estimate", "truth"}) == "truth" ? Feedback::kTruth : Feedback::kEstimate;
  if (root.has("initial_v_body")) e.initial_v_B = root.get_vector3("initial_v_body", kMaxBodyRate, "m/s");
  e.tank = load_tank(root.get_file("tank"));
  e.sensors = load_sensor_config(root.get_file("sensors"));
  e.estimator = load_estimator_params(root.get_file("estimator"));

  const ConfigNode cur = root.at("current");
  cur.allow_keys({"type", "mean", "sigma", "tau"});
  const std::string type = cur.get_choice("type", {"none", "constant", "gauss_markov"});
  if (type == "constant") {
    e.current.kind = CurrentModel::Kind::kConstant;
    e.current.mean = cur.get_vector3("mean", kMaxCurrentSpeed, "m/s");
  } else if (type == "gauss_markov") {
    e.current.kind = CurrentModel::Kind::kGaussMarkov;
    e.current.mean = cur.get_vector3("mean", kMaxCurrentSpeed, "m/s");
    e.current.sigma = cur.get_vector3("sigma", kMaxCurrentSpeed, "m/s");
    for (int i = 0; i < 3; ++i)
      if (!(e.current.sigma[i] >= 0.0)) cur.at("sigma").fail("expected standard deviations >= 0");
    e.current.tau = cur.get_positive("tau");
  }
  cur.finish();

  s.trials = static_cast<int>(root.get_int("trials", 1, kMaxTrials));
  const long seed = root.get_int("seed", 0, std::numeric_limits<long>::max());
  s.seed = static_cast<std::uint64_t>(seed);

  const ConfigNode metrics = root.at("metrics");
  metrics.allow_keys({"xi_c"});
  e.metric_errors.c = metrics.get_double("xi_c", 0.0, 1.5707963267948966 - 1e-9);
  metrics.finish();

  s.controller_presets = root.get_file("controller_presets");
  const ConfigNode presets = ConfigNode::load_file(s.controller_presets);
  const std::vector<std::string> names = read_controller_names(root.at("controllers"), presets, s.controller_presets);
  s.controllers = read_controller_presets(presets, names, e.sim.limits);
  const ConfigNode trajs = root.at("trajectories");
  if (!trajs.is_map()) trajs.fail("expected a map of named trajectories, got " + trajs.describe());
  for (const std::string& key : trajs.keys()) {
    require_folder_name(trajs.at(key), key, "a trajectory name");
    s.trajectories.emplace_back(key, read_reference(trajs.at(key)));
  }
  if (s.trajectories.empty()) trajs.fail("expected at least one trajectory, got none");
  const double jobs = static_cast<double>(s.trajectories.size()) * static_cast<double>(s.controllers.size()) *
                      static_cast<double>(s.trials);
  if (jobs > static_cast<double>(kMaxTrialJobs))
    root.at("trials").fail("expected at most " + std::to_string(kMaxTrialJobs) +
                           " trials in all (trajectories x controllers x trials), got " +
                           std::to_string(static_cast<long>(jobs)));
  if (root.has("paper")) s.paper = read_paper_table(root.at("paper"));
  root.finish();
  return s;
}

std::vector<ExperimentRun> run_experiment_study(const ExperimentStudy& study, const std::string& out_dir, int threads,
                                                const std::function<void()>& on_trial_done) {
  std::vector<ExperimentRun> runs;
  for (const auto& t : study.trajectories)
    for (const auto& c : study.controllers)
      runs.push_back({t.first, c.name, std::vector<TrialMetrics>(static_cast<std::size_t>(study.trials))});
  const std::size_t per_run = static_cast<std::size_t>(study.trials);
  const std::size_t jobs = runs.size() * per_run;
  const GliderModel model(study.settings.model);
  auto trial_dir = [&](std::size_t ri, std::size_t trial) {
    return std::filesystem::path(out_dir) / runs[ri].trajectory / runs[ri].controller / ("trial_" + std::to_string(trial));
  };
  // Every folder is made before any trial starts, on this thread: a path that cannot be made
  // stops the study before it has written anything.
  if (!out_dir.empty())
    for (std::size_t j = 0; j < jobs; ++j) std::filesystem::create_directories(trial_dir(j / per_run, j % per_run));
  parallel_for(jobs, threads, [&](std::size_t j) {
    const std::size_t ri = j / per_run, trial = j % per_run;
    const std::size_t ti = ri / study.controllers.size(), ci = ri % study.controllers.size();
    ExperimentRun& run = runs[ri];
    std::unique_ptr<Controller> controller = make_controller(study.controllers[ci], model);
    std::unique_ptr<CsvLog> log;
    if (!out_dir.empty())
      log = std::make_unique<CsvLog>((trial_dir(ri, trial) / "log.csv").string(),
                                     experiment_log_columns(study.settings.sim.limits));
    // Trial k of a trajectory draws the same noise, current and tank for every controller.
    const std::uint64_t seed = trial_seed(study.seed, static_cast<long>(ti), static_cast<long>(trial));
    run.trials[trial] = run_trial(study.settings, *controller, *study.trajectories[ti].second, seed, log.get());
    if (log) log->close();  // a write error fails the study instead of passing unnoticed
    if (on_trial_done) on_trial_done();
  });
  return runs;
}

Json experiment_rms_json(const std::vector<ExperimentRun>& runs) {
  Json doc = Json::object();
  for (const ExperimentRun& r : runs) {
    Json body = Json::object();
    int completed = 0, at_limit = 0;
    for (const TrialMetrics& t : r.trials) {
      completed += t.completed ? 1 : 0;
      at_limit += t.euler_limit_samples > 0 ? 1 : 0;
    }
    // Means over the trials that completed off the Euler-angle limit (null when there are none).
    auto entry = [](const TrialStatistic& ms) {
      return Json{{"mean", ms.n > 0 ? Json(ms.mean) : Json()}, {"std", ms.n > 1 ? Json(ms.std) : Json()}};
    };
    for (const char* source : {"truth", "estimated"})
      for (const char* m : kMetricNames) {
        const bool truth = std::string(source) == "truth";
        body[truth ? m : std::string(m) + "_estimated"] =
            entry(trial_statistic(r.trials, [&](const TrialMetrics& t) { return metric(truth ? t.truth : t.estimated, m); }));
      }
    body["position_estimation_rms"] =
        entry(trial_statistic(r.trials, [](const TrialMetrics& t) { return t.position_rms_estimation_error; }));
    body["tail_at_limit"] = entry(trial_statistic(r.trials, [](const TrialMetrics& t) { return t.actuators.delta.at_limit; }));
    body["tail_travel_per_minute"] =
        entry(trial_statistic(r.trials, [](const TrialMetrics& t) { return t.actuators.delta.travel_per_minute; }));
    body["max_abs_theta"] = entry(trial_statistic(r.trials, [](const TrialMetrics& t) { return t.max_abs_theta; }));
    body["trials"] = r.trials.size();
    body["completed"] = completed;
    body["euler_limit_trials"] = at_limit;
    doc[r.trajectory][r.controller] = std::move(body);
  }
  return doc;
}

std::string experiment_table_markdown(const ExperimentStudy& study, const std::vector<ExperimentRun>& runs) {
  std::ostringstream o;
  o << "# " << study.name << ": RMS tracking errors over " << study.trials << " trials\n\n";
  if (!study.description.empty()) o << study.description << "\n\n";
  o << "Mean ± standard deviation over trials of the RMS errors against the true state; angles in rad, lengths in m.\n"
    << "xi is computed with c = " << fixed(study.settings.metric_errors.c, 4) << " rad for every controller. "
    << "The paper's Table 3 value follows in parentheses. A trial that did not complete, or whose true or estimated "
       "pitch reached the Euler-angle limit (±85°, where the controllers' Euler-angle model is singular), is left "
       "out of every mean and counted after a ‡. Generated by `glidetrack study "
    << study.file << "`.\n";
  for (const auto& traj : study.trajectories) {
    o << "\n## " << traj.first << "\n\n| error |";
    std::vector<const ExperimentRun*> row;
    for (const ExperimentRun& r : runs)
      if (r.trajectory == traj.first) row.push_back(&r);
    for (const ExperimentRun* r : row) o << " " << r->controller << " |";
    o << "\n|---|";
    for (std::size_t i = 0; i < row.size(); ++i) o << "---|";
    o << "\n";
    auto cell = [](const TrialStatistic& ms, int digits) {
      std::string c = ms.n > 0 ? fixed(ms.mean, digits) + " ± " + fixed(ms.std, digits) : "–";
      if (ms.left_out > 0) c += " ‡" + std::to_string(ms.left_out);
      return c;
    };
    for (const char* source : {"truth", "estimated"}) {
      for (const char* m : kMetricNames) {
        const bool truth = std::string(source) == "truth";
        o << "| " << m << (truth ? "" : " (from estimate)") << " |";
        for (const ExperimentRun* r : row) {
          o << " "
            << cell(trial_statistic(r->trials,
                                    [&](const TrialMetrics& t) { return metric(truth ? t.truth : t.estimated, m); }),
                    4);
          const auto pt = study.paper.find(traj.first);
          if (truth && pt != study.paper.end() && pt->second.count(r->controller))
            o << " (" << fixed(pt->second.at(r->controller).at(m), 4) << ")";
          o << " |";
        }
        o << "\n";
      }
    }
    const std::pair<const char*, std::function<double(const TrialMetrics&)>> extra[] = {
        {"position estimate error [m]", [](const TrialMetrics& t) { return t.position_rms_estimation_error; }},
        {"tail at a range limit [% of steps]", [](const TrialMetrics& t) { return 100.0 * t.actuators.delta.at_limit; }},
        {"tail travel [rad/min]", [](const TrialMetrics& t) { return t.actuators.delta.travel_per_minute; }},
        {"r_p1 at its rate limit [% of steps]",
         [](const TrialMetrics& t) { return 100.0 * t.actuators.rp1.at_rate_limit; }},
        {"max \\|theta\\| [deg]", [](const TrialMetrics& t) { return t.max_abs_theta * 57.29577951308232; }}};
    for (const auto& [label, f] : extra) {
      o << "| " << label << " |";
      for (const ExperimentRun* r : row) o << " " << cell(trial_statistic(r->trials, f), 3) << " |";
      o << "\n";
    }
    o << "| trials completed |";
    for (const ExperimentRun* r : row) {
      int c = 0;
      for (const TrialMetrics& t : r->trials) c += t.completed ? 1 : 0;
      o << " " << c << "/" << r->trials.size() << " |";
    }
    // Trials whose true or estimated pitch reached the Euler-angle limit (model/attitude.h): from
    // there on the controller computed on its Euler-angle model where that model is singular.
    o << "\n| trials at the Euler-angle limit (pitch beyond ±85°) |";
    for (const ExperimentRun* r : row) {
      int c = 0;
      for (const TrialMetrics& t : r->trials) c += t.euler_limit_samples > 0 ? 1 : 0;
      o << " " << c << "/" << r->trials.size() << (c > 0 ? " **(!)**" : "") << " |";
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace glidetrack
