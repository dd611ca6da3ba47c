// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/error_budget.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "glidetrack/references/reference_reader.h"
#include "glidetrack/simulation/study.h"
#include "glidetrack/util/format.h"
#include "glidetrack/util/parallel.h"

namespace glidetrack {

namespace {

// The metrics each table reports, with how to read them from a trial.
struct Metric {
  const char* key;    // budget.json name
  const char* label;  // table heading
  int digits;
  double scale;  // table unit per SI unit
  double (*get)(const TrialMetrics&);
};

const Metric kMetrics[] = {
    {"e_rho", "RMS e_rho [m]", 3, 1.0, [](const TrialMetrics& t) { return t.truth.e_rho; }},
    {"e_z", "RMS e_z [m]", 4, 1.0, [](const TrialMetrics& t) { return t.truth.e_z; }},
    {"tail_at_limit", "tail at a range limit [% of steps]", 1, 100.0,
     [](const TrialMetrics& t) { return t.actuators.delta.at_limit; }},
    {"tail_travel", "tail travel [rad/min]", 2, 1.0,
     [](const TrialMetrics& t) { return t.actuators.delta.travel_per_minute; }},
    {"tail_reversals", "tail reversals [1/min]", 1, 1.0,
     [](const TrialMetrics& t) { return t.actuators.delta.reversals_per_minute; }},
    {"max_abs_theta", "max \\|theta\\| [deg]", 1, 57.29577951308232, [](const TrialMetrics& t) { return t.max_abs_theta; }},
};

}  // namespace

ErrorBudget read_error_budget(const ConfigNode& root) {
  root.allow_keys({"kind", "name", "description", "experiment", "trajectories", "rows"});
  ErrorBudget b;
  b.file = root.file();
  root.get_choice("kind", {"error_budget"});
  b.name = root.get_string("name");
  b.description = root.get_string_or("description", "");
  b.experiment = read_experiment_study(ConfigNode::load_file(root.get_file("experiment")));
  ExperimentStudy& e = b.experiment;
  if (root.has("trajectories")) {
    const ConfigNode trajs = root.at("trajectories");
    if (!trajs.is_map()) trajs.fail("expected a map of named trajectories, got " + trajs.describe());
    e.trajectories.clear();
    for (const std::string& key : trajs.keys()) {
      require_folder_name(trajs.at(key), key, "a trajectory name");
      e.trajectories.emplace_back(key, read_reference(trajs.at(key)));
    }
    if (e.trajectories.empty()) trajs.fail("expected at least one trajectory, got none");
  }
  const ConfigNode presets = ConfigNode::load_file(e.controller_presets);
  const ConfigNode rows = root.at("rows");
  for (const ConfigNode& n : rows.elements()) {
    n.allow_keys({"name", "feedback", "plant", "current", "sensor_noise", "estimator", "controllers", "sensitivity",
                  "compare_to"});
    BudgetRow r;
    r.name = n.get_string("name");
    // The name heads a row of table.md: a '|' or a line break would split the table.
    const bool printable = !r.name.empty() && r.name.size() <= 80 &&
                           std::all_of(r.name.begin(), r.name.end(), [](char c) {
                             const auto u = static_cast<unsigned char>(c);
                             return c != '|' && u >= 0x20 && u != 0x7f;
                           });
    if (!printable)
      n.at("name").fail("expected a row name of 1 to 80 printable characters without '|' (it heads a row of table.md), got " +
                        n.at("name").describe());
    r.feedback = n.get_choice("feedback", {"truth", "estimate"}) == "truth" ? Feedback::kTruth : Feedback::kEstimate;
    r.perturbed_plant = n.get_choice("plant", {"nominal", "perturbed"}) == "perturbed";
    r.current = n.get_bool("current");
    if (n.has("sensor_noise")) {
      r.camera_noise = r.imu_noise = r.pressure_noise = false;
      for (const ConfigNode& s : n.at("sensor_noise").elements()) {
        const std::string stream = s.as_string();
        if (stream == "camera") r.camera_noise = true;
        else if (stream == "imu") r.imu_noise = true;
        else if (stream == "pressure") r.pressure_noise = true;
        else s.fail("expected one of camera, imu, pressure");
      }
    } else if (r.feedback == Feedback::kEstimate) {
      n.fail("expected the key sensor_noise (a list of camera, imu, pressure) in a row with feedback: estimate");
    }
    r.estimator = e.settings.estimator;
    if (n.has("estimator")) {
      r.estimator_file = n.get_file("estimator");
      r.estimator = load_estimator_params(r.estimator_file);
    }
    r.controllers = e.controllers;
    if (n.has("controllers")) {
      const ConfigNode map = n.at("controllers");
      for (const std::string& column : map.keys()) {
        auto it = std::find_if(r.controllers.begin(), r.controllers.end(),
                               [&](const ControllerSpec& c) { return c.name == column; });
        if (it == r.controllers.end()) map.at(column).fail("expected a controller column of the experiment");
        const std::string preset = map.get_string(column);
        // An unknown preset is this row's mistake, not the presets file's.
        const ConfigNode known = presets.at("controllers");
        if (!known.is_map() || !known.has(preset))
          map.at(column).fail("expected a controller preset of " + e.controller_presets + ", got '" + preset + "'");
        *it = read_controller_presets(presets, {preset}, e.settings.sim.limits).front();
      }
    }
    r.sensitivity = n.get_bool_or("sensitivity", false);
    r.compare_to = static_cast<int>(b.rows.size()) - 1;
    if (n.has("compare_to")) {
      const std::string base = n.get_string("compare_to");
      auto it = std::find_if(b.rows.begin(), b.rows.end(), [&](const BudgetRow& x) { return x.name == base; });
      if (it == b.rows.end()) n.at("compare_to").fail("expected the name of an earlier row");
      r.compare_to = static_cast<int>(it - b.rows.begin());
    }
    for (const BudgetRow& x : b.rows)
      if (x.name == r.name) n.at("name").fail("expected a row name not used before");
    b.rows.push_back(std::move(r));
  }
  if (b.rows.empty()) rows.fail("expected at least one row, got none");
  const double jobs = static_cast<double>(b.rows.size()) * static_cast<double>(e.trajectories.size()) *
                      static_cast<double>(e.controllers.size()) * static_cast<double>(e.trials);
  if (jobs > static_cast<double>(kMaxTrialJobs))
    rows.fail("expected at most " + std::to_string(kMaxTrialJobs) +
              " trials in all (rows x trajectories x controllers x trials), got " + std::to_string(static_cast<long>(jobs)));
  root.finish();
  return b;
}

ExperimentSettings row_settings(const ErrorBudget& budget, const BudgetRow& row) {
  ExperimentSettings s = budget.experiment.settings;
  s.feedback = row.feedback;
  if (!row.perturbed_plant) s.plant = s.model;
  if (!row.current) s.current = CurrentModel{};
  const SensorConfig nominal = s.sensors;
  s.sensors = nominal.noise_free();
  if (row.camera_noise) s.sensors.camera = nominal.camera;
  if (row.imu_noise) s.sensors.imu = nominal.imu;
  if (row.pressure_noise) s.sensors.pressure = nominal.pressure;
  s.estimator = row.estimator;
  return s;
}

ErrorBudgetResult run_error_budget(const ErrorBudget& budget, int threads) {
  const ExperimentStudy& e = budget.experiment;
  const std::size_t n_rows = budget.rows.size(), n_traj = e.trajectories.size(), n_ctl = e.controllers.size();
  const std::size_t n_trials = static_cast<std::size_t>(e.trials);
  ErrorBudgetResult out;
  out.cells.assign(n_rows, std::vector<std::vector<BudgetCell>>(n_traj, std::vector<BudgetCell>(n_ctl)));
  std::vector<ExperimentSettings> settings;
  for (const BudgetRow& r : budget.rows) settings.push_back(row_settings(budget, r));
  for (auto& row : out.cells)
    for (auto& traj : row)
      for (BudgetCell& c : traj) c.trials.resize(n_trials);
  const GliderModel model(e.settings.model);
  const std::size_t jobs = n_rows * n_traj * n_ctl * n_trials;
  parallel_for(jobs, threads, [&](std::size_t j) {
    const std::size_t trial = j % n_trials, pair = (j / n_trials) % (n_traj * n_ctl), row = j / (n_trials * n_traj * n_ctl);
    const std::size_t ti = pair / n_ctl, ci = pair % n_ctl;
    const BudgetRow& r = budget.rows[row];
    BudgetCell& cell = out.cells[row][ti][ci];
    std::unique_ptr<Controller> controller = make_controller(r.controllers[ci], model);
    const std::uint64_t seed = trial_seed(e.seed, static_cast<long>(ti), static_cast<long>(trial));  // paired, as in the study
    CommandSensitivity* probe = r.sensitivity && trial == 0 ? &cell.sensitivity : nullptr;
    cell.trials[trial] = run_trial(settings[row], *controller, *e.trajectories[ti].second, seed, nullptr, probe);
  });
  return out;
}

Json error_budget_json(const ErrorBudget& budget, const ErrorBudgetResult& result) {
  const ExperimentStudy& e = budget.experiment;
  Json doc = Json::object();
  doc["name"] = budget.name;
  doc["trials"] = e.trials;
  doc["controllers"] = Json::array();
  for (const ControllerSpec& c : e.controllers) doc["controllers"].push_back(c.name);
  doc["trajectories"] = Json::array();
  for (const auto& t : e.trajectories) doc["trajectories"].push_back(t.first);
  doc["rows"] = Json::array();
  for (std::size_t ri = 0; ri < budget.rows.size(); ++ri) {
    const BudgetRow& r = budget.rows[ri];
    Json row = Json::object();
    row["name"] = r.name;
    row["feedback"] = r.feedback == Feedback::kTruth ? "truth" : "estimate";
    row["compare_to"] = r.compare_to >= 0 ? Json(budget.rows[static_cast<std::size_t>(r.compare_to)].name) : Json();
    Json& results = row["results"] = Json::object();
    for (std::size_t ti = 0; ti < e.trajectories.size(); ++ti)
      for (std::size_t ci = 0; ci < e.controllers.size(); ++ci) {
        const BudgetCell& cell = result.cells[ri][ti][ci];
        Json c = Json::object();
        c["preset"] = r.controllers[ci].name;
        // Means over the trials that completed off the Euler-angle limit (null when there are none).
        for (const Metric& m : kMetrics) {
          const TrialStatistic ms = trial_statistic(cell.trials, m.get);
          c[m.key] = {{"mean", ms.n > 0 ? Json(ms.mean) : Json()}, {"std", ms.n > 1 ? Json(ms.std) : Json()}};
        }
        Json err = Json::array();
        for (int s = 0; s < 12; ++s) {
          const TrialStatistic es =
              trial_statistic(cell.trials, [s](const TrialMetrics& t) { return t.estimate_error_rms[s]; });
          err.push_back(es.n > 0 ? Json(es.mean) : Json());
        }
        c["estimate_error_rms"] = std::move(err);
        c["left_out_trials"] = trial_statistic(cell.trials, kMetrics[0].get).left_out;
        if (r.sensitivity) {
          Json sens = Json::array();
          const Eigen::Matrix<double, 3, 12> rms = cell.sensitivity.rms();
          for (int u = 0; u < 3; ++u) {
            Json line = Json::array();
            for (int s = 0; s < 12; ++s) line.push_back(rms(u, s));
            sens.push_back(std::move(line));
          }
          c["command_sensitivity"] = std::move(sens);
        }
        results[e.trajectories[ti].first][e.controllers[ci].name] = std::move(c);
      }
    doc["rows"].push_back(std::move(row));
  }
  return doc;
}

std::string error_budget_markdown(const ErrorBudget& budget, const ErrorBudgetResult& result) {
  const ExperimentStudy& e = budget.experiment;
  const std::size_t n_ctl = e.controllers.size();
  std::ostringstream o;
  o << "# " << budget.name << "\n\n";
  if (!budget.description.empty()) o << budget.description << "\n\n";
  o << "Each row adds one cause to the row it builds on, or changes one part of the full loop (ablations). Each "
    << "cell is the mean over " << e.trials << " trials of the experiment study `" << e.file
    << "`, with its seeds; tracking errors against the true state. A trial that did not complete, or whose true or "
       "estimated pitch reached the Euler-angle limit (±85°, where the controllers' Euler-angle model is singular), "
       "is left out of the mean and counted after a ‡. Generated by `glidetrack study "
    << budget.file << "`.\n";

  auto row_label = [&](const BudgetRow& r) {
    std::string s = r.name;
    std::vector<std::string> swaps;
    for (std::size_t c = 0; c < n_ctl; ++c)
      if (r.controllers[c].name != e.controllers[c].name)
        swaps.push_back(e.controllers[c].name + ": " + r.controllers[c].name);
    if (!swaps.empty()) {
      s += " (";
      for (std::size_t k = 0; k < swaps.size(); ++k) s += (k ? ", " : "") + swaps[k];
      s += ")";
    }
    return s;
  };
  auto cell_text = [&](const BudgetCell& cell, const Metric& m) {
    const TrialStatistic ms = trial_statistic(cell.trials, m.get);
    std::string s = ms.n > 0 ? fixed(ms.mean * m.scale, m.digits) : "–";
    if (ms.left_out > 0) s += " ‡" + std::to_string(ms.left_out);
    return s;
  };

  for (std::size_t ti = 0; ti < e.trajectories.size(); ++ti) {
    o << "\n## " << e.trajectories[ti].first << "\n";
    // Tracking and actuator use: one table per metric group, columns per controller.
    for (const auto& group : {std::vector<int>{0, 1}, std::vector<int>{2, 3, 4}, std::vector<int>{5}}) {
      o << "\n| row |";
      for (int mi : group)
        for (std::size_t c = 0; c < n_ctl; ++c) o << " " << kMetrics[mi].label << ", " << e.controllers[c].name << " |";
      o << "\n|---|";
      for (std::size_t k = 0; k < group.size() * n_ctl; ++k) o << "---|";
      o << "\n";
      for (std::size_t ri = 0; ri < budget.rows.size(); ++ri) {
        o << "| " << row_label(budget.rows[ri]) << " |";
        for (int mi : group)
          for (std::size_t c = 0; c < n_ctl; ++c) o << " " << cell_text(result.cells[ri][ti][c], kMetrics[mi]) << " |";
        o << "\n";
      }
    }
    // The cost of each row against the row it is compared with.
    o << "\nCost of each row against the row it builds on (change of mean RMS e_rho [m] and of tail travel "
         "[rad/min]):\n\n| row | against |";
    for (std::size_t c = 0; c < n_ctl; ++c) o << " e_rho, " << e.controllers[c].name << " |";
    for (std::size_t c = 0; c < n_ctl; ++c) o << " travel, " << e.controllers[c].name << " |";
    o << "\n|---|---|";
    for (std::size_t k = 0; k < 2 * n_ctl; ++k) o << "---|";
    o << "\n";
    for (std::size_t ri = 0; ri < budget.rows.size(); ++ri) {
      const int base = budget.rows[ri].compare_to;
      if (base < 0) continue;
      o << "| " << row_label(budget.rows[ri]) << " | " << budget.rows[static_cast<std::size_t>(base)].name << " |";
      for (int mi : {0, 3})
        for (std::size_t c = 0; c < n_ctl; ++c) {
          const TrialStatistic now = trial_statistic(result.cells[ri][ti][c].trials, kMetrics[mi].get);
          const TrialStatistic before =
              trial_statistic(result.cells[static_cast<std::size_t>(base)][ti][c].trials, kMetrics[mi].get);
          const double d = now.mean - before.mean;
          if (now.n == 0 || before.n == 0)
            o << " – |";
          else
            o << " " << signed_fixed(d, kMetrics[mi].digits) << " |";
        }
      o << "\n";
    }
    // Estimation errors of the rows that feed the controllers the estimate (mean over controllers).
    o << "\nRMS estimate error per state (rows with feedback from the estimate; mean over controllers and "
         "trials), angles in deg and deg/s:\n\n| row |";
    for (const char* s : kStateNames) o << " " << s << " |";
    o << "\n|---|";
    for (int s = 0; s < 12; ++s) o << "---|";
    o << "\n";
    for (std::size_t ri = 0; ri < budget.rows.size(); ++ri) {
      if (budget.rows[ri].feedback != Feedback::kEstimate) continue;
      o << "| " << row_label(budget.rows[ri]) << " |";
      for (int s = 0; s < 12; ++s) {
        double sum = 0.0;
        int n = 0;
        for (std::size_t c = 0; c < n_ctl; ++c) {
          const TrialStatistic ms = trial_statistic(result.cells[ri][ti][c].trials,
                                         [s](const TrialMetrics& t) { return t.estimate_error_rms[s]; });
          if (ms.n > 0) {
            sum += ms.mean;
            ++n;
          }
        }
        const bool angle = (s >= kPhi && s <= kPsi) || s >= kW1;
        const double v = n > 0 ? sum / n * (angle ? 57.29577951308232 : 1.0) : std::nan("");
        o << " " << (angle ? fixed(v, 2) : (s < 3 ? fixed(v, 3) : fixed(v * 1000.0, 2) + " mm/s")) << " |";
      }
      o << "\n";
    }
  }

  // Command sensitivities: d(delta)/d(x_j) and its product with the estimate error of x_j.
  bool any = false;
  for (const BudgetRow& r : budget.rows) any = any || r.sensitivity;
  if (any) {
    o << "\n## Sensitivity of the tail command to the estimate\n\n"
      << "RMS over trial 0 of d(delta_cmd)/d(x_j) (rad per unit of x_j: m, rad, m/s, rad/s), each estimate moved "
         "alone at every control step of a clone of the running controller, and below it the product with the RMS "
         "estimate error of x_j: a first-order share of the tail command's noise [rad].\n";
    for (std::size_t ti = 0; ti < e.trajectories.size(); ++ti) {
      o << "\n### " << e.trajectories[ti].first << "\n\n| row, controller | |";
      for (const char* s : kStateNames) o << " " << s << " |";
      o << "\n|---|---|";
      for (int s = 0; s < 12; ++s) o << "---|";
      o << "\n";
      for (std::size_t ri = 0; ri < budget.rows.size(); ++ri) {
        const BudgetRow& r = budget.rows[ri];
        if (!r.sensitivity) continue;
        for (std::size_t c = 0; c < n_ctl; ++c) {
          const BudgetCell& cell = result.cells[ri][ti][c];
          const Eigen::Matrix<double, 3, 12> rms = cell.sensitivity.rms();
          const Vector12 err = cell.trials.front().estimate_error_rms;
          o << "| " << r.name << ", " << r.controllers[c].name << " | d(delta)/dx |";
          for (int s = 0; s < 12; ++s) o << " " << significant(rms(2, s), 3) << " |";
          o << "\n| | × error |";
          for (int s = 0; s < 12; ++s) o << " " << significant(rms(2, s) * err[s], 2) << " |";
          o << "\n";
        }
      }
    }
  }
  return o.str();
}

}  // namespace glidetrack
