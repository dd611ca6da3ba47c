// SPDX-License-Identifier: BSD-3-Clause
// One mission flown five ways (docs/guidance.md, "One mission, five laws"): the square missions
// of config/missions/ (three legs round a square, yo-yoing through a depth band, in a steady
// current across the first and third legs) on the Miniglider (tail) and on Seawing (rolling
// mass), by every law of the vehicle's guidance file: ALOS, ILOS, the project's law, the
// proposed tracking law on a speed-assigned path point, and the same on a clock. Prints each
// run's metrics (simulation/mission_run.h). It checks that no run turns non-finite or reaches
// the Euler limit, and that ALOS reaches every waypoint; it exits 1 otherwise.
//
//   build/example_mission_compare             both vehicles
//   build/example_mission_compare seawing     one
//   build/example_mission_compare seawing --switch-radius 5 --inflection-margin 0
//                                             the ablations of docs/guidance.md
#include <cstdio>
#include <string>
#include <vector>

#include "glidetrack/simulation/mission_file.h"
#include "glidetrack/simulation/mission_run.h"

using namespace glidetrack;

namespace {

const std::string kSource = GLIDETRACK_SOURCE_DIR;

double g_switch_radius = -1.0;      // [m]; < 0: the mission's
double g_inflection_margin = -1.0;  // [rad]; < 0: the guidance file's

bool fly(const std::string& vehicle) {
  MissionFile f = load_mission_file(kSource + "/config/missions/" + vehicle + "_square.yaml");
  if (g_switch_radius > 0.0) f.mission.switch_radius = g_switch_radius;
  const GliderModel model(f.vehicle);
  const MissionPath path(f.mission, f.x0[2]);
  const Mission& m = f.mission;
  std::printf("%s: %s; switch radius %.3g m\n", vehicle.c_str(), f.description.c_str(), m.switch_radius);
  std::printf("%-15s %-17s %9s %9s %9s %9s %7s %8s %8s %9s %9s\n", "law", "end", "rms y_e", "max y_e", "rms e_v",
              "progress", "reached", "time", "pump", "mass", "turn");
  bool ok = true;
  for (PathFollowerConfig law : f.guidance_laws) {
    if (g_inflection_margin >= 0.0) law.los.inflection_margin = law.course.inflection_margin = g_inflection_margin;
    const MissionRunResult r = run_mission(model, model, path, law, f.sim, f.current, f.x0, f.u0);
    const MissionMetrics& mm = r.metrics;
    std::printf("%-15s %-17s %9.3f %9.3f %9.3f %8.0f%% %4d/%-2d %8.0f %6.3f kg %7.3f m %5.1f rad\n",
                law.name.c_str(), to_string(r.reason), mm.rms_cross, mm.max_cross, mm.rms_vertical,
                100.0 * mm.progress / mm.path_length, mm.reached, mm.waypoints, mm.time, mm.pump_travel,
                mm.mass_travel, mm.turn_travel);
    if (r.reason == StopReason::kNonFinite || mm.euler_limit_samples > 0) ok = false;
    if (law.law == GuidanceLaw::kAlos && mm.reached != mm.waypoints) ok = false;
  }
  std::printf("\n");
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  std::string only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--switch-radius" || a == "--inflection-margin") && i + 1 < argc)
      (a == "--switch-radius" ? g_switch_radius : g_inflection_margin) = std::stod(argv[++i]);
    else
      only = a;
  }
  bool ok = true;
  for (const std::string v : {"miniglider", "seawing"})
    if (only.empty() || v == only) ok = fly(v) && ok;
  if (!ok) std::fprintf(stderr, "a run turned non-finite, reached the Euler limit, or ALOS missed a waypoint\n");
  return ok ? 0 : 1;
}
