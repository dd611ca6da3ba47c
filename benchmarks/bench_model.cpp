// SPDX-License-Identifier: BSD-3-Clause
// Model, integrator and simulation-loop costs (docs/performance.md, "Model and simulation").
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "glidetrack/integration/plant_step.h"
#include "glidetrack/integration/rk4.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/loop/log_layout.h"
#include "glidetrack/model/glider_model.h"
#include "glidetrack/model/steady_glide.h"
#include "glidetrack/loop/run_loop.h"

using namespace glidetrack;

namespace {

Vector12 moving_state() {
  Vector12 x;
  x << 0.5, -0.2, 1.0, 0.15, -0.4, 0.3, 0.06, 0.01, 0.005, 0.02, -0.05, 0.04;
  return x;
}

// One evaluation of dX/dt of Eq. (2) in Euler angles (the controllers' model).
void BM_ModelDerivative(benchmark::State& state) {
  const GliderModel model(miniglider_params());
  const Input u{0.01, 0.02, 0.3};
  Vector12 x = moving_state(), d;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x.data());
    model.derivative(x, u, d);
    benchmark::DoNotOptimize(d.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ModelDerivative);

// One classical RK4 step (four derivatives).
void BM_Rk4Step(benchmark::State& state) {
  const GliderModel model(miniglider_params());
  const Input u{0.01, 0.02, 0.3};
  auto sys = [&](const Vector12& xs, Vector12& dxs, double) { model.derivative(xs, u, dxs); };
  const Vector12 x0 = moving_state();
  Vector12 x = x0;
  for (auto _ : state) {
    x = x0;
    benchmark::DoNotOptimize(x.data());
    rk4_step(sys, x, 0.0, 0.01);
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Rk4Step);

// One evaluation of the plant's derivative: Eq. (2) with the attitude as a unit quaternion.
void BM_PlantDerivative(benchmark::State& state) {
  const GliderModel model(miniglider_params());
  const Input u{0.01, 0.02, 0.3};
  Vector13 x = plant_state(moving_state()), d;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x.data());
    model.derivative(x, u, d);
    benchmark::DoNotOptimize(d.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PlantDerivative);

// One RK4 step of the plant (four derivatives and the renormalisation of q).
void BM_PlantRk4Step(benchmark::State& state) {
  const GliderModel model(miniglider_params());
  const Input u{0.01, 0.02, 0.3};
  const Vector13 x0 = plant_state(moving_state());
  Vector13 x = x0;
  for (auto _ : state) {
    x = x0;
    benchmark::DoNotOptimize(x.data());
    rk4_plant_step(model, u, x, 0.01);
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PlantRk4Step);

// The Euler-angle view of the plant's state that controllers and logs see (once per sample).
void BM_EulerStateOfPlant(benchmark::State& state) {
  const Vector12 near = moving_state();
  const Vector13 x = plant_state(near);
  for (auto _ : state) {
    benchmark::DoNotOptimize(x.data());
    Vector12 e = euler_state(x, near);
    benchmark::DoNotOptimize(e.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EulerStateOfPlant);

// Steady-glide solver and its inverse (each includes the stability eigenvalues).
void BM_SolveSteadyGlide(benchmark::State& state) {
  const GliderModel model(miniglider_params());
  for (auto _ : state) {
    const SteadyGlideResult r = solve_steady_glide(model, 0.01, 0.03);
    benchmark::DoNotOptimize(r.glide->theta);
  }
}
BENCHMARK(BM_SolveSteadyGlide)->Unit(benchmark::kMicrosecond);

void BM_InverseSteadyGlide(benchmark::State& state) {
  const GliderModel model(miniglider_params());
  for (auto _ : state) {
    const SteadyGlideResult r = inverse_steady_glide(model, -0.8148, 0.0412);
    benchmark::DoNotOptimize(r.glide->m0);
  }
}
BENCHMARK(BM_InverseSteadyGlide)->Unit(benchmark::kMicrosecond);

// A 600 s open-loop run with RK4 at dt = 0.01 s, logging one 19-column row per control
// period (state.range(1) in ms: 10 gives 60 001 rows, 100 gives 6 001) to a CSV file in /tmp.
// With state.range(0) = 0 the sink formats nothing, which isolates the cost of the log.
void BM_OpenLoopRun600s(benchmark::State& state) {
  const GliderModel model(miniglider_params());
  const SteadyGlide g = *solve_steady_glide(model, 0.01, 0.03).glide;
  SimulationSettings s;
  s.duration = 600.0;
  s.dt = 0.01;
  s.control_period = 1e-3 * static_cast<double>(state.range(1));
  const bool write_csv = state.range(0) != 0;
  const std::string path = "/tmp/glidetrack_bench_open_loop.csv";
  Vector12 x0 = g.state();
  x0[kTheta] += 0.2;
  const Input u{0.01, 0.03, 0.2};
  auto policy = [&](double, const Vector12&, const Input&) { return u; };
  LogLayout layout;
  const BaseColumns base = BaseColumns::add(layout);
  LogRow row(layout);
  long rows = 0;
  for (auto _ : state) {
    SimulationResult r;
    if (write_csv) {
      CsvLog log(path, layout.names());
      r = run_simulation(model, s, x0, u, policy, [&](double t, const Vector12& x, const Input& a, const Input& c) {
        base.fill(row.data(), t, x, a, c);
        log.write_row(row.data(), row.size());
      });
    } else {
      r = run_simulation(model, s, x0, u, policy, [&](double t, const Vector12& x, const Input& a, const Input& c) {
        base.fill(row.data(), t, x, a, c);
        benchmark::DoNotOptimize(row[1]);
      });
    }
    rows = r.control_steps;
    benchmark::DoNotOptimize(r.t_end);
  }
  if (write_csv) std::remove(path.c_str());
  state.SetLabel(std::string(write_csv ? "csv to /tmp, " : "no log, ") + std::to_string(rows) + " rows");
}
BENCHMARK(BM_OpenLoopRun600s)
    ->ArgNames({"csv", "period_ms"})
    ->Args({1, 10})
    ->Args({0, 10})
    ->Args({1, 100})
    ->Args({0, 100})
    ->Unit(benchmark::kMillisecond);

}  // namespace
