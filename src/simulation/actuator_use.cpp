// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/actuator_use.h"

#include <cmath>

namespace glidetrack {

void ActuatorUseAccumulator::add_channel(Channel& c, const ChannelLimits& lim, double value, double previous,
                                         double dt) {
  if (!lim.used) return;
  const double span = lim.max - lim.min;
  if (value >= lim.max - 1e-9 * span || value <= lim.min + 1e-9 * span) ++c.at_limit;
  if (samples_ == 0) return;
  const double step = value - previous;
  c.travel += std::abs(step);
  if (std::abs(step) >= (1.0 - 1e-6) * lim.rate * dt) ++c.at_rate;
  // A reversal: a move against the last move of more than a millionth of the range.
  if (std::abs(step) > 1e-6 * span) {
    if (c.last_step != 0.0 && (step > 0.0) != (c.last_step > 0.0)) ++c.reversals;
    c.last_step = step;
  }
}

void ActuatorUseAccumulator::add(double t, const Input& u) {
  const double dt = samples_ == 0 ? 0.0 : t - t_last_;
  if (samples_ == 0) t0_ = t;
  add_channel(m0_, limits_.m0, u.m0, previous_.m0, dt);
  add_channel(rp1_, limits_.rp1, u.rp1, previous_.rp1, dt);
  add_channel(delta_, limits_.delta, u.delta, previous_.delta, dt);
  add_channel(gamma_, limits_.gamma, u.gamma, previous_.gamma, dt);
  previous_ = u;
  t_last_ = t;
  ++samples_;
}

ChannelUse ActuatorUseAccumulator::channel_result(const Channel& c) const {
  ChannelUse r;
  if (samples_ == 0) return r;
  const double minutes = (t_last_ - t0_) / 60.0;
  r.at_limit = static_cast<double>(c.at_limit) / static_cast<double>(samples_);
  if (samples_ > 1) r.at_rate_limit = static_cast<double>(c.at_rate) / static_cast<double>(samples_ - 1);
  if (minutes > 0.0) {
    r.travel_per_minute = c.travel / minutes;
    r.reversals_per_minute = static_cast<double>(c.reversals) / minutes;
  }
  return r;
}

ActuatorUse ActuatorUseAccumulator::result() const {
  return {channel_result(m0_), channel_result(rp1_), channel_result(delta_), channel_result(gamma_)};
}

}  // namespace glidetrack
