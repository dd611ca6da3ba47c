// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/estimation/paper_estimator.h"

#include <algorithm>

#include "glidetrack/model/kinematics.h"

namespace glidetrack {

PaperEstimator::PaperEstimator(const GliderModel& model, const EstimatorParams& params)
    : Estimator(params), kf_(this->params().kf), observer_(model, this->params().observer) {
  reset(State{});
}

void PaperEstimator::restart(const State& s, bool new_run) {
  kf_.reset(s.p_I(), s.psi());
  observer_.reset(s.v_B(), s.p_I());
  if (new_run) {
    yaw_offset_ = 0.0;
    yaw_offset_valid_ = false;
  }
}

void PaperEstimator::predict(double step) {
  const Samples& s = samples();
  kf_.predict(step);
  ObserverInput in;
  in.euler << s.roll_pitch, kf_.x()[kKfPsi];
  in.w_B = s.w_B;
  in.m0 = s.u.m0;
  in.delta = s.u.delta;
  in.z_start = s.depth_was_stale ? s.z : s.z_previous;
  in.z_end = s.z;
  in.depth_valid = !health().depth_stale;
  observer_.step(in, step);
}

void PaperEstimator::correct(const MeasurementBundle& y, double step) {
  const Samples& s = samples();
  EstimatorHealth& h = health();
  if (y.camera.valid) {
    const int n = std::clamp(y.camera.count, 0, kMaxTagFixes);
    for (int i = 0; i < n; ++i) {
      switch (kf_.update_tag(y.camera.fixes[i].p_I, y.camera.fixes[i].psi)) {
        case TagKalmanFilter::Update::kAccepted: ++h.tags_accepted; break;
        case TagKalmanFilter::Update::kRejectedGate: ++h.tags_gated; break;
        case TagKalmanFilter::Update::kRejectedNonFinite: ++h.nonfinite_rejected; break;
      }
    }
  }
  if (h.tags_accepted > 0) h.time_since_tag = 0.0;
  if (s.depth_now) kf_.update_depth(s.z);

  // The mode of Sec. 5.3.
  if (h.time_since_tag <= params().tag_timeout) {
    observer_.set_planar_position(kf_.x().head<2>());
    if (s.imu_now && h.tags_accepted > 0) {
      const double e = wrap_angle(kf_.x()[kKfPsi] - s.imu_yaw - yaw_offset_);
      const double tau = params().yaw_offset_time_constant;
      const double a = !yaw_offset_valid_ ? 1.0 : (step > 0.0 ? step / (tau + step) : 0.0);
      yaw_offset_ = wrap_angle(yaw_offset_ + a * e);
      yaw_offset_valid_ = true;
    }
  } else {
    const Eigen::Matrix3d R = rotation_ib(s.roll_pitch[0], s.roll_pitch[1], kf_.x()[kKfPsi]);
    const Eigen::Vector3d v_I = R * observer_.v_B();
    kf_.assign_planar(observer_.b_I().head<2>(), v_I.head<2>());
    if (!h.imu_stale && yaw_offset_valid_) {
      const double psi_rate = euler_rate_matrix(s.roll_pitch[0], s.roll_pitch[1]).row(2).dot(s.w_B);
      kf_.assign_yaw(s.imu_yaw + yaw_offset_, psi_rate);
    }
  }
}

bool PaperEstimator::write(Estimate& e) const {
  const Samples& s = samples();
  State& x = e.x;
  x.p_I() = kf_.x().head<3>();
  x.x[kPhi] = s.roll_pitch[0];
  x.x[kTheta] = s.roll_pitch[1];
  x.x[kPsi] = kf_.x()[kKfPsi];
  x.v_B() = observer_.v_B();
  x.w_B() = s.w_B;
  e.sigma = kf_.P().diagonal().head<4>().cwiseMax(0.0).cwiseSqrt();
  return kf_.P().allFinite() && observer_.state().allFinite();
}

}  // namespace glidetrack
