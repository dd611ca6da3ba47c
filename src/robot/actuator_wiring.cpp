// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/robot/actuator_wiring.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace glidetrack {

void validate(const ActuatorWiring& w) {
  validate(w.limits);
  const double values[] = {w.map.m0_c,        w.map.m0_s,         w.map.rp1_c,      w.map.rp1_s,
                           w.servo.centre_deg, w.servo.deg_per_rad, w.servo.min_deg, w.servo.max_deg};
  for (double v : values)
    if (!std::isfinite(v)) throw std::invalid_argument("actuator wiring: every value must be finite");
  if (w.map.m0_s == 0.0 || w.map.rp1_s == 0.0) throw std::invalid_argument("actuator wiring: map scales must be non-zero");
  if (w.servo.deg_per_rad == 0.0) throw std::invalid_argument("actuator wiring: servo deg_per_rad must be non-zero");
  if (!(w.servo.min_deg < w.servo.max_deg)) throw std::invalid_argument("actuator wiring: servo needs min_deg < max_deg");
}

RobotActuators to_robot(const ActuatorWiring& w, const Input& u) {
  const Input safe = safe_input(w.limits);
  const Input finite{std::isfinite(u.m0) ? u.m0 : safe.m0, std::isfinite(u.rp1) ? u.rp1 : safe.rp1,
                     std::isfinite(u.delta) ? u.delta : safe.delta};
  const Input c = clamp_to_range(w.limits, finite);
  const double mu_mass = std::clamp(mu_from_rp1(w.map, c.rp1), 0.0, 1.0);
  const double mu_pump = std::clamp(mu_from_m0(w.map, c.m0), 0.0, 1.0);
  const double servo = std::clamp(w.servo.centre_deg + w.servo.deg_per_rad * c.delta, w.servo.min_deg, w.servo.max_deg);
  return RobotActuators{100.0 * mu_mass, 100.0 * mu_pump, servo};
}

Input from_robot(const ActuatorWiring& w, const RobotActuators& a) {
  return Input{m0_from_mu(w.map, a.pump_pct / 100.0), rp1_from_mu(w.map, a.mass_pct / 100.0),
               (a.servo_deg - w.servo.centre_deg) / w.servo.deg_per_rad};
}

}  // namespace glidetrack
