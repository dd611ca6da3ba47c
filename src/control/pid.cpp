// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/control/pid.h"

#include <cmath>
#include <stdexcept>

#include "glidetrack/control/lateral_response.h"
#include "glidetrack/model/kinematics.h"

namespace glidetrack {

void validate(const PidConfig& c) {
  if (const std::string problem = check_params(c); !problem.empty())
    throw std::invalid_argument("pid preset: " + problem);
  validate(c.limits);
}

double pid_update(const PidGains& g, const ChannelLimits& limits, double sign, double error, double error_delta,
                  double dt, bool has_previous, double& integral) {
  const double derivative = (has_previous && dt > 0.0) ? error_delta / dt : 0.0;
  const double trial_integral = integral + error * dt;
  const double u = sign * (g.kp * error + g.ki * trial_integral + g.kd * derivative);
  // Conditional integration: keep the integral unless the output is saturated and the
  // error pushes it further into the limit.
  const bool high = u > limits.max && sign * error > 0.0;
  const bool low = u < limits.min && sign * error < 0.0;
  if (!(high || low) && std::isfinite(trial_integral)) integral = trial_integral;
  return sign * (g.kp * error + g.ki * integral + g.kd * derivative);
}

RollTurnSigns roll_turn_signs(const GliderModel& model) {
  const RollTurnGains g = roll_turn_gains(model);
  return {g.descending > 0.0 ? 1.0 : -1.0, g.climbing > 0.0 ? 1.0 : -1.0};
}

PidController::PidController(PidConfig config, RollTurnSigns roll) : config_(std::move(config)), roll_(roll) {
  validate(config_);
}

void PidController::reset() {
  yaw_ = pitch_ = depth_ = PidLoopState{};
  last_t_ = 0.0;
}

Input PidController::compute(const State& s, const ReferenceSample& ref, double t, const ControlContext& ctx) {
  const Vector12& x = s.x;
  const TrackingErrors e = tracking_errors(x[kX], x[kY], x[kZ], x[kTheta], x[kPsi], ref.P[0], ref.P[1], ref.P[2],
                                           ref.P[3], config_.errors);
  const double dt = yaw_.has_previous ? t - last_t_ : ctx.period;
  last_t_ = t;
  auto loop = [&](PidLoopState& st, const PidGains& g, const ChannelLimits& lim, double sign, double err,
                  bool angle) {
    const double d = angle ? wrap_angle(err - st.previous_error) : err - st.previous_error;
    const double u = pid_update(g, lim, sign, err, d, dt, st.has_previous, st.integral);
    st.previous_error = err;
    st.has_previous = true;
    return u;
  };
  Input u;
  u.m0 = loop(depth_, config_.depth, config_.limits.m0, +1.0, e.e_z, false);
  u.rp1 = loop(pitch_, config_.pitch, config_.limits.rp1, -1.0, e.e_theta, false);
  if (config_.limits.delta.used || !config_.limits.gamma.used) {
    u.delta = loop(yaw_, config_.yaw, config_.limits.delta, -1.0, e.e_psi, true);
  } else {
    // Sinking (down the flight path) or rising: the sign of the depth rate R v.
    const double sink = (rotation_ib(x[kPhi], x[kTheta], x[kPsi]) * x.segment<3>(kV1))[2];
    u.gamma = loop(yaw_, config_.yaw, config_.limits.gamma, sink >= 0.0 ? roll_.descending : roll_.climbing, e.e_psi,
                   true);
  }
  // An error too large to difference leaves the loop's memory non-finite; it starts afresh.
  for (PidLoopState* st : {&depth_, &pitch_, &yaw_})
    if (!std::isfinite(st->previous_error)) *st = PidLoopState{};
  return bounded_command(u, ctx.achieved, config_.limits);
}

}  // namespace glidetrack
