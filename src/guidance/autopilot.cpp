// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/guidance/autopilot.h"

#include <cmath>
#include <stdexcept>

#include "glidetrack/actuators/actuators.h"
#include "glidetrack/model/kinematics.h"

namespace glidetrack {

Autopilot::Autopilot(const GliderModel& model, const ActuatorLimits& limits, const AutopilotGains& gains)
    : model_(model), limits_(limits), g_(gains), steer_(model, limits) {
  if (const std::string problem = check_params(g_); !problem.empty())
    throw std::invalid_argument("autopilot: " + problem);
  validate(limits_);
}

void Autopilot::reset() {
  steer_.reset();
  sigma_ = 0.0;
}

double Autopilot::steer(const Vector12& x, double wanted, const ControlContext& ctx) {
  if (x.segment<3>(kV1).norm() < g_.v_min) return steer_.centred();
  if (!steer_.update_gain(x, ctx.achieved)) return 0.0;
  return steer_.command(wanted, g_.turn_budget, g_.turn_filter, ctx.period, ctx.achieved);
}

Input Autopilot::compute(const Vector12& x, const AttitudeCommand& c, const ControlContext& ctx) {
  const double V = x.segment<3>(kV1).norm();
  const double k = std::min(g_.k_psi, V / g_.heading_distance);
  Input u;
  (steer_.actuator() == TurnActuator::kTail ? u.delta : u.gamma) = steer(x, c.r + k * wrap_angle(c.psi - x[kPsi]), ctx);
  return finish(x, u, c, ctx);
}

Input Autopilot::compute_with_yaw_rate(const Vector12& x, double yaw_rate, const AttitudeCommand& c,
                                       const ControlContext& ctx) {
  Input u;
  (steer_.actuator() == TurnActuator::kTail ? u.delta : u.gamma) = steer(x, yaw_rate, ctx);
  return finish(x, u, c, ctx);
}

Input Autopilot::finish(const Vector12& x, Input u, const AttitudeCommand& c, const ControlContext& ctx) {
  u.m0 = c.m0;
  // Pitch: the movable mass about the steady glide's, by the wanted pitch acceleration over the
  // model's input gain with the buoyancy and the tail that will act over the next period.
  Input at = ctx.achieved;
  at.m0 = channel_step(limits_.m0, ctx.achieved.m0, c.m0, ctx.period);
  if (limits_.delta.used) at.delta = channel_step(limits_.delta, ctx.achieved.delta, u.delta, ctx.period);
  const InputAffineAccel acc = model_.input_affine(x, at);
  const double w = g_.pitch_frequency, zeta = g_.pitch_damping;
  const double theta_dot = std::cos(x[kPhi]) * x[kW2] - std::sin(x[kPhi]) * x[kW3];
  const double e = wrap_angle(c.theta - x[kTheta]);
  const double k_i = g_.pitch_integral * zeta * w * w * w;
  const double wanted = w * w * e + 2.0 * zeta * w * (c.q - theta_dot) + k_i * sigma_;
  const double b = acc.B(4, 1);
  u.rp1 = std::abs(b) > 1e-12 ? c.rp1 + wanted / b : c.rp1;
  const Input cmd = bounded_command(u, ctx.achieved, limits_);
  // The integral holds while the movable mass is held at a range limit (no wind-up).
  if (cmd.rp1 == u.rp1 && std::isfinite(e)) sigma_ += e * ctx.period;
  if (!std::isfinite(sigma_)) sigma_ = 0.0;
  return cmd;
}

}  // namespace glidetrack
