// The simulation loop: zero-order-hold control updates, rate- and range-limited
// actuators, and a fixed-step (RK4) or adaptive (Dormand-Prince) integrator.
// Control rate and integration step are independent settings.
#pragma once

#include <cmath>
#include <string>

#include "glidetrack/actuators/actuators.h"
#include "glidetrack/integration/dopri5.h"
#include "glidetrack/integration/rk4.h"
#include "glidetrack/model/glider_model.h"

namespace glidetrack {

enum class IntegratorKind { kRk4, kDopri5 };

struct SimulationSettings {
  double duration = 600.0;        ///< simulated time [s], > 0
  double dt = 0.01;               ///< integration step (RK4) or actuator update step (Dopri5) [s]
  double control_period = 0.01;   ///< control update period [s]; a whole multiple of dt
  IntegratorKind integrator = IntegratorKind::kRk4;
  Dopri5Tolerances tolerances;    ///< used by kDopri5 only
  ActuatorLimits limits = ActuatorLimits::paper();
};

/// Throws std::invalid_argument on non-positive or non-finite durations/steps, or a control
/// period that is not a whole multiple of dt.
void validate(const SimulationSettings& s);

/// Number of integration steps per control period.
int substeps_per_control(const SimulationSettings& s);

enum class StopReason { kCompleted, kNonFinite };

struct SimulationResult {
  StopReason reason = StopReason::kCompleted;
  double t_end = 0.0;         ///< time of the last logged sample [s]
  long control_steps = 0;     ///< number of logged samples
  std::string message;        ///< why the run stopped early, naming time and variable
};

/// Index of the first non-finite element of x, or -1.
int first_non_finite(const Vector12& x);

/// Runs the loop. At each control instant t_k:
///   command = policy(t_k, x_k, achieved_k)          (Input)
///   sink(t_k, x_k, achieved_k, command)             (one log row)
/// then the plant is integrated to t_{k+1} with the actuators moving toward `command`
/// every dt and held constant within each integration step. The run stops early, with a
/// message, if the state or the command turns non-finite; every sample logged before then
/// is finite. Allocates nothing itself.
template <typename Policy, typename Sink>
SimulationResult run_simulation(const GliderModel& model, const SimulationSettings& settings,
                                Vector12 x, Input achieved, Policy&& policy, Sink&& sink) {
  validate(settings);
  const int substeps = substeps_per_control(settings);
  const long n_control = std::lround(settings.duration / settings.control_period);
  SimulationResult result;
  auto fail = [&](double t, const std::string& what) {
    result.reason = StopReason::kNonFinite;
    result.message = "non-finite " + what + " at t = " + std::to_string(t) + " s; run stopped";
    return result;
  };
  for (long k = 0; k <= n_control; ++k) {
    const double t = static_cast<double>(k) * settings.control_period;
    if (const int bad = first_non_finite(x); bad >= 0) return fail(t, std::string("state ") + kStateNames[bad]);
    const Input command = policy(t, static_cast<const Vector12&>(x), static_cast<const Input&>(achieved));
    if (!std::isfinite(command.m0)) return fail(t, "command m0");
    if (!std::isfinite(command.rp1)) return fail(t, "command rp1");
    if (!std::isfinite(command.delta)) return fail(t, "command delta");
    sink(t, static_cast<const Vector12&>(x), static_cast<const Input&>(achieved), command);
    result.t_end = t;
    result.control_steps = k + 1;
    if (k == n_control) break;
    for (int i = 0; i < substeps; ++i) {
      const double ts = t + static_cast<double>(i) * settings.dt;
      achieved = actuator_step(settings.limits, achieved, command, settings.dt);
      if (settings.integrator == IntegratorKind::kRk4) {
        const Input held = achieved;
        rk4_step([&](const Vector12& xs, Vector12& dxs, double) { model.derivative(xs, held, dxs); }, x, ts,
                 settings.dt);
      } else {
        integrate_dopri5(model, achieved, x, ts, ts + settings.dt, settings.tolerances);
      }
    }
  }
  return result;
}

}  // namespace glidetrack
