// SPDX-License-Identifier: BSD-3-Clause
// Path-following update and mission run times (docs/performance.md, "Guidance"): one guidance
// law's update on Seawing's square (config/missions/seawing_square.yaml), and the whole mission.
#include <benchmark/benchmark.h>

#include <string>

#include "glidetrack/simulation/mission_file.h"
#include "glidetrack/simulation/mission_run.h"

using namespace glidetrack;

namespace {

const MissionFile& square() {
  static const MissionFile f = load_mission_file(std::string(GLIDETRACK_SOURCE_DIR) + "/config/missions/seawing_square.yaml");
  return f;
}

const PathFollowerConfig& law_named(const std::string& name) {
  for (const PathFollowerConfig& c : square().guidance_laws)
    if (c.name == name) return c;
  throw std::invalid_argument("no law " + name);
}

// One update of the law on a glide along the first leg, 3 m off it.
void BM_PathFollowerUpdate(benchmark::State& st, const std::string& name) {
  const MissionFile& f = square();
  const GliderModel model(f.vehicle);
  const MissionPath path(f.mission, f.x0[2]);
  PathFollower follower(model, path, law_named(name), f.sim.limits);
  Vector12 x = f.x0;
  x[1] = 3.0;
  x[2] = 40.0;
  x[4] = -0.45;
  x[6] = 0.4;
  follower.reset(x);
  ControlContext ctx;
  ctx.period = f.sim.control_period;
  ctx.achieved = Input{0.2, 0.01, 0.0, 0.0};
  double t = 0.0;
  for (auto _ : st) {
    x[0] += 0.04;  // along the leg at 0.4 m/s
    Input u = follower.compute(x, t, ctx);
    benchmark::DoNotOptimize(u);
    t += ctx.period;
  }
}
BENCHMARK_CAPTURE(BM_PathFollowerUpdate, alos, std::string("alos"));
BENCHMARK_CAPTURE(BM_PathFollowerUpdate, backstepping, std::string("backstepping"));

// The whole square (about 8200 s of simulated time at 10 Hz) flown by one law.
void BM_SeawingSquareMission(benchmark::State& st, const std::string& name) {
  const MissionFile& f = square();
  const GliderModel model(f.vehicle);
  const MissionPath path(f.mission, f.x0[2]);
  const PathFollowerConfig& law = law_named(name);
  for (auto _ : st) {
    MissionRunResult r = run_mission(model, model, path, law, f.sim, f.current, f.x0, f.u0);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK_CAPTURE(BM_SeawingSquareMission, alos, std::string("alos"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SeawingSquareMission, backstepping, std::string("backstepping"))->Unit(benchmark::kMillisecond);

}  // namespace
