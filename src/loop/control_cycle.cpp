// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/loop/control_cycle.h"

#include <cmath>
#include <stdexcept>

namespace glidetrack {

void merge_measurements(MeasurementBundle& into, const MeasurementBundle& b) {
  if (b.imu.valid) into.imu = b.imu;
  if (b.depth.valid) into.depth = b.depth;
  if (b.camera.valid) {
    into.camera.valid = true;
    into.camera.t = b.camera.t;
    for (int i = 0; i < b.camera.count && into.camera.count < kMaxTagFixes; ++i)
      into.camera.fixes[static_cast<std::size_t>(into.camera.count++)] = b.camera.fixes[static_cast<std::size_t>(i)];
  }
}

ControlCycle::ControlCycle(Controller& controller, const Reference& reference, const ActuatorLimits& limits,
                           double period, Estimator* estimator, Feedback feedback)
    : controller_(controller),
      reference_(reference),
      limits_(limits),
      period_(period),
      estimator_(estimator),
      feedback_(estimator ? feedback : Feedback::kTruth) {
  validate(limits_);
  if (!(std::isfinite(period) && period > 0.0)) throw std::invalid_argument("control cycle: period must be > 0");
  pending_.clear();
  fused_.clear();
}

void ControlCycle::reset(const State& x0, const Input& u0) {
  if (estimator_) estimator_->reset(x0, 0.0);
  controller_.reset();
  pending_.clear();
  fused_.clear();
  truth_ = x0;
  fed_ = estimator_ && feedback_ == Feedback::kEstimate ? &estimator_->estimate().x : &truth_;
  out_ = CycleResult{};
  out_.command = u0;
}

void ControlCycle::receive(const MeasurementBundle& y) { merge_measurements(pending_, y); }

const State& ControlCycle::observe(double dt, const Input& achieved, const State* truth) {
  fused_ = pending_;
  pending_.clear();
  if (estimator_) estimator_->update(fused_, achieved, dt);
  if (truth) truth_ = *truth;
  if (feedback_ == Feedback::kTruth && !truth)
    throw std::invalid_argument("control cycle: a controller fed the true state needs the true state");
  fed_ = feedback_ == Feedback::kEstimate ? &estimator_->estimate().x : &truth_;
  return *fed_;
}

const CycleResult& ControlCycle::act(double t, const Input& achieved, bool safe) {
  out_.reference = reference_.sample(t);
  out_.controller_ran = false;
  out_.non_finite = false;
  if (safe) {
    out_.command = safe_input(limits_);
    return out_;
  }
  out_.controller_output = controller_.compute(*fed_, out_.reference, t, ControlContext{achieved, period_});
  out_.controller_ran = true;
  const Input& u = out_.controller_output;
  out_.non_finite = !(std::isfinite(u.m0) && std::isfinite(u.rp1) && std::isfinite(u.delta));
  out_.command = clamp_to_range(limits_, u);
  return out_;
}

}  // namespace glidetrack
