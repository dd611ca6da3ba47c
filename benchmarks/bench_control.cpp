// SPDX-License-Identifier: BSD-3-Clause
// Controller update and closed-loop run times (docs/performance.md, "Control").
#include <benchmark/benchmark.h>

#include "glidetrack/control/backstepping.h"
#include "glidetrack/control/lateral_response.h"
#include "glidetrack/control/pid.h"
#include "glidetrack/references/paper_references.h"
#include "glidetrack/simulation/tracking.h"

using namespace glidetrack;

namespace {

State gliding_state() {
  State s;
  s.x << 0.4, 0.3, 0.5, 0.01, -0.7, 0.6, 0.035, 0.002, 0.02, 0.0, 0.001, 0.003;
  return s;
}

BacksteppingConfig proposed_config(BacksteppingLaw law, YawChannel yaw) {
  BacksteppingConfig c;
  c.errors.c = kPi / 9.0;
  c.law = law;
  c.yaw = yaw;
  return c;
}

void run_update(benchmark::State& st, Controller& c) {
  const State s = gliding_state();
  const LinearGlide ref = linear_glide_reference();
  const ControlContext ctx{Input{0.005, 0.02, 0.1}, 0.01};
  double t = 10.0;
  for (auto _ : st) {
    Input u = c.compute(s, ref.sample(t), t, ctx);
    benchmark::DoNotOptimize(u);
    t += 0.01;
  }
}

void BM_ErrorDynamics(benchmark::State& st) {
  const GliderModel model(miniglider_params());
  const State s = gliding_state();
  const ReferenceSample r = linear_glide_reference().sample(10.0);
  ErrorSettings e;
  for (auto _ : st) {
    ErrorDynamics ed = error_dynamics(model, s.x, r, e);
    benchmark::DoNotOptimize(ed);
  }
}
BENCHMARK(BM_ErrorDynamics);

void BM_ProposedUpdate_FullSideslip(benchmark::State& st) {
  const GliderModel model(miniglider_params());
  BacksteppingController c(model, proposed_config(BacksteppingLaw::kFull, YawChannel::kSideslip));
  run_update(st, c);
}
BENCHMARK(BM_ProposedUpdate_FullSideslip);

void BM_ProposedUpdate_FullTurnRate(benchmark::State& st) {
  const GliderModel model(miniglider_params());
  BacksteppingController c(model, proposed_config(BacksteppingLaw::kFull, YawChannel::kTurnRate));
  run_update(st, c);
}
BENCHMARK(BM_ProposedUpdate_FullTurnRate);

// The recommended design: the turn-rate law plus glide-path scheduling, the sink-rate governor,
// the integrators and the current observer.
void BM_RecommendedUpdate(benchmark::State& st) {
  const GliderModel model(miniglider_params());
  BacksteppingConfig k = proposed_config(BacksteppingLaw::kFull, YawChannel::kTurnRate);
  k.glide_path.k_t = 2.0;
  k.glide_path.k_i = 0.01;
  k.glide_path.max_ratio = 0.4;
  k.glide_path.fold_margin = 0.5;
  k.glide_path.depth_allowance = 0.1;
  k.integral.cross_track = 0.01;
  k.current_observer.time_constant = 30.0;
  BacksteppingController c(model, k);
  run_update(st, c);
}
BENCHMARK(BM_RecommendedUpdate);

void BM_LateralResponse(benchmark::State& st) {
  const GliderModel model(miniglider_params());
  const State s = gliding_state();
  for (auto _ : st) {
    LateralResponse r = lateral_response(model, s.x, Input{0.005, 0.02, 0.1});
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_LateralResponse);

void BM_ProposedUpdate_SimplifiedFaithful(benchmark::State& st) {
  const GliderModel model(miniglider_params());
  BacksteppingController c(model, proposed_config(BacksteppingLaw::kSimplified, YawChannel::kFaithful));
  run_update(st, c);
}
BENCHMARK(BM_ProposedUpdate_SimplifiedFaithful);

void BM_PidUpdate(benchmark::State& st) {
  PidController c(PidConfig{});
  run_update(st, c);
}
BENCHMARK(BM_PidUpdate);

// A 600 s closed-loop linear-glide run, control and RK4 at 100 Hz, no log.
void BM_ClosedLoop600s(benchmark::State& st) {
  const GliderModel model(miniglider_params());
  BacksteppingController c(model, proposed_config(BacksteppingLaw::kFull, YawChannel::kSideslip));
  const LinearGlide ref = linear_glide_reference();
  TrackingRunSettings s;
  s.sim.duration = 600.0;
  s.sim.dt = 0.01;
  s.sim.control_period = 0.01;
  s.x0[kV1] = 0.05;
  for (auto _ : st) {
    TrackingResult r = run_tracking(model, c, ref, s, nullptr);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ClosedLoop600s)->Unit(benchmark::kMillisecond);

}  // namespace

#include "glidetrack/simulation/study.h"

namespace {

// The whole simulation study of config/studies/paper_simulation.yaml on two threads:
// 10 runs of 600 s, with (arg 1) or without (arg 0) the per-run CSV logs; no plotting.
void BM_PaperSimulationStudy(benchmark::State& st) {
  const SimulationStudy study = read_simulation_study(
      ConfigNode::load_file(std::string(GLIDETRACK_SOURCE_DIR) + "/config/studies/paper_simulation.yaml"));
  const std::string out = st.range(0) ? "/tmp/glidetrack_bench_study" : "";
  for (auto _ : st) {
    auto runs = run_study(study, out, 2);
    benchmark::DoNotOptimize(runs);
  }
}
BENCHMARK(BM_PaperSimulationStudy)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

#include "glidetrack/simulation/experiment.h"
#include "glidetrack/util/constants.h"

namespace {

// The whole experiment study of config/studies/paper_experiment.yaml (60 trials of 420 s at
// 10 Hz control, model EKF) on two threads, with (arg 1) or without (arg 0) the per-trial CSV
// logs; no plots.
void BM_PaperExperimentStudy(benchmark::State& st) {
  const ExperimentStudy study = read_experiment_study(
      ConfigNode::load_file(std::string(GLIDETRACK_SOURCE_DIR) + "/config/studies/paper_experiment.yaml"));
  const std::string out = st.range(0) ? "/tmp/glidetrack_bench_experiment" : "";
  for (auto _ : st) {
    auto runs = run_experiment_study(study, out, 2);
    benchmark::DoNotOptimize(runs);
  }
}
BENCHMARK(BM_PaperExperimentStudy)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

}  // namespace
