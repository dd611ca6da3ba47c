// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/loop/water_current.h"

#include <cmath>
#include <stdexcept>

namespace glidetrack {

CurrentModel CurrentModel::steady(const Eigen::Vector3d& c) {
  CurrentModel m;
  if (!c.isZero(0.0)) {
    m.kind = Kind::kConstant;
    m.mean = c;
  }
  return m;
}

CurrentModel CurrentModel::sheared(const Eigen::Vector3d& c0, const Eigen::Vector3d& shear) {
  CurrentModel m = steady(c0);
  if (!shear.isZero(0.0)) {
    m.kind = Kind::kConstant;
    m.mean = c0;
    m.shear = shear;
  }
  return m;
}

void validate(const CurrentModel& m) {
  if (!m.mean.allFinite()) throw std::invalid_argument("the water current must be finite");
  if (!m.shear.allFinite()) throw std::invalid_argument("the current's shear must be finite");
  if (!m.shear.isZero(0.0) && m.kind != CurrentModel::Kind::kConstant)
    throw std::invalid_argument("only a steady current may vary with depth");
  if (m.kind == CurrentModel::Kind::kGaussMarkov) {
    if (!(m.sigma.allFinite() && (m.sigma.array() >= 0.0).all()))
      throw std::invalid_argument("the current's standard deviations must be finite and >= 0");
    if (!(std::isfinite(m.tau) && m.tau > 0.0)) throw std::invalid_argument("the current's tau must be > 0");
  }
}

WaterCurrent::WaterCurrent(const CurrentModel& model, Rng rng, double dt) : model_(model), rng_(rng) {
  validate(model_);
  if (model_.kind == CurrentModel::Kind::kNone) return;
  c_ = model_.mean;
  if (model_.kind != CurrentModel::Kind::kGaussMarkov) return;
  for (int i = 0; i < 3; ++i) c_[i] += model_.sigma[i] * rng_.normal();
  dt_ = dt;
  a_ = std::exp(-dt / model_.tau);
  b_ = std::sqrt(1.0 - a_ * a_);
}

void WaterCurrent::step(double h, double z) {
  if (model_.kind == CurrentModel::Kind::kConstant && !model_.shear.isZero(0.0) && std::isfinite(z))
    c_ = model_.at_depth(z);
  if (model_.kind != CurrentModel::Kind::kGaussMarkov) return;
  double a = a_, b = b_;
  if (h != dt_) {
    a = std::exp(-h / model_.tau);
    b = std::sqrt(1.0 - a * a);
  }
  for (int i = 0; i < 3; ++i) c_[i] = model_.mean[i] + a * (c_[i] - model_.mean[i]) + b * model_.sigma[i] * rng_.normal();
}

}  // namespace glidetrack
