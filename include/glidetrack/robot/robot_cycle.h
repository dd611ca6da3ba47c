// SPDX-License-Identifier: BSD-3-Clause
// One robot control cycle without I/O: the loop's control cycle (loop/control_cycle.h) fed by
// the link's replies, behind the failsafe.
//   replies (SensorFrame) -> actuator positions and measurements -> failsafe checks of the link
//   and the sensors -> estimator -> failsafe check of the estimate -> reference -> controller
//   -> failsafe check of the command -> actuator command in the robot's units.
// The runtime (robot_runtime.h) wraps it with the link, the clock and the log; benchmarks and
// tests call it directly. step() allocates nothing unless it latches the failsafe (once).
#pragma once

#include "glidetrack/control/controller.h"
#include "glidetrack/control/tracking_errors.h"
#include "glidetrack/estimation/estimator.h"
#include "glidetrack/loop/control_cycle.h"
#include "glidetrack/references/reference.h"
#include "glidetrack/robot/actuator_wiring.h"
#include "glidetrack/robot/failsafe.h"

namespace glidetrack {

/// Converts the replies of one cycle, read at time t [s], into the estimator's bundle: the IMU
/// sample needs both attitude and rates; a tags reply is a camera frame (n = 0: none seen).
void to_measurements(const SensorFrame& frame, double t, MeasurementBundle& out);

struct RobotCycleResult {
  Input command;             ///< what is sent: the controller's output, or safe_input() in failsafe
  Input controller_output;   ///< the controller's output as returned (may be non-finite)
  bool controller_ran = false;
  RobotActuators actuators;  ///< `command` in the robot's units
  Input achieved;            ///< the actuator positions used this cycle
  ReferenceSample reference;
  TrackingErrors errors;     ///< of the estimate, with the metric error settings
  FailsafeReason triggered = FailsafeReason::kNone;  ///< latched in this cycle
};

class RobotCycle {
 public:
  /// Keeps references to everything; all must outlive the cycle.
  RobotCycle(Estimator& estimator, Controller& controller, const Reference& reference, const ActuatorWiring& wiring,
             FailsafeMonitor& failsafe, ErrorSettings metric_errors, double period);

  /// Starts a run at mission time 0 with the launch state x0 and actuator positions u0.
  void reset(const State& x0, const Input& u0);

  /// One cycle at mission time t [s], dt [s] after the previous one (0 on the first), with the
  /// replies `frame` read over a link that is (or is not) connected.
  const RobotCycleResult& step(double t, double dt, const SensorFrame& frame, bool connected);

  /// Latches the failsafe from outside the cycle (a stop request, a lost connection).
  void trigger(FailsafeReason r, double t, const std::string& message);
  /// The failsafe command in the robot's units.
  RobotActuators safe_actuators() const { return to_robot(wiring_, safe_input(wiring_.limits)); }

  const Estimate& estimate() const { return estimator_.estimate(); }
  const FailsafeMonitor& failsafe() const { return failsafe_; }
  double period() const { return cycle_.period(); }

 private:
  Estimator& estimator_;
  ControlCycle cycle_;
  const ActuatorWiring& wiring_;
  FailsafeMonitor& failsafe_;
  ErrorSettings metric_errors_;
  Input achieved_;
  Input last_command_;
  MeasurementBundle bundle_;
  RobotCycleResult out_;
};

}  // namespace glidetrack
