// SPDX-License-Identifier: BSD-3-Clause
// The state estimators of the experiments (Sec. 5.3), behind one interface: each turns the
// measurements of a control cycle (IMU, depth, AprilTag fixes; measurements.h) and the inputs
// applied into a full State estimate for the controllers. Two pipelines, one class each:
//   PaperEstimator (paper_estimator.h)   the AprilTag/depth Kalman filter, the model-based
//                                        velocity observer and the IMU, as in the paper;
//   ModelEkfEstimator (ekf_estimator.h)  one extended Kalman filter on the Eq. (2) model.
// make_estimator() makes the one an estimator file names.
//
// One update(y, u, dt) per control cycle, in this order:
//   1. (here) accept the IMU sample and the depth of the bundle if they are finite, and the inputs;
//   2. predict(step): the pipeline propagates over step = min(dt, max_dt) with the inputs, and,
//      the paper's observer, with the attitude and depth just accepted;
//   3. correct(y): the pipeline fuses the measurements and sets its mode;
//   4. (here) the estimate, or the last finite one if the pipeline's state turned non-finite.
//
// Degraded modes (never a NaN in the output):
//   * a non-finite sample of any stream is rejected and counted, as if it had not arrived;
//   * IMU silent for imu_timeout: roll, pitch and rates are held at their last values, imu_stale;
//   * depth silent for depth_timeout: depth_stale;
//   * non-finite m0 or delta: the previous inputs are used, input_rejected;
//   * dt not finite or < 0: nothing is propagated, dt_rejected; dt > max_dt: propagated as
//     max_dt, dt_clamped (dt = 0 is a valid measurement-only cycle, e.g. the first one at t0);
//   * if the pipeline's state still turned non-finite, it restarts from the last finite
//     estimate, recovered.
// Nothing in update() allocates.
#pragma once

#include <Eigen/Core>
#include <memory>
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
  virtual ~Estimator() = default;

  /// Starts from a known state at time t0 [s] (the robot's launch pose; it counts as a tag fix).
  void reset(const State& initial, double t0 = 0.0);

  /// One estimator cycle. y: what arrived since the previous call; u: the inputs applied to the
  /// plant over that interval (rp1 is not used); dt: time since the previous call [s], >= 0
  /// (0: fuse y without propagating).
  const Estimate& update(const MeasurementBundle& y, const Input& u, double dt);

  const Estimate& estimate() const { return est_; }
  const EstimatorParams& params() const { return params_; }

 protected:
  /// Throws std::invalid_argument on invalid params.
  explicit Estimator(const EstimatorParams& params);

  /// The pipeline's state from a known one: at the start of a run (new_run, which also clears
  /// what the pipeline learned), or to recover from a non-finite state.
  virtual void restart(const State& s, bool new_run) = 0;
  /// Propagates over step [s] (> 0) with the inputs and the samples held.
  virtual void predict(double step) = 0;
  /// Fuses the measurements of the cycle (the IMU and depth are accepted already, see `now`);
  /// step is the cycle's propagation (0 for none). Sets tags_accepted, tags_gated and
  /// time_since_tag of the health, and adds to nonfinite_rejected.
  virtual void correct(const MeasurementBundle& y, double step) = 0;
  /// The estimate of the pipeline's state: position, attitude, velocities, sigma and current.
  /// False if that state is not finite.
  virtual bool write(Estimate& e) const = 0;

  /// What the cycle accepted (step 1), held for the pipelines.
  struct Samples {
    Eigen::Vector2d roll_pitch = Eigen::Vector2d::Zero();  ///< IMU roll, pitch [rad]
    double imu_yaw = 0.0;                                  ///< IMU yaw [rad]
    Eigen::Vector3d w_B = Eigen::Vector3d::Zero();         ///< IMU rates [rad/s]
    double z = 0.0;                                        ///< depth [m]
    double z_previous = 0.0;                               ///< depth before this cycle's [m]
    bool depth_was_stale = true;                           ///< depth was stale before this cycle
    bool have_imu = false, have_depth = false;             ///< any sample since reset
    bool imu_now = false, depth_now = false;               ///< a sample this cycle
    Input u;                                               ///< inputs applied
  };
  const Samples& samples() const { return samples_; }
  EstimatorHealth& health() { return est_.health; }

 private:
  EstimatorParams params_;
  Samples samples_;
  Estimate est_;
  State last_good_;
};

/// The estimator an estimator file names (params.kind), on `model`, which it copies.
/// Throws std::invalid_argument on invalid params.
std::unique_ptr<Estimator> make_estimator(const GliderModel& model, const EstimatorParams& params);

}  // namespace glidetrack
