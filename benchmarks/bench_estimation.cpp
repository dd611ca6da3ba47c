// SPDX-License-Identifier: BSD-3-Clause
// Estimator costs (docs/estimation.md, "Performance"): one full estimator cycle, its parts, and
// one sensor-suite sample. Allocation-freedom is asserted by tests/estimation/test_estimator_allocation.cpp.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "glidetrack/estimation/estimator.h"
#include "glidetrack/estimation/sensor_suite.h"
#include "glidetrack/estimation/tank.h"

using namespace glidetrack;

namespace {

std::string source(const std::string& rel) { return std::string(GLIDETRACK_SOURCE_DIR) + "/" + rel; }

// A gliding state 3.3 m from the x_max wall and facing it: all nine tags of that wall in view.
Vector12 gliding_state() {
  Vector12 x;
  x << -1.0, 0.05, 0.6, 0.02, -0.05, 0.02, 0.045, -0.001, 0.008, 0.001, 0.0, -0.03;
  return x;
}

SensorConfig bench_sensors() {
  SensorConfig c = load_sensor_config(source("config/sensors/default.yaml"));
  c.camera.dropout_probability = 0.0;
  return c;
}

struct Fixture {
  GliderModel model{miniglider_params()};
  SensorSuite sensors{bench_sensors(), load_tank(source("config/tanks/paper_tank.yaml")), 1};
  std::unique_ptr<Estimator> made;
  Estimator& estimator;
  MeasurementBundle bundle;
  Input u{0.008, 0.015, 0.3};

  // A bundle with all three streams and `fixes` tag fixes, for the estimator of `file`.
  Fixture(int fixes, const std::string& file)
      : made(make_estimator(model, load_estimator_params(source(file)))), estimator(*made) {
    const Vector12 x = gliding_state();
    for (int k = 0; k <= 10; ++k) bundle = sensors.sample(0.1 * k, x);
    bundle.camera.valid = fixes > 0;
    if (bundle.camera.count < fixes) throw std::runtime_error("fewer tags in view than requested");
    bundle.camera.count = fixes;
    State s;
    s.x = x;
    estimator.reset(s);
  }
};

// One Estimator::update() of the paper's pipeline: KF predict, observer RK4 step, `fixes` tag
// updates, depth update, mode logic.
void BM_EstimatorUpdate(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)), "config/sensors/estimator.yaml");
  for (auto _ : state) {
    const Estimate& e = f.estimator.update(f.bundle, f.u, 0.1);
    benchmark::DoNotOptimize(&e);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EstimatorUpdate)->ArgName("fixes")->Arg(0)->Arg(1)->Arg(3)->Arg(8);

// One Estimator::update() of the recommended pipeline (model EKF, 19 states): prediction with
// its Jacobian, IMU, depth and `fixes` tag fixes.
void BM_ModelEkfUpdate(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)), "config/sensors/estimator_ekf.yaml");
  for (auto _ : state) {
    const Estimate& e = f.estimator.update(f.bundle, f.u, 0.1);
    benchmark::DoNotOptimize(&e);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ModelEkfUpdate)->ArgName("fixes")->Arg(0)->Arg(1)->Arg(3)->Arg(8);

// The EKF prediction alone (Jacobian, RK4 mean, covariance).
void BM_ModelEkfPredict(benchmark::State& state) {
  const GliderModel model(miniglider_params());
  ModelEkf ekf(model, ModelEkfParams{});
  ekf.reset(gliding_state());
  const Input u{0.008, 0.015, 0.3};
  for (auto _ : state) {
    ekf.predict(u, 0.1);
    benchmark::DoNotOptimize(ekf.x().data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ModelEkfPredict);

// The Kalman part alone: predict, three tag updates and a depth update.
void BM_KalmanPredictThreeTagsDepth(benchmark::State& state) {
  TagKalmanFilter kf{TagKalmanParams{}};
  kf.reset({0.6, 0.1, 0.4}, 0.05);
  const Eigen::Vector3d p(0.61, 0.09, 0.41);
  for (auto _ : state) {
    kf.predict(0.1);
    kf.update_tag(p, 0.06);
    kf.update_tag(p, 0.04);
    kf.update_tag(p, 0.05);
    kf.update_depth(0.4);
    benchmark::DoNotOptimize(kf.x().data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_KalmanPredictThreeTagsDepth);

// The observer part alone: one RK4 step of Sec. 5.3 (four model derivatives).
void BM_ObserverStep(benchmark::State& state) {
  const GliderModel model(miniglider_params());
  VelocityObserver obs(model, VelocityObserverParams{});
  const Vector12 x = gliding_state();
  obs.reset(x.segment<3>(kV1), x.segment<3>(kX));
  ObserverInput in;
  in.euler = x.segment<3>(kPhi);
  in.w_B = x.segment<3>(kW1);
  in.m0 = 0.008;
  in.delta = 0.3;
  in.z_start = 0.4;
  in.z_end = 0.401;
  in.depth_valid = true;
  for (auto _ : state) {
    obs.step(in, 0.1);
    benchmark::DoNotOptimize(obs.state().data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ObserverStep);

// One SensorSuite::sample() at 10 Hz: history push, IMU, depth and a camera frame over 42 tags.
void BM_SensorSuiteSample(benchmark::State& state) {
  SensorSuite sensors(load_sensor_config(source("config/sensors/default.yaml")),
                      load_tank(source("config/tanks/paper_tank.yaml")), 1);
  const Vector12 x = gliding_state();
  double t = 0.0;
  for (auto _ : state) {
    const MeasurementBundle& y = sensors.sample(t, x);
    benchmark::DoNotOptimize(&y);
    benchmark::ClobberMemory();
    t += 0.1;
  }
}
BENCHMARK(BM_SensorSuiteSample);

}  // namespace
