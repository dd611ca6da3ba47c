// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/control/turn_steering.h"

#include <algorithm>
#include <cmath>

#include "glidetrack/actuators/actuators.h"
#include "glidetrack/model/kinematics.h"

namespace glidetrack {

TurnSteering::TurnSteering(const GliderModel& model, const ActuatorLimits& limits)
    : model_(&model), actuator_(turn_actuator(limits)) {
  channel_ = actuator_ == TurnActuator::kTail ? limits.delta : limits.gamma;
  if (actuator_ == TurnActuator::kRollingMass) roll_gain_ = roll_turn_gains(model);
}

void TurnSteering::reset() {
  G_ = 0.0;
  filter_ready_ = false;
  filtered_ = 0.0;
}

void TurnSteering::drop_if_non_finite() {
  if (std::isfinite(G_) && std::isfinite(filtered_)) return;
  reset();
}

bool TurnSteering::update_gain(const Vector12& x, const Input& achieved) {
  Vector12 x_lat = x;
  Input u_lat = achieved;
  if (actuator_ == TurnActuator::kRollingMass) {
    x_lat[kPhi] = x_lat[kV2] = x_lat[kW1] = x_lat[kW3] = 0.0;
    u_lat.gamma = 0.0;
  }
  const LateralResponse lat = lateral_response(*model_, x_lat, u_lat, actuator_);
  if (actuator_ == TurnActuator::kRollingMass) {
    // Near a reversal of the roll's turn (a slow, steep climb) the response is too weak to
    // invert, or of the wrong sense for the glide: a quarter of the gain of the model's steady
    // glide in that sense at this speed stands in, so the law never rolls harder into a turn
    // the glide cannot make.
    const double sink = (rotation_ib(x[kPhi], x[kTheta], x[kPsi]) * x.segment<3>(kV1))[2];
    const double G_glide = (sink >= 0.0 ? roll_gain_.descending : roll_gain_.climbing) * x.segment<3>(kV1).norm();
    const double floor = 0.25 * std::abs(G_glide);
    G_ = lat.psi_rate_gain * G_glide > 0.0 && std::abs(lat.psi_rate_gain) >= floor ? lat.psi_rate_gain
                                                                                    : std::copysign(floor, G_glide);
  } else if (std::abs(lat.psi_rate_gain) > 1e-9) {
    G_ = lat.psi_rate_gain;
  }
  return std::abs(G_) > 1e-9;
}

double TurnSteering::command(double wanted, double budget, double filter, double period, const Input& achieved) {
  const double r_max = std::abs(G_) * budget * std::min(-channel_.min, channel_.max);
  const double psi_dot_d = r_max * std::tanh(wanted / r_max);
  const double u = clamp_to_range(channel_, psi_dot_d / G_);
  if (filter <= 0.0) return u;
  if (!filter_ready_) filtered_ = turn_input(achieved, actuator_);
  filter_ready_ = true;
  filtered_ += (1.0 - std::exp(-period / filter)) * (u - filtered_);
  return filtered_;
}

}  // namespace glidetrack
