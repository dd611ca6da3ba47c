// SPDX-License-Identifier: BSD-3-Clause
// The controller side of every loop: one control cycle,
//   measurements -> estimator -> reference -> controller -> command,
// the same in the simulation study (fed the true state, no estimator), the experiment study and
// its error budget (simulated sensors, the estimator, 10 Hz), the benchmark, tuning, Python's
// run functions and the robot runtime (robot/robot_cycle.h wraps it with the link's replies and
// the failsafe).
//
// A cycle at mission time t is two calls, so a caller can check the estimate in between (the
// robot's failsafe does):
//   observe(dt, achieved, truth)   the estimator fuses what receive() passed it since the last
//                                  cycle, over dt; the state the controller will be fed is the
//                                  estimate, or the true state with Feedback::kTruth or
//                                  without an estimator
//   act(t, achieved, safe)         the reference at t and the controller's output for that
//                                  state; the command is that output within the actuator
//                                  ranges, or the safe input (actuators.h) if `safe`, when the
//                                  controller does not run
// A non-finite output is passed on as it is, flagged: the simulation loop stops the run, the
// robot latches its failsafe. Nothing here allocates.
#pragma once

#include "glidetrack/actuators/actuators.h"
#include "glidetrack/control/controller.h"
#include "glidetrack/estimation/estimator.h"
#include "glidetrack/estimation/measurements.h"
#include "glidetrack/references/reference.h"

namespace glidetrack {

/// What the controller is fed: the estimator's output (the loop that would fly) or the true
/// state (the simulation study's assumption), e.g. to separate estimation from model error.
enum class Feedback { kEstimate, kTruth };

/// Merges the measurements of b into `into`: the newest IMU and depth samples, and every camera
/// fix (up to kMaxTagFixes) that arrived since the bundle was last cleared.
void merge_measurements(MeasurementBundle& into, const MeasurementBundle& b);

struct CycleResult {
  ReferenceSample reference;  ///< P_d at t and its derivatives
  Input controller_output;    ///< as the controller returned it (may be non-finite)
  bool controller_ran = false;
  bool non_finite = false;    ///< the controller returned a non-finite input
  Input command;              ///< to the actuators: the output within the ranges, or the safe input
};

class ControlCycle {
 public:
  /// Keeps references to everything; all must outlive the cycle. Without an estimator the
  /// controller is always fed the true state.
  ControlCycle(Controller& controller, const Reference& reference, const ActuatorLimits& limits, double period,
               Estimator* estimator = nullptr, Feedback feedback = Feedback::kEstimate);

  /// Starts a run from the state x0 (the estimator's initial state) with the actuators at u0.
  void reset(const State& x0, const Input& u0);

  /// Measurements that arrived (a sensor's sample, a link's replies): fused at the next observe().
  void receive(const MeasurementBundle& y);

  /// The estimation half of a cycle, dt [s] after the previous one (0 on the first); `truth`
  /// is the true state where the loop knows it (simulations), else null. Returns the state the
  /// controller will be fed.
  const State& observe(double dt, const Input& achieved, const State* truth);

  /// The control half at time t [s] (see above).
  const CycleResult& act(double t, const Input& achieved, bool safe = false);

  /// The state act() feeds the controller: the estimate or the truth (see observe()).
  const State& fed() const { return *fed_; }
  /// The estimator's output (null without an estimator).
  const Estimate* estimate() const { return estimator_ ? &estimator_->estimate() : nullptr; }
  /// The measurements the last observe() fused.
  const MeasurementBundle& measurements() const { return fused_; }
  const CycleResult& result() const { return out_; }
  Controller& controller() { return controller_; }
  const Controller& controller() const { return controller_; }
  const ActuatorLimits& limits() const { return limits_; }
  double period() const { return period_; }

 private:
  Controller& controller_;
  const Reference& reference_;
  ActuatorLimits limits_;
  double period_;
  Estimator* estimator_;
  Feedback feedback_;
  MeasurementBundle pending_, fused_;
  State truth_;
  const State* fed_ = &truth_;
  CycleResult out_;
};

}  // namespace glidetrack
