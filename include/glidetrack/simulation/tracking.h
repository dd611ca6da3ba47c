// SPDX-License-Identifier: BSD-3-Clause
// A closed-loop tracking run: the plant and a control cycle fed the true state, in the
// simulation loop of loop/run_loop.h, with the tracking errors logged and summarised as RMS
// values (Table 2).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "glidetrack/control/controller.h"
#include "glidetrack/control/tracking_errors.h"
#include "glidetrack/io/csv_log.h"
#include "glidetrack/simulation/actuator_use.h"
#include "glidetrack/loop/log_layout.h"
#include "glidetrack/loop/run_loop.h"

namespace glidetrack {

struct TrackingRunSettings {
  SimulationSettings sim;
  Vector12 x0 = Vector12::Zero();  ///< initial state
  Input u0;                        ///< initial actuator positions
  /// Error definition used for logging and metrics. The paper reports xi with c = pi/9
  /// for every controller, whatever the controller's own c.
  ErrorSettings metric_errors;
};

/// RMS of the errors over every logged sample (one per control step), and end values; NaN
/// (not 0) for a run that stopped before its first sample.
struct TrackingMetrics {
  double e_z = 0.0, e_rho = 0.0, e_theta = 0.0, xi = 0.0;  ///< RMS [m], [m], [rad], [rad]
  double final_e_rho = 0.0;  ///< e_rho at the last sample [m]
  double max_e_rho = 0.0;    ///< [m]
  long samples = 0;
};

/// Accumulates TrackingMetrics sample by sample. Allocates nothing.
class TrackingMetricsAccumulator {
 public:
  void add(const TrackingErrors& e);
  TrackingMetrics result() const;

 private:
  double s_ez_ = 0.0, s_erho_ = 0.0, s_eth_ = 0.0, s_xi_ = 0.0;
  TrackingMetrics m_;
};

struct TrackingResult {
  SimulationResult run;
  TrackingMetrics metrics;
  ActuatorUse actuators;  ///< achieved inputs, one sample per control step
};

/// Runs one closed-loop simulation; its log has tracking_log_columns() (loop/log_layout.h), with
/// euler_limit 1 where the controller's |theta| had reached kEulerThetaLimit (model/attitude.h),
/// so that it computed on a singular Euler-angle model, else 0. `log` may be null. The controller is reset first.
TrackingResult run_tracking(const GliderModel& plant, Controller& controller, const Reference& reference,
                            const TrackingRunSettings& settings, CsvLog* log);

/// The same run with its log kept in memory: `rows` is replaced by the log's rows, one after
/// the other, each of tracking_log_columns().size() values (row-major), exactly the numbers
/// the CSV log holds. Room for the whole run is reserved first, so the loop allocates nothing.
/// `on_row`, if given, is called after each row is kept with the number of rows so far (a
/// progress report; of control_periods(settings.sim) + 1 for a run that completes).
TrackingResult run_tracking(const GliderModel& plant, Controller& controller, const Reference& reference,
                            const TrackingRunSettings& settings, std::vector<double>& rows,
                            const std::function<void(long rows)>& on_row = nullptr);

}  // namespace glidetrack
