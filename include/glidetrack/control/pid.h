// SPDX-License-Identifier: BSD-3-Clause
// PID tracking controller of Sec. 4.1: three independent loops
//   e_psi -> delta, e_theta -> rp1, e_z -> m0.
// Signs follow from the model (docs/control.md):
//   m0    = +PID(e_z)      more depth wanted -> heavier (m0 > 0 sinks)
//   rp1   = -PID(e_theta)  more pitch wanted -> mass aft (rp1 > 0 pitches nose down)
//   delta = -PID(e_psi)    more yaw wanted   -> negative tail angle (delta > 0 turns to -psi
//                          through the sideslip path, see docs/notation.md)
//   gamma = s PID(e_psi)   for a vehicle with no tail that turns by rolling its movable mass,
//                          s the sign of the steady yaw rate per rad of gamma on the vehicle's
//                          model (RollTurnSigns), one for the dive and one for the climb, since
//                          which way a roll turns depends on the vehicle and its glide: Seawing
//                          rolled to port (gamma > 0) turns to starboard, diving and climbing,
//                          through its sideslip and Munk moment.
// The derivative acts on the measured error (backward difference between updates, yaw
// error wrapped). The integrators use conditional integration: a step that would push a
// saturated output further into its limit is not integrated, so they do not wind up.
#pragma once

#include <string>

#include "glidetrack/actuators/actuators.h"
#include "glidetrack/control/controller.h"
#include "glidetrack/control/tracking_errors.h"
#include "glidetrack/io/param_schema.h"
#include "glidetrack/model/glider_model.h"

namespace glidetrack {

/// Gains of one loop; the units are those of the loop's input per its error (PidConfig).
struct PidGains {
  double kp = 0.0, ki = 0.0, kd = 0.0;
};

template <>
struct ParamSchema<PidGains> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using G = PidGains;
    v.field(number("kp", &G::kp, "input/error", non_negative(), "proportional gain"));
    v.field(number("ki", &G::ki, "input/(error s)", non_negative(), "integral gain"));
    v.field(number("kd", &G::kd, "input s/error", non_negative(), "derivative gain, on the measured error"));
  }
};

struct PidConfig {
  std::string name = "pid";
  PidGains yaw{1.0, 0.001, 1.0};
  PidGains pitch{1.0, 0.0, 2.0};
  PidGains depth{1.0, 0.0, 10.0};
  ErrorSettings errors;  ///< e_psi regularisation (c is unused by the law)
  ActuatorLimits limits = ActuatorLimits::paper();
};

/// A pid preset of config/controllers/*.yaml, in reading order.
template <>
struct ParamSchema<PidConfig> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using C = PidConfig;
    v.not_a_parameter(not_a_parameter("name", &C::name, "the preset's key in its file"));
    v.block(block("yaw", &C::yaw, "the loop e_psi [rad] -> delta [rad]"));
    v.block(block("pitch", &C::pitch, "the loop e_theta [rad] -> rp1 [m]"));
    v.block(block("depth", &C::depth, "the loop e_z [m] -> m0 [kg]"));
    v.block(block("regularisation", "errors", &C::errors, "the e_psi regularisation of Sec. 4.1").optional());
    v.not_a_parameter(not_a_parameter("limits", &C::limits, "the vehicle's actuator limits, from the run's file"));
  }
};

/// Throws std::invalid_argument naming the first setting outside its range (ParamSchema above),
/// and on invalid actuator limits.
void validate(const PidConfig& config);

/// One loop: state of the integrator and the previous error.
struct PidLoopState {
  double integral = 0.0;
  double previous_error = 0.0;
  bool has_previous = false;
};

/// One PID update with conditional-integration anti-windup. `sign` maps the loop output
/// to the input; `error_delta` is e - e_prev (wrapped for angles). Pure function.
double pid_update(const PidGains& g, const ChannelLimits& limits, double sign, double error, double error_delta,
                  double dt, bool has_previous, double& integral);

/// The sign of the steady yaw rate per rad of gamma on a steady dive and a steady climb.
struct RollTurnSigns {
  double descending = 1.0, climbing = -1.0;
};

/// The RollTurnSigns of `model`: the signs of roll_turn_gains() (lateral_response.h).
/// std::invalid_argument if it has no such glide or no steady turning response there.
RollTurnSigns roll_turn_signs(const GliderModel& model);

class PidController final : public Controller {
 public:
  /// `roll` is used only by a vehicle that turns by rolling its movable mass (roll_turn_signs()).
  explicit PidController(PidConfig config, RollTurnSigns roll = {});
  Input compute(const State& x, const ReferenceSample& ref, double t, const ControlContext& ctx) override;
  void reset() override;
  std::unique_ptr<Controller> clone() const override { return std::make_unique<PidController>(*this); }
  std::string name() const override { return config_.name; }
  const PidConfig& config() const { return config_; }

 private:
  PidConfig config_;
  RollTurnSigns roll_;
  PidLoopState yaw_, pitch_, depth_;
  double last_t_ = 0.0;
};

}  // namespace glidetrack
