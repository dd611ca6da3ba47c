// SPDX-License-Identifier: BSD-3-Clause
// Test harness: the real plant (GliderModel + run_simulation) on an open-loop yo-yo spiral inside
// the paper tank, sensed by SensorSuite and estimated by Estimator.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "glidetrack/estimation/ekf_estimator.h"
#include "glidetrack/estimation/estimator.h"
#include "glidetrack/estimation/paper_estimator.h"
#include "glidetrack/estimation/sensor_suite.h"
#include "glidetrack/estimation/tank.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/model/steady_glide.h"
#include "glidetrack/loop/run_loop.h"
#include "glidetrack/util/constants.h"

namespace glidetrack::test {

inline std::string source_path(const std::string& relative) {
  return std::string(GLIDETRACK_SOURCE_DIR) + "/" + relative;
}
inline Tank paper_tank() { return load_tank(source_path("config/tanks/paper_tank.yaml")); }
inline SensorConfig default_sensors() { return load_sensor_config(source_path("config/sensors/default.yaml")); }
inline EstimatorParams default_estimator() { return load_estimator_params(source_path("config/sensors/estimator.yaml")); }
inline EstimatorParams ekf_estimator() { return load_estimator_params(source_path("config/sensors/estimator_ekf.yaml")); }

/// The key path of the error that an estimator file of config/sensors/ reports once the first
/// `from` in it is replaced by `to`; "(no error)" if it loads, "(no 'from')" if `from` is absent.
inline std::string estimator_error_key(const std::string& file, const std::string& from, const std::string& to) {
  std::FILE* f = std::fopen(source_path("config/sensors/" + file).c_str(), "rb");
  std::string s;
  char buf[4096];
  for (std::size_t n; f && (n = std::fread(buf, 1, sizeof buf, f)) > 0;) s.append(buf, n);
  if (f) std::fclose(f);
  const std::size_t at = s.find(from);
  if (at == std::string::npos) return "(no '" + from + "')";
  s.replace(at, from.size(), to);
  try {
    parse_estimator_params(ConfigNode::parse(s, file));
  } catch (const ConfigError& e) {
    return e.key_path();
  }
  return "(no error)";
}

constexpr double kDeg = kRadPerDeg;

/// Open-loop yo-yo spiral: the tail held at delta, (m0, rp1) = +-(m0, rp1) switching sign every
/// half_period, so the robot sinks and rises between about 0.15 m and 1.15 m depth while it
/// circles (radius about 0.7 m) inside the tank. It starts in the steady glide of (m0, rp1).
struct YoYoSpiral {
  double m0 = 0.008;         // [kg]
  double rp1 = 0.015;        // [m]
  double delta = 0.6;        // [rad]
  double half_period = 40.0; // [s]
  Eigen::Vector3d p0{0.5, 0.8, 0.15};
  double psi0 = 0.5;

  Input at(double t) const {
    const long k = static_cast<long>(std::floor(t / half_period));
    const double s = (k % 2 == 0) ? 1.0 : -1.0;
    return {s * m0, s * rp1, delta};
  }
  Vector12 initial_state(const GliderModel& model) const {
    const SteadyGlideResult g = solve_steady_glide(model, m0, rp1);
    if (!g) throw std::runtime_error("no steady glide for the spiral: " + g.reason);
    return g.glide->state(p0, psi0);
  }
};

struct PipelineOptions {
  YoYoSpiral spiral;
  double duration = 300.0;        // [s]
  double control_period = 0.1;    // estimator period [s]
  SensorConfig sensors = default_sensors();
  EstimatorParams estimator = default_estimator();
  std::uint64_t seed = 7;
  /// Model used by the estimator's observer; the plant's (Table 1) when empty.
  std::optional<VehicleParams> estimator_vehicle;
  /// Fault injection: may edit each cycle's bundle before the estimator sees it.
  std::function<void(double t, MeasurementBundle& y)> fault;
};

struct PipelineSample {
  double t = 0.0;
  Vector12 truth;
  Estimate est;
  MeasurementBundle bundle;

  double position_error() const { return (est.x.p_I() - truth.segment<3>(kX)).norm(); }
  double yaw_error() const { return wrap_angle(est.x.psi() - truth[kPsi]); }
  double velocity_error() const { return (est.x.v_B() - truth.segment<3>(kV1)).norm(); }
};

/// Runs plant, sensors and estimator; one sample per estimator cycle from t = 0.
inline std::vector<PipelineSample> run_pipeline(const PipelineOptions& o) {
  const GliderModel plant(miniglider_params());
  const GliderModel estimator_model(o.estimator_vehicle ? *o.estimator_vehicle : miniglider_params());
  SensorSuite sensors(o.sensors, paper_tank(), o.seed);
  const std::unique_ptr<Estimator> made = make_estimator(estimator_model, o.estimator);
  Estimator& estimator = *made;
  const Vector12 x0 = o.spiral.initial_state(plant);
  State s0;
  s0.x = x0;
  estimator.reset(s0);

  SimulationSettings settings;
  settings.duration = o.duration;
  settings.dt = 0.01;
  settings.control_period = o.control_period;
  std::vector<PipelineSample> out;
  out.reserve(static_cast<std::size_t>(o.duration / o.control_period) + 2);
  const SimulationResult r = run_simulation(
      plant, settings, x0, o.spiral.at(0.0),
      [&](double t, const Vector12&, const Input&) { return o.spiral.at(t); },
      [&](double t, const Vector12& x, const Input& achieved, const Input&) {
        MeasurementBundle y = sensors.sample(t, x);
        if (o.fault) o.fault(t, y);
        PipelineSample s;
        s.t = t;
        s.truth = x;
        s.bundle = y;
        // The first cycle, at t = 0, fuses the first measurements without propagating.
        s.est = estimator.update(y, achieved, t == 0.0 ? 0.0 : o.control_period);
        out.push_back(s);
      });
  if (r.reason != StopReason::kCompleted) throw std::runtime_error("plant run failed: " + r.message);
  return out;
}

/// Samples with t in [t0, t1).
inline std::vector<PipelineSample> window(const std::vector<PipelineSample>& run, double t0, double t1) {
  std::vector<PipelineSample> w;
  for (const PipelineSample& s : run)
    if (s.t >= t0 - 1e-9 && s.t < t1 - 1e-9) w.push_back(s);
  return w;
}

}  // namespace glidetrack::test
