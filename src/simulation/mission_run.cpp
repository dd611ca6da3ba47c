// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/mission_run.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "glidetrack/util/constants.h"
#include "glidetrack/util/format.h"
#include "glidetrack/loop/plant_simulator.h"
#include "glidetrack/loop/run_loop.h"

namespace glidetrack {

namespace {

constexpr double kProgressShare = 0.1;  // least progress speed, as a share of the glide's U

double horizontal_speed(const SteadyGlide& g) { return g.V * std::cos(g.glide_angle); }

}  // namespace

std::string mission_feasibility(const MissionPath& path, const GlideSchedule& glides, const CurrentModel& current) {
  const Mission& m = path.mission();
  auto mid_depth = [&](int leg) {
    if (m.depth == MissionDepth::kWaypoints && leg < path.legs())
      return 0.5 * (m.waypoints[leg][2] + m.waypoints[leg + 1][2]);
    return 0.5 * (m.depth_min + m.depth_max);
  };
  for (int k = 0; k < path.legs(); ++k) {
    PathErrors e;
    e.leg = k;
    const double U = horizontal_speed(glides.at(e));
    const double a = path.azimuth(path.waypoint_s(k));
    const Eigen::Vector3d c = current.at_depth(mid_depth(k));
    const double along = c[0] * std::cos(a) + c[1] * std::sin(a);
    const double across = -c[0] * std::sin(a) + c[1] * std::cos(a);
    const double progress = std::abs(across) < U ? std::sqrt(U * U - across * across) + along : -1.0;
    if (!(progress >= kProgressShare * U))
      return "leg " + std::to_string(k) + ": the current of " + significant(c.head<2>().norm(), 4, kInMessage) +
             " m/s (" + significant(along, 4, kInMessage) + " along, " + significant(across, 4, kInMessage) +
             " across) leaves a progress speed of " + significant(std::max(progress, 0.0), 4, kInMessage) +
             " m/s, below a tenth of the glide's " + significant(U, 4, kInMessage) + " m/s";
  }
  if (path.has_loiter()) {
    PathErrors e;
    e.leg = path.legs();
    const double U = horizontal_speed(glides.at(e));
    const double c = current.at_depth(mid_depth(path.legs())).head<2>().norm();
    if (!(U - c >= kProgressShare * U))
      return "loiter: the current of " + significant(c, 4, kInMessage) + " m/s leaves less than a tenth of the glide's " +
             significant(U, 4, kInMessage) + " m/s into it";
  }
  return {};
}

MissionColumns MissionColumns::add(LogLayout& layout, GuidanceLaw law) {
  MissionColumns c;
  c.leg = layout.add("leg");
  c.s = layout.add("s");
  c.cross = layout.add("cross_track");
  c.vertical = layout.add("vertical_track");
  c.reached = layout.add("reached");
  c.los = law == GuidanceLaw::kAlos || law == GuidanceLaw::kIlos || law == GuidanceLaw::kBackstepping;
  const bool course = law == GuidanceLaw::kBackstepping;
  if (c.los) {
    c.psi_cmd = layout.add(course ? "chi_cmd" : "psi_cmd");
    c.theta_cmd = layout.add("theta_cmd");
    c.estimate_h = layout.add(law == GuidanceLaw::kAlos ? "beta_hat" : law == GuidanceLaw::kIlos ? "y_int" : "crab");
    c.estimate_v = layout.add(law == GuidanceLaw::kAlos ? "alpha_hat" : law == GuidanceLaw::kIlos ? "z_int" : "alpha");
  } else {
    c.s_ref = layout.add("s_ref");
    c.x_d = layout.add("x_d");
    c.y_d = layout.add("y_d");
    c.z_d = layout.add("z_d");
    c.theta_d = layout.add("theta_d");
  }
  return c;
}

void MissionColumns::fill(double* row, const PathFollower& f) const {
  const FollowerStatus& st = f.status();
  row[leg] = st.errors.leg;
  row[s] = st.errors.s;
  row[cross] = st.errors.cross;
  row[vertical] = st.errors.vertical;
  row[reached] = f.tracker().reached();
  if (los) {
    row[psi_cmd] = st.command.psi;
    row[theta_cmd] = st.command.theta;
    row[estimate_h] = st.estimate_h;
    row[estimate_v] = st.estimate_v;
  } else {
    row[s_ref] = st.s_ref;
    row[x_d] = st.reference.P[0];
    row[y_d] = st.reference.P[1];
    row[z_d] = st.reference.P[2];
    row[theta_d] = st.reference.P[3];
  }
}

LogLayout mission_log_layout(const ActuatorLimits& limits, GuidanceLaw law) {
  LogLayout layout;
  BaseColumns::add(layout, limits);
  MissionColumns::add(layout, law);
  return layout;
}

MissionRunResult run_mission(const GliderModel& plant_model, const GliderModel& model, const MissionPath& path,
                             const PathFollowerConfig& law, const SimulationSettings& sim_in,
                             const CurrentModel& current, const Vector12& x0, const Input& u0,
                             const std::function<void(const LogRow&)>& row_sink) {
  const Mission& m = path.mission();
  SimulationSettings sim = sim_in;
  sim.duration = std::floor(m.time_limit / sim.control_period + 1e-9) * sim.control_period;
  PathFollower follower(model, path, law, sim.limits);
  follower.reset(x0);

  MissionRunResult out;
  MissionMetrics& mm = out.metrics;
  mm.path_length = path.total_length();
  mm.waypoints = static_cast<int>(m.waypoints.size()) - 1;
  const std::string a_priori = mission_feasibility(path, follower.glides(), current);
  mm.feasible_a_priori = a_priori.empty();
  mm.infeasible_reason = a_priori;

  LogLayout layout;
  const BaseColumns base = BaseColumns::add(layout, sim.limits);
  const MissionColumns cols = MissionColumns::add(layout, law.law);
  LogRow row(layout);

  // The progress watchdog: path distance at each control instant over the last window.
  const long window = m.progress_window > 0.0 ? std::lround(m.progress_window / sim.control_period) : 0;
  std::vector<double> history(static_cast<std::size_t>(std::max(window, 1L)), 0.0);
  const double U = horizontal_speed(follower.glides().descending());
  long k = 0;
  double sum_c2 = 0.0, sum_v2 = 0.0, s_max = -1e300;
  bool infeasible = false, done = false;
  ActuatorUseAccumulator use(sim.limits);
  Input previous = u0;

  PlantSimulator plant(plant_model, PlantSettings::of(sim), WaterCurrent(current, Rng(), sim.dt));
  plant.reset(x0, u0);
  ControlContext ctx;
  ctx.period = sim.control_period;
  const SimulationResult r = run_loop(
      plant, sim,
      [&](double t, const Vector12& x, const Input& achieved) {
        ctx.achieved = achieved;
        return follower.compute(x, t, ctx);
      },
      [&](double t, const Vector12& x, const Input& achieved, const Input& command, bool /*euler_limit*/) {
        const PathErrors& e = follower.status().errors;
        sum_c2 += e.cross * e.cross;
        sum_v2 += e.vertical * e.vertical;
        mm.max_cross = std::max(mm.max_cross, std::abs(e.cross));
        mm.max_vertical = std::max(mm.max_vertical, std::abs(e.vertical));
        s_max = std::max(s_max, e.s);
        use.add(t, achieved);
        if (k > 0) {
          mm.pump_travel += std::abs(achieved.m0 - previous.m0);
          mm.mass_travel += std::abs(achieved.rp1 - previous.rp1);
          mm.turn_travel += std::abs(achieved.delta - previous.delta) + std::abs(achieved.gamma - previous.gamma);
        }
        previous = achieved;
        if (row_sink) {
          base.fill(row.data(), t, x, achieved, command);
          cols.fill(row.data(), follower);
          row_sink(row);
        }
        if (window > 0) {
          double& slot = history[static_cast<std::size_t>(k % window)];
          if (k >= window && e.s - slot < kProgressShare * U * m.progress_window && !follower.tracker().done())
            infeasible = true;
          slot = e.s;
        }
        ++k;
        done = follower.tracker().done();
        if (done && mm.time_to_finish < 0.0) mm.time_to_finish = t;
        return done || infeasible;
      },
      [](double) {});

  const double n = static_cast<double>(std::max<long>(r.control_steps, 1));
  mm.rms_cross = std::sqrt(sum_c2 / n);
  mm.rms_vertical = std::sqrt(sum_v2 / n);
  mm.progress = std::max(s_max, 0.0);
  mm.time = r.t_end;
  mm.reached = follower.tracker().reached();
  mm.passed = follower.tracker().passed();
  mm.use = use.result();
  mm.euler_limit_samples = r.euler_limit_samples;
  if (r.reason == StopReason::kNonFinite) {
    out.reason = StopReason::kNonFinite;
    out.message = r.message;
  } else if (done) {
    out.reason = StopReason::kMissionComplete;
    out.message = "mission complete at t = " + significant(mm.time_to_finish, 6, kInMessage) + " s";
  } else if (infeasible) {
    out.reason = StopReason::kInfeasible;
    out.message = "no progress against the current: less than " +
                  significant(kProgressShare * U * m.progress_window, 4, kInMessage) + " m along the path in " +
                  significant(m.progress_window, 6, kInMessage) + " s, at t = " + significant(mm.time, 6, kInMessage) +
                  " s";
    if (mm.infeasible_reason.empty()) mm.infeasible_reason = out.message;
  } else {
    out.reason = StopReason::kCompleted;
    out.message = "time limit reached";
  }
  mm.feasible = mm.feasible_a_priori && out.reason != StopReason::kInfeasible;
  return out;
}

}  // namespace glidetrack
