// SPDX-License-Identifier: BSD-3-Clause
// The plant side of every loop: the vehicle model, its actuators, the water current and the
// integrator. Given a command it advances by one integration step, or by the steps of one
// control period. The clock and the commands come from the driver: the simulation loop
// (loop/run_loop.h) for simulations, studies, the benchmark and tuning, and the simulated
// robot server (robot/sim_server.h), which steps on request.
//
// Each step of h: the actuators move toward the command over h (range and rate limits,
// actuators.h), the current evolves over h (water_current.h), then the plant is integrated
// over h with the achieved inputs and the current held: RK4 of the quaternion plant
// (integration/plant_step.h), or Dormand-Prince for reference solutions. This is the only place
// that integrates the plant (tests/architecture/test_loop.cpp keeps it so).
//
// The plant's state is the quaternion form of model/plant_state.h, regular at every attitude.
// What sensors, controllers and logs see is its Euler-angle view (Eq. 1), taken on demand and
// continuous in phi and psi with the view taken before (euler_state()).
#pragma once

#include "glidetrack/actuators/actuators.h"
#include "glidetrack/loop/simulation_settings.h"
#include "glidetrack/loop/water_current.h"
#include "glidetrack/model/glider_model.h"
#include "glidetrack/model/plant_state.h"

namespace glidetrack {

/// How the plant is integrated and what limits its actuators.
struct PlantSettings {
  double dt = 0.01;  ///< integration step [s], > 0
  IntegratorKind integrator = IntegratorKind::kRk4;
  Dopri5Tolerances tolerances;  ///< kDopri5 only
  ActuatorLimits limits = ActuatorLimits::paper();

  /// The plant part of a run's settings.
  static PlantSettings of(const SimulationSettings& s);
};

class PlantSimulator {
 public:
  /// Keeps a reference to the model, which must outlive the simulator. Throws
  /// std::invalid_argument on invalid limits, a non-positive step, or a current with kDopri5.
  PlantSimulator(const GliderModel& model, const PlantSettings& settings, WaterCurrent current = {});

  /// Starts from the Euler-angle state x0 with the actuators at u0, commanded to stay there.
  void reset(const Vector12& x0, const Input& u0);

  /// The command the actuators move toward from now on.
  void set_command(const Input& u) { command_ = u; }

  /// One step of h [s] from time t [s] (see above). Allocates nothing.
  void step(double t, double h);

  /// The n steps of dt of one control period from time t [s]. `between(t_i)` is called at each
  /// instant strictly inside the period, t_i = t + i dt for i = 1..n-1, with the plant at t_i.
  template <typename Between>
  void advance(double t, int n, Between&& between) {
    for (int i = 0; i < n; ++i) {
      step(t + static_cast<double>(i) * settings_.dt, settings_.dt);
      if (i + 1 < n) between(t + static_cast<double>(i + 1) * settings_.dt);
    }
  }
  void advance(double t, int n) {
    advance(t, n, [](double) {});
  }

  /// The Euler-angle state of Eq. (1) now.
  const Vector12& state() const;
  /// The quaternion state of model/plant_state.h now.
  const Vector13& plant_state() const { return xq_; }
  const Input& achieved() const { return achieved_; }
  const Input& command() const { return command_; }
  /// The water current now [m/s, inertial NED].
  const Eigen::Vector3d& current() const { return current_.velocity(); }
  const PlantSettings& settings() const { return settings_; }
  const GliderModel& model() const { return model_; }

  /// Whether the attitude reached the Euler-angle limit (|theta| >= kEulerThetaLimit,
  /// model/attitude.h) at any step since the last call; clears the flag.
  bool take_euler_limit_passed();

 private:
  const GliderModel& model_;
  PlantSettings settings_;
  WaterCurrent current_;
  Vector13 xq_ = Vector13::Zero();
  mutable Vector12 x_ = Vector12::Zero();  // the Euler-angle view, refreshed on demand
  mutable bool x_stale_ = false;
  Input achieved_, command_;
  bool passed_limit_ = false;
};

}  // namespace glidetrack
