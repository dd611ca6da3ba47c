// SPDX-License-Identifier: BSD-3-Clause
// The experimental pipeline of Sec. 5 in simulation: the plant (which may differ from the
// controller's model), water current, sensors (IMU, pressure, camera with AprilTags in the
// tank), the Kalman filter and velocity observer, and a controller running on the estimates
// only at its control rate (10 Hz in the paper). An experiment study runs every trajectory
// with every controller for a number of seeded trials (Table 3).
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "glidetrack/control/controller_config.h"
#include "glidetrack/estimation/estimator.h"
#include "glidetrack/estimation/sensor_suite.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/io/json.h"
#include "glidetrack/loop/control_cycle.h"
#include "glidetrack/loop/water_current.h"
#include "glidetrack/model/actuator_limits.h"
#include "glidetrack/simulation/actuator_use.h"
#include "glidetrack/simulation/plant.h"
#include "glidetrack/simulation/tracking.h"

namespace glidetrack {

struct ExperimentSettings {
  SimulationSettings sim;         ///< duration, plant step, control period, limits (current_I zero)
  Feedback feedback = Feedback::kEstimate;
  VehicleParams model;            ///< what the controller and observer believe
  VehicleParams plant;            ///< what the water does
  CurrentModel current;           ///< the trial's water current (the only one: sim.current_I must be zero)
  SensorConfig sensors;
  Tank tank;
  EstimatorParams estimator;
  ErrorSettings metric_errors;    ///< xi with c = pi/9 for every controller
  Eigen::Vector3d initial_v_B = Eigen::Vector3d(0.05, 0.0, 0.0);  ///< start at P_d(0), level, heading along P_d_dot(0)
};

/// RMS errors of one trial, from the truth and from the estimate (as the paper's Table 3,
/// whose "ground truth" was the onboard estimate), and how the actuators were used.
struct TrialMetrics {
  TrackingMetrics truth;
  TrackingMetrics estimated;
  double position_rms_estimation_error = 0.0;  ///< |p_hat - p| RMS [m]
  /// RMS of x_hat - x per element of Eq. (1) (angles wrapped) [m, rad, m/s, rad/s].
  Vector12 estimate_error_rms = Vector12::Zero();
  ActuatorUse actuators;       ///< achieved inputs, one sample per control step
  double max_abs_theta = 0.0;  ///< largest |theta| of the true state at the control steps [rad]
  long dead_reckoning_samples = 0;
  /// Control cycles at which the true or the estimated |theta| had reached kEulerThetaLimit
  /// (model/attitude.h), where the controllers' Euler-angle model is singular.
  long euler_limit_samples = 0;
  bool completed = false;
  std::string message;

  /// The true and estimated attitude stayed off the Euler-angle limit throughout.
  bool in_euler_domain() const { return euler_limit_samples == 0; }
};

/// Mean and sample standard deviation of one metric over the trials that completed and stayed
/// off the Euler-angle limit; the others are counted in `left_out`, never averaged in.
struct TrialStatistic {
  double mean = 0.0, std = 0.0;
  int n = 0;         ///< trials averaged
  int left_out = 0;  ///< trials that did not complete or reached the Euler-angle limit
};

template <typename Metric>
TrialStatistic trial_statistic(const std::vector<TrialMetrics>& trials, Metric&& metric) {
  TrialStatistic r;
  double s = 0.0;
  for (const TrialMetrics& t : trials) {
    if (!t.completed || !t.in_euler_domain()) {
      ++r.left_out;
      continue;
    }
    s += metric(t);
    ++r.n;
  }
  if (r.n == 0) return r;
  r.mean = s / r.n;
  double ss = 0.0;
  for (const TrialMetrics& t : trials)
    if (t.completed && t.in_euler_domain()) ss += (metric(t) - r.mean) * (metric(t) - r.mean);
  if (r.n > 1) r.std = std::sqrt(ss / (r.n - 1));
  return r;
}

/// First-order sensitivity of the commands to each element of the state estimate, accumulated
/// over a trial: at every stride-th control step the controller is cloned and fed the estimate
/// with one element moved by a small step, and the command change per unit is squared and summed.
struct CommandSensitivity {
  int stride = 10;  ///< probe every stride-th control step
  Eigen::Matrix<double, 3, 12> sum_sq = Eigen::Matrix<double, 3, 12>::Zero();  ///< rows m0, rp1, delta
  long samples = 0;
  /// Adds one sample: the central-difference derivatives of the commands of clones of
  /// `controller` (left untouched) at the estimate `fed`, one element moved at a time.
  void add(const Controller& controller, const State& fed, const ReferenceSample& ref, double t,
           const ControlContext& ctx);
  /// RMS over the trial of d(u_i)/d(x_j) [unit of u per unit of x].
  Eigen::Matrix<double, 3, 12> rms() const;
};

/// Columns of a trial log of a vehicle with these actuators: the tracking columns (truth, the
/// inputs those the vehicle has, loop/log_layout.h; euler_limit is 1 where the true or the
/// estimated attitude reached the Euler-angle limit), then the estimate
/// (x_hat..w3_hat), the measurements of the cycle (NaN where none arrived) and the
/// estimator's health, and the water current.
std::vector<std::string> experiment_log_columns(const ActuatorLimits& limits = ActuatorLimits::paper());

/// One trial: the plant (`settings.plant`, in the trial's current) and a control cycle with
/// the simulated sensors and the estimator, in the simulation loop (loop/run_loop.h). The
/// sensors sample the plant at every integration step. `log` and `sensitivity` may be null.
/// Deterministic for a given seed.
TrialMetrics run_trial(const ExperimentSettings& settings, Controller& controller, const Reference& reference,
                       std::uint64_t seed, CsvLog* log, CommandSensitivity* sensitivity = nullptr);

/// Most trials of one (trajectory, controller) pair, and of a whole study.
inline constexpr long kMaxTrials = 10000;
inline constexpr long kMaxTrialJobs = 100000;

/// The seed of trial `trial` of trajectory `trajectory` of a study with seed `study_seed`, the
/// same for every controller (the comparison is paired, and adding a controller changes no other
/// controller's numbers) and for the study's error budget. It is the first number of the stream
/// Rng::stream(study_seed, trajectory * kMaxTrials + trial): for trial < kMaxTrials and
/// trajectory < kMaxTrialJobs, the stream ids of distinct pairs differ, and distinct ids give
/// distinct streams and distinct first numbers (util/random.h), so no two trials of a study share
/// noise, tags or current. std::invalid_argument outside those bounds.
std::uint64_t trial_seed(std::uint64_t study_seed, long trajectory, long trial);

struct ExperimentStudy {
  std::string file, name, description;
  std::string controller_presets;  ///< resolved path of the preset file
  ExperimentSettings settings;
  int trials = 10;
  std::uint64_t seed = 1;
  std::vector<std::pair<std::string, std::shared_ptr<const Reference>>> trajectories;
  std::vector<ControllerSpec> controllers;
  std::map<std::string, std::map<std::string, std::map<std::string, double>>> paper;  ///< Table 3 (PaperTable)
};

ExperimentStudy read_experiment_study(const ConfigNode& root);

struct ExperimentRun {
  std::string trajectory, controller;
  std::vector<TrialMetrics> trials;
};

/// Runs every (trajectory, controller, trial) on `threads` threads; trial k of trajectory i uses
/// the seed trial_seed(study.seed, i, k). Logs go to
/// out_dir/<trajectory>/<controller>/trial_<k>/log.csv when out_dir is not empty. Results do
/// not depend on the thread count.
/// `on_trial_done`, if given, is called after each trial, from the thread that ran it.
std::vector<ExperimentRun> run_experiment_study(const ExperimentStudy& study, const std::string& out_dir, int threads,
                                                const std::function<void()>& on_trial_done = {});

/// rms.json: per trajectory and controller, mean and std over trials of e_z, e_rho, e_theta, xi
/// (truth), the same from the estimate, and trial counts.
Json experiment_rms_json(const std::vector<ExperimentRun>& runs);
/// table.md: mean +- std beside Table 3.
std::string experiment_table_markdown(const ExperimentStudy& study, const std::vector<ExperimentRun>& runs);

}  // namespace glidetrack
