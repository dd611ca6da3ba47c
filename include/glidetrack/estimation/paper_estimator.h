// SPDX-License-Identifier: BSD-3-Clause
// The estimator of the paper (Sec. 5.3): the AprilTag/depth Kalman filter (tag_kalman_filter.h),
// the model-based velocity observer (velocity_observer.h) and the IMU.
//
// predict(step):  Kalman prediction over step; one observer step with R(phi_imu, theta_imu,
//                 psi_kf), w_imu, the inputs and the depth accepted this cycle.
// correct(y):     Kalman updates with every finite tag fix inside the gate, then with the depth;
//                 then the mode: while a tag fix was accepted within tag_timeout the observer's
//                 planar position is re-anchored to the filter and the IMU yaw offset (psi_kf -
//                 psi_imu) is tracked with time constant yaw_offset_time_constant. After
//                 tag_timeout without a fix (dead reckoning, Sec. 5.3) the observer propagates the
//                 planar position (b_hat_xy, R v_hat) and the IMU the yaw (psi_imu + offset,
//                 frozen when the tags were lost); the filter's covariance keeps growing, so the
//                 first fix after the gap pulls the estimate straight back. With the IMU stale,
//                 the yaw is propagated by the filter alone; with the depth stale, the observer
//                 runs without its correction term.
// Estimate:       p_I = filter [x, y, z]; euler = [phi_imu, theta_imu, psi_kf]; v_B = observer
//                 v_hat; w_B = IMU rates.
#pragma once

#include "glidetrack/estimation/estimator.h"

namespace glidetrack {

class PaperEstimator final : public Estimator {
 public:
  /// Copies the model (used by the observer). Throws std::invalid_argument on invalid params.
  PaperEstimator(const GliderModel& model, const EstimatorParams& params);

  const TagKalmanFilter& filter() const { return kf_; }
  const VelocityObserver& observer() const { return observer_; }
  /// Current IMU yaw offset psi_kf - psi_imu [rad] and whether it has been learned yet.
  double yaw_offset() const { return yaw_offset_; }
  bool yaw_offset_valid() const { return yaw_offset_valid_; }

 private:
  void restart(const State& s, bool new_run) override;
  void predict(double step) override;
  void correct(const MeasurementBundle& y, double step) override;
  bool write(Estimate& e) const override;

  TagKalmanFilter kf_;
  VelocityObserver observer_;
  double yaw_offset_ = 0.0;
  bool yaw_offset_valid_ = false;
};

}  // namespace glidetrack
