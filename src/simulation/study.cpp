// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/study.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "glidetrack/io/scenario_file.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/references/reference_reader.h"
#include "glidetrack/simulation/plant.h"
#include "glidetrack/util/format.h"
#include "glidetrack/util/parallel.h"

namespace glidetrack {

namespace {

const char* const kMetricNames[] = {"e_z", "e_rho", "e_theta", "xi"};

double metric(const TrackingMetrics& m, const std::string& name) {
  if (name == "e_z") return m.e_z;
  if (name == "e_rho") return m.e_rho;
  if (name == "e_theta") return m.e_theta;
  return m.xi;
}

}  // namespace

void require_folder_name(const ConfigNode& at, const std::string& name, const char* what) {
  const bool allowed = !name.empty() && name.size() <= 64 && name[0] != '.' &&
                       name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-.") ==
                           std::string::npos;
  if (!allowed)
    at.fail(std::string("expected ") + what +
            " of letters, digits, '_', '-' and '.' (at most 64, not starting with '.'; it names an output folder), got '" +
            name + "'");
}

std::vector<std::string> read_controller_names(const ConfigNode& list, const ConfigNode& presets_root,
                                               const std::string& presets_file) {
  std::vector<std::string> names;
  const std::vector<ConfigNode> elements = list.elements();
  if (elements.empty()) list.fail("expected at least one controller name, got an empty sequence");
  std::vector<std::string> known;
  if (presets_root.has("controllers") && presets_root.at("controllers").is_map())
    known = presets_root.at("controllers").keys();
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const ConfigNode& e = elements[i];
    const std::string name = e.as_string();
    require_folder_name(e, name, "a controller name");
    for (std::size_t j = 0; j < i; ++j)
      if (names[j] == name)
        e.fail("expected each controller once, got '" + name + "' again (first at " + elements[j].path() + ")");
    if (!known.empty() && std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list_text;
      for (const std::string& k : known) list_text += (list_text.empty() ? "" : ", ") + k;
      e.fail("expected a controller preset of " + presets_file + " (" + list_text + "), got '" + name + "'");
    }
    names.push_back(name);
  }
  return names;
}

PaperTable read_paper_table(const ConfigNode& paper) {
  PaperTable table;
  for (const std::string& traj : paper.keys()) {
    const ConfigNode t = paper.at(traj);
    for (const std::string& ctl : t.keys()) {
      const ConfigNode row = t.at(ctl);
      row.allow_keys({"e_z", "e_rho", "e_theta", "xi"});
      for (const char* m : kMetricNames) table[traj][ctl][m] = row.get_non_negative(m);
      row.finish();
    }
  }
  return table;
}

SimulationStudy read_simulation_study(const ConfigNode& root) {
  root.allow_keys({"kind", "name", "description", "vehicle", "plant", "controller_presets", "controllers",
                   "initial_state", "metrics", "trajectories", "paper", "duration", "integration", "control_period",
                   "control_rate", "actuator_limits"});
  SimulationStudy s;
  s.file = root.file();
  if (root.get_choice("kind", {"simulation"}) != "simulation") root.fail("expected kind: simulation");
  s.name = root.get_string("name");
  s.description = root.get_string_or("description", "");
  s.vehicle = load_vehicle_file(root.get_file("vehicle"));
  s.plant = s.vehicle;
  if (root.has("plant")) s.plant = read_plant(root.at("plant"), s.vehicle);
  const GliderModel model(s.vehicle);
  s.run.sim = read_simulation_settings(root, s.vehicle.actuators);
  const InitialCondition ic = read_initial_state(root.at("initial_state"), model);
  s.run.x0 = ic.x;
  s.run.u0 = ic.achieved;

  const ConfigNode metrics = root.at("metrics");
  metrics.allow_keys({"xi_c", "eps0", "l"});
  s.run.metric_errors.c = metrics.get_double("xi_c", 0.0, 1.5707963267948966 - 1e-9);
  s.run.metric_errors.eps0 = metrics.get_double_or("eps0", s.run.metric_errors.eps0);
  s.run.metric_errors.l = metrics.get_double_or("l", s.run.metric_errors.l);
  metrics.finish();

  const std::string presets_path = root.get_file("controller_presets");
  const ConfigNode presets = ConfigNode::load_file(presets_path);
  const std::vector<std::string> names = read_controller_names(root.at("controllers"), presets, presets_path);
  s.controllers = read_controller_presets(presets, names, s.run.sim.limits);

  const ConfigNode trajs = root.at("trajectories");
  if (!trajs.is_map()) trajs.fail("expected a map of named trajectories, got " + trajs.describe());
  for (const std::string& key : trajs.keys()) {
    require_folder_name(trajs.at(key), key, "a trajectory name");
    s.trajectories.emplace_back(key, read_reference(trajs.at(key)));
  }
  if (s.trajectories.empty()) trajs.fail("expected at least one trajectory, got none");

  if (root.has("paper")) s.paper = read_paper_table(root.at("paper"));
  root.finish();
  return s;
}

std::vector<StudyRun> run_study(const SimulationStudy& study, const std::string& out_dir, int threads,
                                const std::function<void()>& on_run_done) {
  const GliderModel model(study.vehicle);
  const GliderModel plant(study.plant);
  std::vector<StudyRun> runs;
  for (const auto& traj : study.trajectories)
    for (const auto& ctl : study.controllers) runs.push_back({traj.first, ctl.name, {}, {}});
  // Every folder is made before any run starts, on this thread: a path that cannot be made
  // stops the study before it has written anything.
  if (!out_dir.empty()) {
    for (StudyRun& r : runs) {
      const std::filesystem::path dir = std::filesystem::path(out_dir) / r.trajectory / r.controller;
      std::filesystem::create_directories(dir);
      r.log_path = (dir / "log.csv").string();
    }
  }
  parallel_for(runs.size(), threads, [&](std::size_t i) {
    StudyRun& r = runs[i];
    const std::size_t ti = i / study.controllers.size();
    const std::size_t ci = i % study.controllers.size();
    std::unique_ptr<Controller> controller = make_controller(study.controllers[ci], model);
    std::unique_ptr<CsvLog> log;
    if (!r.log_path.empty()) log = std::make_unique<CsvLog>(r.log_path, tracking_log_columns(study.run.sim.limits));
    r.result = run_tracking(plant, *controller, *study.trajectories[ti].second, study.run, log.get());
    if (log) log->close();  // a write error fails the study instead of passing unnoticed
    if (on_run_done) on_run_done();
  });
  return runs;
}

Json rms_json(const std::vector<StudyRun>& runs) {
  Json doc = Json::object();
  for (const StudyRun& r : runs) {
    const TrackingMetrics& m = r.result.metrics;
    doc[r.trajectory][r.controller] = {{"e_z", m.e_z},
                                       {"e_rho", m.e_rho},
                                       {"e_theta", m.e_theta},
                                       {"xi", m.xi},
                                       {"final_e_rho", m.final_e_rho},
                                       {"max_e_rho", m.max_e_rho},
                                       {"completed", r.result.run.reason == StopReason::kCompleted},
                                       {"euler_limit_samples", r.result.run.euler_limit_samples}};
  }
  return doc;
}

std::string table_markdown(const SimulationStudy& study, const std::vector<StudyRun>& runs) {
  std::ostringstream o;
  o << "# " << study.name << ": RMS tracking errors\n\n";
  if (!study.description.empty()) o << study.description << "\n\n";
  o << "Angles in rad, lengths in m. xi is computed with c = " << fixed(study.run.metric_errors.c, 4)
    << " rad for every controller. Each cell reads `glidetrack (paper)`.\n"
    << "Generated by `glidetrack study " << study.file << "`.\n";
  for (const auto& traj : study.trajectories) {
    const std::string& tk = traj.first;
    o << "\n## " << tk << "\n\n| error |";
    std::vector<const StudyRun*> row;
    for (const StudyRun& r : runs)
      if (r.trajectory == tk) row.push_back(&r);
    for (const StudyRun* r : row) o << " " << r->controller << " |";
    o << "\n|---|";
    for (std::size_t i = 0; i < row.size(); ++i) o << "---|";
    o << "\n";
    for (const char* m : kMetricNames) {
      o << "| " << m << " |";
      for (const StudyRun* r : row) {
        o << " " << fixed(metric(r->result.metrics, m), 4);
        const auto pt = study.paper.find(tk);
        if (pt != study.paper.end()) {
          const auto pc = pt->second.find(r->controller);
          if (pc != pt->second.end()) o << " (" << fixed(pc->second.at(m), 4) << ")";
        }
        o << " |";
      }
      o << "\n";
    }
    o << "| final e_rho |";
    for (const StudyRun* r : row) o << " " << fixed(r->result.metrics.final_e_rho, 3) << " |";
    o << "\n| completed |";
    for (const StudyRun* r : row) o << " " << (r->result.run.reason == StopReason::kCompleted ? "yes" : "no") << " |";
    // Where the controller's pitch reached the Euler-angle limit (model/attitude.h) it computed
    // on its Euler-angle model where that model is singular.
    o << "\n| Euler-angle limit (pitch beyond ±85°) |";
    for (const StudyRun* r : row) {
      if (r->result.run.euler_limit_samples == 0) o << " no |";
      else
        o << " **from t = " << fixed(r->result.run.t_euler_limit, 1) << " s** |";
    }
    o << "\n";
    // The paper's headline comparison: proposed e_rho over the better of baseline and PID.
    const StudyRun *p = nullptr, *b = nullptr, *q = nullptr;
    for (const StudyRun* r : row) {
      if (r->controller == "proposed") p = r;
      if (r->controller == "baseline") b = r;
      if (r->controller == "pid") q = r;
    }
    if (p && b && q) {
      const double ratio = p->result.metrics.e_rho / std::min(b->result.metrics.e_rho, q->result.metrics.e_rho);
      o << "\ne_rho(proposed) / min(e_rho(baseline), e_rho(pid)) = " << fixed(ratio, 3);
      const auto pt = study.paper.find(tk);
      if (pt != study.paper.end() && pt->second.count("proposed") && pt->second.count("baseline") &&
          pt->second.count("pid")) {
        const double pr = pt->second.at("proposed").at("e_rho") /
                          std::min(pt->second.at("baseline").at("e_rho"), pt->second.at("pid").at("e_rho"));
        o << " (paper " << fixed(pr, 3) << ")";
      }
      o << "\n";
    }
  }
  return o.str();
}

}  // namespace glidetrack
