// SPDX-License-Identifier: BSD-3-Clause
// Wiring of the physical inputs (m0, rp1, delta) to the Miniglider's actuators (Sec. 5.1).
//
//   sliding-mass actuator:  rp1 = (mu - rp1_c) * rp1_s   ->  mass % = 100 mu
//   syringe-pump actuator:  m0  = (mu - m0_c)  * m0_s    ->  pump % = 100 mu
//   tail servo:             servo deg = centre_deg + deg_per_rad * delta
//
// with mu in [0, 1] the normalised linear-actuator position (actuators.h: mu_from_m0,
// mu_from_rp1). Commands are clamped twice: first into the physical ranges of
// ActuatorLimits, then mu into [0, 1] and the servo into its travel.
#pragma once

#include "glidetrack/actuators/actuators.h"
#include "glidetrack/model/state.h"
#include "glidetrack/model/vehicle_params.h"
#include "glidetrack/robot/sensor_frame.h"

namespace glidetrack {

/// Tail servo calibration.
struct ServoMap {
  double centre_deg = 0.0;                          ///< servo angle at delta = 0 [deg]
  double deg_per_rad = 57.295779513082320876798;    ///< servo degrees per rad of tail angle; < 0 if reversed
  double min_deg = -115.0;                          ///< servo travel [deg], min < max; the default
                                                    ///< covers the Sec. 4.1 tail range of +-1.92 rad (110 deg)
  double max_deg = 115.0;
};

struct ActuatorWiring {
  ActuatorMap map;                                 ///< Sec. 5.1 maps (vehicle file)
  ServoMap servo;
  ActuatorLimits limits = ActuatorLimits::paper(); ///< physical ranges the commands are clamped to
};

/// Throws std::invalid_argument on a zero scale, a non-finite value or min >= max.
void validate(const ActuatorWiring& w);

/// Actuator command for input u. Every channel is clamped into its range; a non-finite
/// channel is replaced by its safe value (safe_input), so the result is always finite.
RobotActuators to_robot(const ActuatorWiring& w, const Input& u);

/// The physical inputs of reported or commanded actuator positions (the inverse maps).
Input from_robot(const ActuatorWiring& w, const RobotActuators& a);

}  // namespace glidetrack
