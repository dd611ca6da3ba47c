// SPDX-License-Identifier: BSD-3-Clause
// How a simulated run is clocked and integrated: its length, the control period, the
// integration step and method, the actuator limits and a steady current. Control rate and
// integration step are independent settings; the period holds a whole number of steps.
#pragma once

#include <Eigen/Core>

#include "glidetrack/actuators/actuators.h"
#include "glidetrack/integration/dopri5.h"

namespace glidetrack {

enum class IntegratorKind { kRk4, kDopri5 };

/// "rk4" or "dopri5", as scenario files, run.json and reports name them.
const char* integrator_name(IntegratorKind kind);

struct SimulationSettings {
  double duration = 600.0;        ///< simulated time [s], > 0
  double dt = 0.01;               ///< integration step (RK4) or actuator update step (Dopri5) [s]
  double control_period = 0.01;   ///< control update period [s]; a whole multiple of dt
  IntegratorKind integrator = IntegratorKind::kRk4;
  Dopri5Tolerances tolerances;    ///< used by kDopri5 only
  ActuatorLimits limits = ActuatorLimits::paper();
  /// Uniform, steady water current acting on the plant [m/s, inertial NED]
  /// (GliderModel::derivative); zero for still water. RK4 only. The experiment pipeline has
  /// its own current model (ExperimentSettings::current) and requires this to be zero.
  Eigen::Vector3d current_I = Eigen::Vector3d::Zero();
};

/// Most integration steps in one control period.
inline constexpr double kMaxSubstepsPerControl = 1e6;
/// Most control periods in one run (a log row each).
inline constexpr double kMaxControlPeriods = 1e9;
/// Smallest Dormand-Prince tolerance: below it a double cannot resolve the error estimate and
/// the step size collapses.
inline constexpr double kMinDopri5Tolerance = 1e-14;

/// Throws std::invalid_argument on non-positive or non-finite durations/steps, a control
/// period that is not a whole multiple of dt or holds more than kMaxSubstepsPerControl
/// steps, a duration of more than kMaxControlPeriods control periods, or Dormand-Prince
/// tolerances outside [kMinDopri5Tolerance, 1], or a non-finite current or a current with kDopri5.
void validate(const SimulationSettings& s);

/// Number of integration steps per control period (throws as validate() for a ratio out of range).
int substeps_per_control(const SimulationSettings& s);
/// Number of whole control periods in the duration (throws as validate() for too many).
long control_periods(const SimulationSettings& s);

}  // namespace glidetrack
