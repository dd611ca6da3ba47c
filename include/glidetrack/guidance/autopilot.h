// SPDX-License-Identifier: BSD-3-Clause
// The inner loops a guidance law feeds (docs/guidance.md, "Inner loops"), the same on every
// vehicle:
//   - buoyancy: the net buoyancy of the steady glide the path asks for (descending or climbing,
//     at the mission's glide angle and speed), switched at each inflection: the pump moves only
//     there, as a field glider's does;
//   - pitch: the movable mass about the steady glide's position r_ss (the feed-forward of the
//     command), moved by the pitch acceleration asked for over the model's pitch acceleration
//     per metre of mass shift b = d(w2_dot)/d(rp1) (Eq. 5's input gain at the state):
//       rp1 = r_ss + (w_theta^2 ssa(theta_d - theta) + 2 zeta_theta w_theta (q_d - theta_dot)
//                     + k_i sigma) / b,   sigma_dot = ssa(theta_d - theta),
//       k_i = share zeta_theta w_theta^3,
//     a PID whose gains are set in frequency, the same on every vehicle. The integral takes up
//     what the steady glide gets wrong of the plant (the third-order loop is Hurwitz for
//     share < 2) and holds while the mass is at a limit. The model's hydrodynamic moments are
//     not inverted: far outside the glide (a stall, a pitch past 60 deg at no speed) they are
//     extrapolated beyond their fit, and an inversion of them held the Miniglider's mass at a
//     limit, nose up, in a perturbed plant;
//   - heading: the tail or the rolling mass by a wanted yaw rate
//       psi_dot_d = r_d + k ssa(psi_d - psi),   k = min(k_psi, V / heading_distance),
//     held by the steady lateral response (control/turn_steering.h).
// Allocates nothing in compute().
#pragma once

#include "glidetrack/control/controller.h"
#include "glidetrack/control/turn_steering.h"
#include "glidetrack/io/param_schema.h"
#include "glidetrack/model/glider_model.h"
#include "glidetrack/model/steady_glide.h"

namespace glidetrack {

struct AutopilotGains {
  double pitch_frequency = 0.5;  ///< w_theta [rad/s]
  double pitch_damping = 1.0;    ///< zeta_theta [1]
  double pitch_integral = 0.25;  ///< share: k_i = share zeta_theta w_theta^3 [1]
  double k_psi = 0.1;            ///< heading gain [1/s]
  double heading_distance = 5.0; ///< the heading gain is at most V / heading_distance [m]
  double turn_budget = 0.6;      ///< share of the turning actuator's range the wanted yaw rate may use
  double turn_filter = 2.0;      ///< time constant of the filter on the turning command [s]; 0: none
  double v_min = 0.002;          ///< below this speed the turning actuator is centred [m/s]
};

template <>
struct ParamSchema<AutopilotGains> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using G = AutopilotGains;
    v.field(number("pitch_frequency", &G::pitch_frequency, "rad/s", positive(),
                   "natural frequency w_theta of the linearised pitch loop"));
    v.field(number("pitch_damping", &G::pitch_damping, "1", positive(), "damping ratio of the pitch loop").optional());
    v.field(number("pitch_integral", &G::pitch_integral, "1", in_closed_open(0.0, 2.0),
                   "integral gain of the pitch loop as a share of zeta_theta w_theta^3; below 2 (Hurwitz)")
                .optional());
    v.field(number("k_psi", &G::k_psi, "1/s", positive(), "heading-error gain of the wanted yaw rate"));
    v.field(number("heading_distance", &G::heading_distance, "m", positive(),
                   "the heading gain is at most V / heading_distance"));
    v.field(number("turn_budget", &G::turn_budget, "1", in_open_closed(0.0, 1.0),
                   "share of the turning actuator's range the wanted yaw rate may use")
                .optional());
    v.field(number("turn_filter", &G::turn_filter, "s", non_negative(),
                   "time constant of the filter on the turning command; 0: none")
                .optional());
    v.field(number("v_min", &G::v_min, "m/s", positive(), "below this speed the turning actuator is centred")
                .optional());
  }
};

/// What the guidance asks of the inner loops.
struct AttitudeCommand {
  double psi = 0.0;    ///< heading [rad]
  double r = 0.0;      ///< its rate [rad/s]
  double theta = 0.0;  ///< pitch [rad]
  double q = 0.0;      ///< its rate [rad/s]
  double m0 = 0.0;     ///< net buoyancy [kg]
  double rp1 = 0.0;    ///< feed-forward of the movable mass: the steady glide's [m]
};

class Autopilot {
 public:
  /// Keeps a reference to `model`. Throws std::invalid_argument on bad gains.
  Autopilot(const GliderModel& model, const ActuatorLimits& limits, const AutopilotGains& gains);
  void reset();
  /// The inputs for command c at state x, within the actuator ranges.
  Input compute(const Vector12& x, const AttitudeCommand& c, const ControlContext& ctx);
  /// The same with the wanted yaw rate [rad/s] given instead of a heading: the turning actuator
  /// holds it (a law that closes its own heading or course loop); c.psi and c.r are not used.
  Input compute_with_yaw_rate(const Vector12& x, double yaw_rate, const AttitudeCommand& c, const ControlContext& ctx);
  const AutopilotGains& gains() const { return g_; }

 private:
  Input finish(const Vector12& x, Input u, const AttitudeCommand& c, const ControlContext& ctx);
  double steer(const Vector12& x, double wanted, const ControlContext& ctx);

  const GliderModel& model_;
  ActuatorLimits limits_;
  AutopilotGains g_;
  TurnSteering steer_;
  double sigma_ = 0.0;  // integral of the pitch error [rad s]
};

}  // namespace glidetrack
