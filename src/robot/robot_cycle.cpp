// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/robot/robot_cycle.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "glidetrack/util/format.h"

namespace glidetrack {

void to_measurements(const SensorFrame& frame, double t, MeasurementBundle& out) {
  out.clear();
  if (frame.ok(SensorChannel::kAttitude) && frame.ok(SensorChannel::kRates)) {
    out.imu.valid = true;
    out.imu.t = t;
    out.imu.euler = frame.rpy;
    out.imu.w_B = frame.w_B;
  }
  if (frame.ok(SensorChannel::kDepth)) {
    out.depth.valid = true;
    out.depth.t = t;
    out.depth.z = frame.depth;
  }
  if (frame.ok(SensorChannel::kTags)) {
    out.camera.valid = true;
    out.camera.t = t;
    out.camera.count = frame.n_tags;
    for (int i = 0; i < frame.n_tags; ++i)
      out.camera.fixes[static_cast<std::size_t>(i)] = frame.tags[static_cast<std::size_t>(i)];
  }
}

RobotCycle::RobotCycle(Estimator& estimator, Controller& controller, const Reference& reference,
                       const ActuatorWiring& wiring, FailsafeMonitor& failsafe, ErrorSettings metric_errors, double period)
    : estimator_(estimator),
      cycle_(controller, reference, wiring.limits, period, &estimator),
      wiring_(wiring),
      failsafe_(failsafe),
      metric_errors_(metric_errors) {}

void RobotCycle::reset(const State& x0, const Input& u0) {
  cycle_.reset(x0, u0);
  failsafe_.start(0.0);
  achieved_ = u0;
  last_command_ = u0;
  out_ = RobotCycleResult{};
}

void RobotCycle::trigger(FailsafeReason r, double t, const std::string& message) {
  if (failsafe_.active()) return;
  failsafe_.trigger(r, t, message);
  out_.triggered = r;
}

const RobotCycleResult& RobotCycle::step(double t, double dt, const SensorFrame& frame, bool connected) {
  out_.triggered = FailsafeReason::kNone;

  // Actuator positions: as reported, else the actuator model driven by the last command. A
  // reported position outside the actuator's physical range is a fault, and is not used.
  std::string actuator_fault;
  Input reported{};
  if (frame.ok(SensorChannel::kInputs)) {
    reported = from_robot(wiring_, frame.inputs);
    actuator_fault = actuator_reply_fault(reported, wiring_.limits);
  }
  if (frame.ok(SensorChannel::kInputs) && actuator_fault.empty()) {
    achieved_ = reported;
  } else if (dt > 0.0) {
    achieved_ = actuator_step(wiring_.limits, achieved_, last_command_, dt);
  }
  out_.achieved = achieved_;

  if (!connected && !failsafe_.active()) trigger(FailsafeReason::kConnectionLost, t, "no connection to the robot server");
  if (const FailsafeReason r = failsafe_.check_sensors(t, frame); r != FailsafeReason::kNone)
    trigger(r, t, describe_sensor_failsafe(r, failsafe_, t, frame));
  if (!actuator_fault.empty()) trigger(FailsafeReason::kActuatorOutOfRange, t, actuator_fault);

  to_measurements(frame, t, bundle_);
  cycle_.receive(bundle_);
  const State& x_hat = cycle_.observe(dt, achieved_, nullptr);
  if (failsafe_.check_estimate(x_hat.x) != FailsafeReason::kNone) {
    // Millimetres inside any tank; six significant digits for an estimate that has run away
    // (1e300 m would print 300 digits at "%.3f").
    auto metres = [](double v) {
      return std::abs(v) < 1e6 || !std::isfinite(v) ? fixed(v, 3, kInMessage) : significant(v, 6, kInMessage);
    };
    trigger(FailsafeReason::kOutsideTank, t,
            "estimate outside the tank: x = " + metres(x_hat.x[kX]) + ", y = " + metres(x_hat.x[kY]) +
                ", z = " + metres(x_hat.x[kZ]) + " m");
  }

  const CycleResult& r = cycle_.act(t, achieved_, failsafe_.active());
  out_.reference = r.reference;
  const Eigen::Vector4d& P = r.reference.P;
  out_.errors = tracking_errors(x_hat.x[kX], x_hat.x[kY], x_hat.x[kZ], x_hat.x[kTheta], x_hat.x[kPsi], P[0], P[1], P[2],
                                P[3], metric_errors_);
  out_.controller_ran = r.controller_ran;
  if (r.controller_ran) out_.controller_output = r.controller_output;
  if (r.non_finite) {
    char buf[160];
    std::snprintf(buf, sizeof(buf), "non-finite controller output: m0 = %g, rp1 = %g, delta = %g",
                  r.controller_output.m0, r.controller_output.rp1, r.controller_output.delta);
    trigger(FailsafeReason::kNonFiniteCommand, t, buf);
  }
  out_.command = failsafe_.active() ? safe_input(wiring_.limits) : r.command;
  out_.actuators = to_robot(wiring_, out_.command);
  last_command_ = out_.command;
  return out_;
}

}  // namespace glidetrack
