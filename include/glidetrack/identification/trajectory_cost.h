// SPDX-License-Identifier: BSD-3-Clause
// The PSO cost of Sec. 5.2: a weighted sum of errors between the logged partial state
// (position, orientation, angular velocity) and its simulation under a candidate vehicle.
// Each log is replayed from its own initial state with its own achieved inputs, through
// run_simulation (RK4, inputs held between samples), and the errors of all logs are pooled:
//
//   J(p) = 1/N sum_logs min_pose sum_k [ w_p |p_k - p^m_k|^2 + w_o |wrap(Psi_k - Psi^m_k)|^2
//                                        + w_w |w_B,k - w^m_B,k|^2 ]
//
// with N the number of samples of all logs. With weights 1/sigma^2 of the sensor noise, J is
// the mean chi-square per sample, about 3 per weighted group when the model is right.
//
// Initial pose. The model of Eq. (2) is unchanged by a shift of position (no term depends on
// x, y or z) and by a rotation about the vertical (psi enters only through R, and gravity is
// vertical). So a log's initial position and yaw, which the sensors give only to within their
// noise, are estimated with the parameters: after each replay the shift d and yaw offset eps
// that minimise that log's sum are solved in closed form (weighted linear least squares in 4
// unknowns, the rotation to first order in eps, exact to 0.5 eps^2 |p - p0|). Without this a
// few centimetres or tenths of a degree of initial error bias the parameters that bend or
// stretch the track. It can be switched off (ReplaySettings::estimate_initial_pose).
//
// A replay that turns non-finite (a candidate far from physical) scores kDivergedSampleCost
// for every sample it did not reach, so the cost stays finite and ordered.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "glidetrack/identification/flight_log.h"
#include "glidetrack/model/vehicle_params.h"
#include "glidetrack/loop/input_schedule.h"
#include "glidetrack/loop/run_loop.h"

namespace glidetrack {

/// Weights of the three error groups [1/m^2], [1/rad^2], [1/(rad/s)^2], each >= 0 and not all 0.
/// The defaults are 1/sigma^2 of the documented sensor noise: 0.05 m, 1 deg, 0.01 rad/s.
struct CostWeights {
  double position = 400.0;
  double orientation = 3282.8063500117437;  // 1 / (1 deg in rad)^2
  double angular_velocity = 10000.0;
};

/// Throws std::invalid_argument unless every weight is finite, >= 0, and one is > 0.
void validate(const CostWeights& w);

/// How the logged achieved inputs are held between samples t_k and t_k+1.
enum class InputHold {
  kSample,    ///< the value logged at t_k (a plain zero-order hold)
  kMidpoint,  ///< the mean of the values at t_k and t_k+1: the exact time average of an
              ///< actuator that moves linearly between samples (a rate-limited ramp)
};

struct ReplaySettings {
  double max_step = 0.1;  ///< RK4 step bound [s]; each sample interval is split evenly
  InputHold hold = InputHold::kMidpoint;
  InitialStateOptions initial;
  bool estimate_initial_pose = true;  ///< solve each log's position shift and yaw offset (see above)
};

/// Largest |delta| [rad] at a log's first sample that still counts as a straight glide.
inline constexpr double kStraightGlideDelta = 0.01;
/// Largest |gamma| [rad] (the movable mass's roll) at a log's first sample that still counts
/// as a straight glide.
inline constexpr double kStraightGlideGamma = 0.01;

/// Per-sample cost of a sample a diverged replay did not reach (or of every sample of a log
/// whose candidate vehicle has no steady glide to start from).
inline constexpr double kDivergedSampleCost = 1e6;

/// RMS errors of one replay, per axis, after the initial-pose estimate.
struct ReplayErrors {
  double position = 0.0;          ///< RMS over samples and x, y, z [m]
  double orientation = 0.0;       ///< RMS over samples and phi, theta, psi [rad]
  double angular_velocity = 0.0;  ///< RMS over samples and w1, w2, w3 [rad/s]
  bool diverged = false;          ///< the replay did not reach every sample (errors cover those reached)
  long samples = 0;               ///< samples compared
};

/// The initial-pose estimate of one replay: simulated position p and yaw psi are reported as
/// p0 + Rz(eps) (p - p0) + shift and psi + eps, with p0 the log's estimated initial position.
struct PoseCorrection {
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();  ///< [m], NED
  double yaw = 0.0;                                 ///< eps [rad]
};

class TrajectoryCost {
 public:
  /// Prepares the replays. Throws std::invalid_argument on bad weights or settings, or a
  /// DataError if a log lacks a column that a non-zero weight needs, or starts with
  /// |delta| > kStraightGlideDelta or |gamma| > kStraightGlideGamma when the initial state is a
  /// steady glide. Each replay moves the input channels its vehicle has (VehicleParams::actuators)
  /// and holds the others at 0.
  TrajectoryCost(std::vector<FlightLog> logs, const CostWeights& weights, const ReplaySettings& settings);

  std::size_t logs() const { return prepared_.size(); }
  const FlightLog& log(std::size_t i) const { return prepared_[i].log; }
  /// Initial state of replay i estimated from its log (estimate_initial_state); with
  /// InitialStateSource::kSteadyGlide only its position and yaw are used.
  const Vector12& initial_state(std::size_t i) const { return prepared_[i].x0; }
  /// Number of samples N over all logs.
  std::size_t samples() const { return samples_; }

  /// J(p) over all logs. Thread-safe; allocates nothing. Throws std::invalid_argument if p
  /// fails validate(VehicleParams).
  double operator()(const VehicleParams& p) const;
  /// The same sum restricted to log i, divided by that log's samples.
  double log_cost(const VehicleParams& p, std::size_t i) const;

  /// Weighted residuals r with J = |r|^2 / N: nine per sample (position, Euler angles, body
  /// rates, each times sqrt(weight), after the pose estimate), logs in order. r is resized
  /// to residual_size().
  void residuals(const VehicleParams& p, Eigen::VectorXd& r) const;
  Eigen::Index residual_size() const { return static_cast<Eigen::Index>(9 * samples_); }

  /// Simulated state at each sample of log i, with the pose estimate applied (position and
  /// yaw as the cost compares them); rows after a divergence are NaN.
  std::vector<Vector12> simulate(const VehicleParams& p, std::size_t i, PoseCorrection* pose = nullptr) const;
  /// RMS errors of log i under p (unweighted).
  ReplayErrors errors(const VehicleParams& p, std::size_t i) const;

 private:
  struct Prepared {
    FlightLog log;
    Vector12 x0;
    InputSchedule schedule;
    SimulationSettings settings;
  };
  // Replays log i and calls on_sample(k, x_sim) for every sample reached; returns their count.
  template <typename OnSample>
  std::size_t replay(const VehicleParams& p, std::size_t i, OnSample&& on_sample) const;
  // Weighted squared error of log i after the pose estimate (penalties included); the pose
  // is written to *pose if given.
  double log_sum(const VehicleParams& p, std::size_t i, PoseCorrection* pose) const;

  std::vector<Prepared> prepared_;
  CostWeights weights_;
  InitialStateSource initial_source_ = InitialStateSource::kMeasured;
  bool estimate_pose_ = true;
  std::size_t samples_ = 0;
};

}  // namespace glidetrack
