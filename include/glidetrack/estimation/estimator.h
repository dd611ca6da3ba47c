// SPDX-License-Identifier: BSD-3-Clause
// The state estimator of the experiments (Sec. 5.3): the AprilTag/depth Kalman filter
// (tag_kalman_filter.h), the model-based velocity observer (velocity_observer.h) and the IMU,
// combined into a full State estimate for the controllers.
//
// One update(y, u, dt) per control cycle, in this order:
//   1. accept the IMU sample and the depth of the bundle if they are finite;
//   2. Kalman prediction over dt;
//   3. one observer step over dt with R(phi_imu, theta_imu, psi_kf), w_imu, the inputs u and the depth;
//   4. Kalman updates with every finite tag fix inside the gate, then with the depth;
//   5. mode: while a tag fix was accepted within tag_timeout the observer's planar position is
//      re-anchored to the filter and the IMU yaw offset (psi_kf - psi_imu) is tracked with time
//      constant yaw_offset_time_constant. After tag_timeout without a fix (dead reckoning,
//      Sec. 5.3) the observer propagates the planar position (b_hat_xy, R v_hat) and the IMU the
//      yaw (psi_imu + offset, frozen when the tags were lost); the filter's covariance keeps
//      growing, so the first fix after the gap pulls the estimate straight back.
// Output: p_I = filter [x, y, z]; euler = [phi_imu, theta_imu, psi_kf]; v_B = observer v_hat;
//         w_B = IMU rates.
//
// Degraded modes (never a NaN in the output):
//   * a non-finite sample of any stream is rejected and counted, as if it had not arrived;
//   * IMU silent for imu_timeout: roll, pitch and rates are held at their last values, imu_stale;
//     in dead reckoning the yaw is then propagated by the filter alone;
//   * depth silent for depth_timeout: depth from tags and prediction only, the observer runs
//     without its correction term, depth_stale;
//   * non-finite m0 or delta: the previous inputs are used, input_rejected;
//   * dt not finite or < 0: nothing is propagated, dt_rejected; dt > max_dt: propagated as
//     max_dt, dt_clamped (dt = 0 is a valid measurement-only cycle, e.g. the first one at t0);
//   * if the internal state still turned non-finite, filter and observer restart from the last
//     finite estimate, recovered.
// Nothing in update() allocates.
#pragma once

#include <Eigen/Core>
#include <string>

#include "glidetrack/estimation/measurements.h"
#include "glidetrack/estimation/model_ekf.h"
#include "glidetrack/estimation/tag_kalman_filter.h"
#include "glidetrack/estimation/velocity_observer.h"
#include "glidetrack/io/param_schema.h"
#include "glidetrack/model/glider_model.h"
#include "glidetrack/model/state.h"

namespace glidetrack {

class ConfigNode;

/// Which pipeline produces the estimate.
///  - kPaper: the 8-state tag Kalman filter and the depth-driven velocity observer of Sec. 5.3,
///    with the IMU attitude and rates passed through (reproduces the paper's pipeline).
///  - kModelEkf: one extended Kalman filter on the Eq. (2) model (model_ekf.h), recommended.
enum class EstimatorKind { kPaper, kModelEkf };

/// Settings of the estimator; each one's key, unit, range and meaning: ParamSchema below.
struct EstimatorParams {
  EstimatorKind kind = EstimatorKind::kPaper;
  TagKalmanParams kf;               ///< kPaper
  VelocityObserverParams observer;  ///< kPaper
  ModelEkfParams ekf;               ///< kModelEkf
  double tag_timeout = 1.0;
  double imu_timeout = 0.5;
  double depth_timeout = 0.5;
  double yaw_offset_time_constant = 5.0;
  double max_dt = 0.5;
};

/// An estimator file (config/sensors/estimator.yaml, estimator_ekf.yaml).
template <>
struct ParamSchema<EstimatorParams> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using P = EstimatorParams;
    v.choice(choice("type", "kind", &P::kind,
                    {{"paper", EstimatorKind::kPaper}, {"model_ekf", EstimatorKind::kModelEkf}},
                    "paper: the tag Kalman filter and velocity observer of Sec. 5.3; model_ekf: the EKF on Eq. (2)")
                 .optional());
    v.block(block("kalman_filter", "kf", &P::kf, "the 8-state tag and depth Kalman filter of Sec. 5.3")
                .when([](const P& p) { return p.kind == EstimatorKind::kPaper; }, "type: paper"));
    v.block(block("observer", &P::observer, "the depth-driven velocity observer of Sec. 5.3")
                .when([](const P& p) { return p.kind == EstimatorKind::kPaper; }, "type: paper"));
    v.block(block("model_ekf", "ekf", &P::ekf, "the extended Kalman filter on the Eq. (2) model")
                .when([](const P& p) { return p.kind == EstimatorKind::kModelEkf; }, "type: model_ekf"));
    v.field(number("modes.tag_timeout", "tag_timeout", &P::tag_timeout, "s", non_negative(),
                   "time without an accepted tag fix before dead reckoning"));
    v.field(number("modes.imu_timeout", "imu_timeout", &P::imu_timeout, "s", positive(),
                   "time without an IMU sample before roll, pitch and rates are stale"));
    v.field(number("modes.depth_timeout", "depth_timeout", &P::depth_timeout, "s", positive(),
                   "time without a depth before it is stale"));
    v.field(number("modes.yaw_offset_time_constant", "yaw_offset_time_constant", &P::yaw_offset_time_constant, "s",
                   non_negative(), "low-pass of the IMU yaw offset psi_kf - psi_imu; 0: the latest (paper pipeline)"));
    v.field(number("modes.max_dt", "max_dt", &P::max_dt, "s", positive(), "longest step propagated at once"));
  }
};

/// Empty string if valid, else the first problem ("key: expected ..., got ...").
std::string check(const EstimatorParams& p);

/// Reads an estimator file (format: config/sensors/estimator.yaml); ConfigError on any problem.
EstimatorParams load_estimator_params(const std::string& path);
EstimatorParams parse_estimator_params(const ConfigNode& root);

struct EstimatorHealth {
  bool tags_fresh = true;       ///< a fix was accepted within tag_timeout (the reset pose counts)
  bool dead_reckoning = false;  ///< planar position from the observer, yaw from the IMU
  bool imu_stale = true;        ///< no finite IMU sample within imu_timeout (or none yet)
  bool depth_stale = true;      ///< no finite depth within depth_timeout (or none yet)
  bool input_rejected = false;  ///< this cycle's m0 or delta was not finite
  bool dt_rejected = false;     ///< this cycle's dt was not finite or < 0
  bool dt_clamped = false;      ///< this cycle's dt exceeded max_dt
  bool recovered = false;       ///< the internal state was restored from the last finite estimate
  int tags_accepted = 0;        ///< fixes fused this cycle
  int tags_gated = 0;           ///< fixes rejected by the innovation gate this cycle
  int nonfinite_rejected = 0;   ///< samples or fixes rejected as non-finite this cycle
  long nonfinite_total = 0;     ///< the same since reset
  double time_since_tag = 0.0;  ///< [s]
  double time_since_imu = 0.0;  ///< [s]
  double time_since_depth = 0.0;  ///< [s]

  /// Part of the estimate is held or dead-reckoned rather than measured.
  bool stale() const { return dead_reckoning || imu_stale || depth_stale; }
};

struct Estimate {
  double t = 0.0;  ///< time of the estimate [s]
  State x;         ///< position, Euler angles, v_B, w_B (Eq. 1)
  Eigen::Vector4d sigma = Eigen::Vector4d::Zero();  ///< filter std. dev. of x, y, z [m], psi [rad]
  Eigen::Vector3d current_I = Eigen::Vector3d::Zero();  ///< estimated water current [m/s] (kModelEkf; else 0)
  EstimatorHealth health;
};

class Estimator {
 public:
  /// Copies the model (used by the observer). Throws std::invalid_argument on invalid params.
  Estimator(const GliderModel& model, const EstimatorParams& params);

  /// Starts from a known state at time t0 [s] (the robot's launch pose; it counts as a tag fix).
  void reset(const State& initial, double t0 = 0.0);

  /// One estimator cycle. y: what arrived since the previous call; u: the inputs applied to the
  /// plant over that interval (rp1 is not used); dt: time since the previous call [s], >= 0
  /// (0: fuse y without propagating).
  const Estimate& update(const MeasurementBundle& y, const Input& u, double dt);

  const Estimate& estimate() const { return est_; }
  const TagKalmanFilter& filter() const { return kf_; }
  const ModelEkf& model_ekf() const { return ekf_; }
  const VelocityObserver& observer() const { return observer_; }
  const EstimatorParams& params() const { return params_; }
  /// Current IMU yaw offset psi_kf - psi_imu [rad] and whether it has been learned yet.
  double yaw_offset() const { return yaw_offset_; }
  bool yaw_offset_valid() const { return yaw_offset_valid_; }

 private:
  void propagate_paper(const MeasurementBundle& y, double step, bool imu_now, bool depth_now, double z_previous,
                       bool depth_was_stale);
  void propagate_ekf(const MeasurementBundle& y, double step, bool imu_now, bool depth_now);

  EstimatorParams params_;
  TagKalmanFilter kf_;
  VelocityObserver observer_;
  ModelEkf ekf_;
  Estimate est_;
  State last_good_;
  Input u_;
  Eigen::Vector2d roll_pitch_ = Eigen::Vector2d::Zero();
  Eigen::Vector3d w_B_ = Eigen::Vector3d::Zero();
  double imu_yaw_ = 0.0;
  double z_meas_ = 0.0;
  bool have_imu_ = false;
  bool have_depth_ = false;
  double yaw_offset_ = 0.0;
  bool yaw_offset_valid_ = false;
};

}  // namespace glidetrack
