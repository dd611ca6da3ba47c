// SPDX-License-Identifier: BSD-3-Clause
// One mission flown four ways (docs/guidance.md, "One mission, four laws"): three legs round
// a square, yo-yoing through a depth band, in a steady current across the first leg, on the
// Miniglider (tail) and on Seawing (rolling mass), by ALOS, ILOS, the backstepping law with a
// path parameter, and the same controller tracking the path on a clock. Prints each run's
// metrics (simulation/mission_run.h). It checks that no run turns non-finite or reaches the
// Euler limit, and that ALOS reaches every waypoint; it exits 1 otherwise.
//
//   build/example_mission_compare             both vehicles
//   build/example_mission_compare seawing     one
//   build/example_mission_compare seawing --switch-radius 5 --inflection-margin 0
//                                             the ablations of docs/guidance.md
#include <cstdio>
#include <string>
#include <vector>

#include "glidetrack/control/controller_config.h"
#include "glidetrack/io/vehicle_file.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/simulation/mission_run.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;

namespace {

const std::string kSource = GLIDETRACK_SOURCE_DIR;

// The mission and gains of one vehicle, all distances in units of `L` [m].
struct Setup {
  std::string vehicle, presets;
  double L, speed, glide_deg, band_min, band_max, current, switch_radius, progress_window, time_limit;
};

double g_switch_radius = -1.0;     // [m]; < 0: the setup's
double g_inflection_margin = -1.0; // [rad]; < 0: the default

bool fly(Setup s) {
  if (g_switch_radius > 0.0) s.switch_radius = g_switch_radius;
  const VehicleParams vp = load_vehicle_file(kSource + "/config/vehicles/" + s.vehicle + ".yaml");
  const GliderModel model(vp);
  const ConfigNode root = ConfigNode::load_file(kSource + "/config/controllers/" + s.presets);
  const BacksteppingConfig preset = read_controller_presets(root, {"recommended"}, vp.actuators)[0].backstepping;
  Mission m;
  const double L = s.L;
  m.waypoints = {{0, 0, 0}, {50 * L, 0, 0}, {50 * L, 50 * L, 0}, {0, 50 * L, 0}};
  m.depth_min = s.band_min;
  m.depth_max = s.band_max;
  m.glide_angle = s.glide_deg * kRadPerDeg;
  m.speed = s.speed;
  m.switch_radius = s.switch_radius;
  m.time_limit = s.time_limit;
  m.progress_window = s.progress_window;
  const MissionPath path(m, m.depth_min);
  SimulationSettings sim;
  sim.dt = 0.05;
  sim.control_period = 0.1;
  sim.limits = vp.actuators;
  Vector12 x0 = Vector12::Zero();
  x0[kZ] = m.depth_min;
  x0[kV1] = 0.5 * s.speed;
  const CurrentModel current = CurrentModel::steady({0.0, s.current, 0.0});
  std::printf("%s: 3 legs of %.0f m, yo-yo %.3g-%.3g m at %.0f deg, %.3g m/s; current %.3g m/s east, "
              "switch radius %.3g m\n",
              s.vehicle.c_str(), 50 * L, m.depth_min, m.depth_max, s.glide_deg, s.speed, s.current, s.switch_radius);
  std::printf("%-15s %-17s %9s %9s %9s %9s %7s %8s %8s %9s %9s\n", "law", "end", "rms y_e", "max y_e", "rms e_v",
              "progress", "reached", "time", "pump", "mass", "turn");
  bool ok = true;
  for (const GuidanceLaw law : {GuidanceLaw::kAlos, GuidanceLaw::kIlos, GuidanceLaw::kBackstepping,
                                GuidanceLaw::kPathParameter, GuidanceLaw::kTracking}) {
    PathFollowerConfig c;
    c.name = to_string(law);
    c.law = law;
    c.los.delta_h = c.los.delta_v = L;
    c.los.gamma_h = c.los.gamma_v = 0.02 / L;
    if (g_inflection_margin >= 0.0) c.los.inflection_margin = g_inflection_margin;
    c.autopilot.pitch_frequency = 0.3;
    c.autopilot.k_psi = 0.075;
    c.autopilot.heading_distance = 0.65 * L;
    c.autopilot.turn_filter = 5.0;
    c.speed.distance = 0.5 * L;
    c.course.delta_h = c.course.delta_v = L;
    c.course.k_course = 0.05;
    c.controller = preset;
    const MissionRunResult r = run_mission(model, model, path, c, sim, current, x0, Input{});
    const MissionMetrics& mm = r.metrics;
    std::printf("%-15s %-17s %9.3f %9.3f %9.3f %8.0f%% %4d/%-2d %8.0f %6.3f kg %7.3f m %5.1f rad\n", to_string(law),
                to_string(r.reason), mm.rms_cross, mm.max_cross, mm.rms_vertical, 100.0 * mm.progress / mm.path_length,
                mm.reached, mm.waypoints, mm.time, mm.pump_travel, mm.mass_travel, mm.turn_travel);
    if (r.reason == StopReason::kNonFinite || mm.euler_limit_samples > 0) ok = false;
    if (law == GuidanceLaw::kAlos && mm.reached != mm.waypoints) ok = false;
  }
  std::printf("\n");
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<Setup> setups = {
      {"miniglider", "simulation.yaml", 1.0, 0.05, 40.0, 0.2, 2.0, 0.01, 0.5, 600.0, 6000.0},
      {"seawing", "seawing.yaml", 20.0, 0.4, 30.0, 5.0, 100.0, 0.1, 100.0, 2000.0, 20000.0},
  };
  std::string only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--switch-radius" || a == "--inflection-margin") && i + 1 < argc)
      (a == "--switch-radius" ? g_switch_radius : g_inflection_margin) = std::stod(argv[++i]);
    else
      only = a;
  }
  bool ok = true;
  for (const Setup& s : setups)
    if (only.empty() || s.vehicle == only) ok = fly(s) && ok;
  if (!ok) std::fprintf(stderr, "a run turned non-finite, reached the Euler limit, or ALOS missed a waypoint\n");
  return ok ? 0 : 1;
}
