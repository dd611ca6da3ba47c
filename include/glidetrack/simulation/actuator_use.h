// SPDX-License-Identifier: BSD-3-Clause
// How a run uses its actuators, as the robot feels it: the share of control steps each input
// spends at a range limit and at its rate limit, how far it travels per minute, and how often
// it reverses (chatter). Computed from the achieved inputs, one sample per control step.
#pragma once

#include "glidetrack/actuators/actuators.h"

namespace glidetrack {

struct ChannelUse {
  double at_limit = 0.0;              ///< share of samples at the range limit, in [0, 1]
  double at_rate_limit = 0.0;         ///< share of steps moving at the rate limit, in [0, 1]
  double travel_per_minute = 0.0;     ///< sum |du| per minute of run (unit of the channel per min)
  double reversals_per_minute = 0.0;  ///< changes of direction per minute of run
};

/// One ChannelUse per input; all zero for an input the vehicle does not have.
struct ActuatorUse {
  ChannelUse m0, rp1, delta, gamma;
};

/// Accumulates ActuatorUse sample by sample. Allocates nothing.
class ActuatorUseAccumulator {
 public:
  explicit ActuatorUseAccumulator(const ActuatorLimits& limits) : limits_(limits) {}
  /// One sample of the achieved inputs at time t [s] (strictly increasing).
  void add(double t, const Input& achieved);
  ActuatorUse result() const;

 private:
  struct Channel {
    long at_limit = 0, at_rate = 0, reversals = 0;
    double travel = 0.0, last_step = 0.0;
  };
  void add_channel(Channel& c, const ChannelLimits& lim, double value, double previous, double dt);
  ChannelUse channel_result(const Channel& c) const;

  ActuatorLimits limits_;
  Channel m0_, rp1_, delta_, gamma_;
  Input previous_;
  double t0_ = 0.0, t_last_ = 0.0;
  long samples_ = 0;
};

}  // namespace glidetrack
