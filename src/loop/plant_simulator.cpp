// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/loop/plant_simulator.h"

#include <cmath>
#include <stdexcept>

#include "glidetrack/integration/dopri5.h"
#include "glidetrack/integration/plant_step.h"

namespace glidetrack {

PlantSettings PlantSettings::of(const SimulationSettings& s) {
  PlantSettings p;
  p.dt = s.dt;
  p.integrator = s.integrator;
  p.tolerances = s.tolerances;
  p.limits = s.limits;
  return p;
}

PlantSimulator::PlantSimulator(const GliderModel& model, const PlantSettings& settings, WaterCurrent current)
    : model_(model), settings_(settings), current_(std::move(current)) {
  validate(settings_.limits);
  if (!(std::isfinite(settings_.dt) && settings_.dt > 0.0)) throw std::invalid_argument("integration step dt must be > 0");
  if (settings_.integrator == IntegratorKind::kDopri5 && !current_.still())
    throw std::invalid_argument("a water current needs the rk4 integrator");
}

void PlantSimulator::reset(const Vector12& x0, const Input& u0) {
  x_ = x0;
  xq_ = glidetrack::plant_state(x0);
  x_stale_ = false;
  achieved_ = command_ = u0;
  passed_limit_ = false;
}

void PlantSimulator::step(double t, double h) {
  achieved_ = actuator_step(settings_.limits, achieved_, command_, h);
  current_.step(h, xq_[kPlantP + 2]);  // a sheared current at the depth of the step's start
  if (settings_.integrator == IntegratorKind::kDopri5)
    integrate_dopri5(model_, achieved_, xq_, t, t + h, settings_.tolerances);
  else if (current_.still())
    rk4_plant_step(model_, achieved_, xq_, h);
  else
    rk4_plant_step(model_, achieved_, current_.velocity(), xq_, h);
  passed_limit_ = passed_limit_ || euler_domain_left(xq_);
  x_stale_ = true;
}

const Vector12& PlantSimulator::state() const {
  if (x_stale_) {
    x_ = euler_state(xq_, x_);
    x_stale_ = false;
  }
  return x_;
}

bool PlantSimulator::take_euler_limit_passed() {
  const bool passed = passed_limit_;
  passed_limit_ = false;
  return passed;
}

}  // namespace glidetrack
