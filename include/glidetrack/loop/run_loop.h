// SPDX-License-Identifier: BSD-3-Clause
// The simulation loop: the plant (plant_simulator.h) and a command source, on a clock of
// control instants t_k = k T, k = 0..N, with the command held between them (zero-order hold).
// At each instant:
//   command = policy(t_k, x_k, achieved_k)
//   sink(t_k, x_k, achieved_k, command, euler_limit)      (one log row; a sink that returns
//                                                          bool may end the run: true stops it)
// then the plant advances over the period toward `command`, and between(t_i) is called at each
// integration instant strictly inside it (where simulated sensors sample the plant).
//
// The command source is a control cycle (control_cycle.h) in every closed loop -- the
// simulation study, the experiment study and error budget, the benchmark and tuning, Python's
// run functions -- and an input schedule (input_schedule.h) in open-loop runs. The simulated
// robot server drives the same plant from the robot runtime's commands instead.
#pragma once

#include <cmath>
#include <string>
#include <type_traits>

#include "glidetrack/io/stop_reason.h"
#include "glidetrack/loop/plant_simulator.h"
#include "glidetrack/loop/simulation_settings.h"
#include "glidetrack/model/glider_model.h"
#include "glidetrack/util/interrupt.h"

namespace glidetrack {

struct SimulationResult {
  StopReason reason = StopReason::kCompleted;  ///< kCompleted or kNonFinite
  double t_end = 0.0;         ///< time of the last logged sample [s]
  long control_steps = 0;     ///< number of logged samples
  std::string message;        ///< why the run stopped early, naming time and variable
  /// Logged samples at which the Euler angles had left their domain: |theta| >= kEulerThetaLimit
  /// (model/attitude.h) at the sample, or at some integration step since the previous one (a
  /// pass over the vertical between samples turns theta back and flips phi and psi by pi). The
  /// policy then computed on a singular or discontinuous Euler-angle state.
  long euler_limit_samples = 0;
  double t_euler_limit = -1.0;  ///< time of the first such sample [s]; -1 if none
  /// The sink ended the run (a sink that returns bool, true to stop after its sample).
  bool stopped_by_sink = false;
};

/// Index of the first non-finite element of x, or -1.
int first_non_finite(const Vector12& x);

/// The message of a run stopped by a non-finite value: "non-finite <what> at t = <t> s; run stopped".
std::string non_finite_message(double t, const std::string& what);

/// Runs the loop on `plant` (already reset to the run's start) for control_periods(settings)
/// periods of settings.control_period, each of substeps_per_control(settings) steps. The run
/// stops early, with a message, if the state or the command turns non-finite; every sample
/// logged before then is finite. A pending stop request (util/interrupt.h) throws Interrupted
/// before the next control step. Allocates nothing itself.
template <typename Policy, typename Sink, typename Between>
SimulationResult run_loop(PlantSimulator& plant, const SimulationSettings& settings, Policy&& policy, Sink&& sink,
                          Between&& between) {
  validate(settings);
  const int substeps = substeps_per_control(settings);
  const long n_control = control_periods(settings);
  SimulationResult result;
  auto fail = [&](double t, const std::string& what) {
    result.reason = StopReason::kNonFinite;
    result.message = non_finite_message(t, what);
    return result;
  };
  for (long k = 0; k <= n_control; ++k) {
    check_interrupt();  // a stop request ends the run between whole control steps
    const double t = static_cast<double>(k) * settings.control_period;
    const Vector12& x = plant.state();
    if (const int bad = first_non_finite(x); bad >= 0) return fail(t, std::string("state ") + kStateNames[bad]);
    const Input command = policy(t, x, plant.achieved());
    if (!std::isfinite(command.m0)) return fail(t, "command m0");
    if (!std::isfinite(command.rp1)) return fail(t, "command rp1");
    if (!std::isfinite(command.delta)) return fail(t, "command delta");
    const bool euler_limit = plant.take_euler_limit_passed() || euler_domain_left(x[kTheta]);
    bool stop = false;
    if constexpr (std::is_same_v<std::invoke_result_t<Sink&, double, const Vector12&, const Input&, const Input&, bool>,
                                 bool>)
      stop = sink(t, x, plant.achieved(), command, euler_limit);
    else
      sink(t, x, plant.achieved(), command, euler_limit);
    if (euler_limit && result.euler_limit_samples++ == 0) result.t_euler_limit = t;
    result.t_end = t;
    result.control_steps = k + 1;
    if (stop) {
      result.stopped_by_sink = true;
      break;
    }
    if (k == n_control) break;
    plant.set_command(command);
    plant.advance(t, substeps, between);
  }
  return result;
}

/// run_loop() with nothing between the control instants, and a sink that may leave out the
/// euler_limit argument.
template <typename Policy, typename Sink>
SimulationResult run_loop(PlantSimulator& plant, const SimulationSettings& settings, Policy&& policy, Sink&& sink) {
  return run_loop(
      plant, settings, policy,
      [&](double t, const Vector12& x, const Input& achieved, const Input& command, bool euler_limit) {
        if constexpr (std::is_invocable_v<Sink&, double, const Vector12&, const Input&, const Input&, bool>)
          sink(t, x, achieved, command, euler_limit);
        else
          sink(t, x, achieved, command);
      },
      [](double) {});
}

/// The loop on a plant of `model` made for `settings` (its actuator limits and steady current),
/// from the Euler-angle state x and actuator positions `achieved`.
template <typename Policy, typename Sink>
SimulationResult run_simulation(const GliderModel& model, const SimulationSettings& settings, const Vector12& x,
                                const Input& achieved, Policy&& policy, Sink&& sink) {
  validate(settings);
  PlantSimulator plant(model, PlantSettings::of(settings), WaterCurrent(CurrentModel::steady(settings.current_I), Rng(), settings.dt));
  plant.reset(x, achieved);
  return run_loop(plant, settings, policy, sink);
}

}  // namespace glidetrack
