// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/estimation/estimator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "glidetrack/model/kinematics.h"

namespace glidetrack {

std::string check(const EstimatorParams& p) { return check_params(p); }

namespace {
const EstimatorParams& checked(const EstimatorParams& p) {
  if (std::string m = check(p); !m.empty()) throw std::invalid_argument("estimator: " + m);
  return p;
}
}  // namespace

Estimator::Estimator(const GliderModel& model, const EstimatorParams& params)
    : params_(checked(params)), kf_(params_.kf), observer_(model, params_.observer), ekf_(model, params_.ekf) {
  reset(State{});
}

void Estimator::reset(const State& initial, double t0) {
  if (!initial.x.allFinite() || !std::isfinite(t0))
    throw std::invalid_argument("estimator: the initial state and time must be finite");
  kf_.reset(initial.p_I(), initial.psi());
  observer_.reset(initial.v_B(), initial.p_I());
  ekf_.reset(initial.x);
  roll_pitch_ = initial.euler().head<2>();
  w_B_ = initial.w_B();
  imu_yaw_ = 0.0;
  z_meas_ = initial.x[kZ];
  have_imu_ = have_depth_ = false;
  yaw_offset_ = 0.0;
  yaw_offset_valid_ = false;
  u_ = Input{};
  est_ = Estimate{};
  est_.t = t0;
  est_.x = initial;
  est_.x.x[kPsi] = wrap_angle(initial.psi());
  est_.sigma = kf_.P().diagonal().head<4>().cwiseSqrt();
  last_good_ = est_.x;
}

const Estimate& Estimator::update(const MeasurementBundle& y, const Input& u, double dt) {
  EstimatorHealth& h = est_.health;
  h.tags_accepted = h.tags_gated = h.nonfinite_rejected = 0;
  h.input_rejected = h.dt_rejected = h.dt_clamped = h.recovered = false;

  double step = 0.0;
  if (!(std::isfinite(dt) && dt >= 0.0)) {
    h.dt_rejected = true;
  } else {
    step = std::min(dt, params_.max_dt);
    h.dt_clamped = dt > params_.max_dt;
    est_.t += dt;
    h.time_since_tag += dt;
    h.time_since_imu += dt;
    h.time_since_depth += dt;
  }

  // 1. Accept finite samples only; a rejected one counts as not arrived.
  bool imu_now = false;
  if (y.imu.valid) {
    if (y.imu.euler.allFinite() && y.imu.w_B.allFinite()) {
      roll_pitch_ = y.imu.euler.head<2>();
      imu_yaw_ = y.imu.euler[2];
      w_B_ = y.imu.w_B;
      have_imu_ = imu_now = true;
      h.time_since_imu = 0.0;
    } else {
      ++h.nonfinite_rejected;
    }
  }
  const double z_previous = z_meas_;
  const bool depth_was_stale = h.depth_stale;
  bool depth_now = false;
  if (y.depth.valid) {
    if (std::isfinite(y.depth.z)) {
      z_meas_ = y.depth.z;
      have_depth_ = depth_now = true;
      h.time_since_depth = 0.0;
    } else {
      ++h.nonfinite_rejected;
    }
  }
  if (std::isfinite(u.m0) && std::isfinite(u.delta)) {
    u_ = u;
  } else {
    h.input_rejected = true;
  }
  h.imu_stale = !have_imu_ || h.time_since_imu > params_.imu_timeout;
  h.depth_stale = !have_depth_ || h.time_since_depth > params_.depth_timeout;

  if (params_.kind == EstimatorKind::kModelEkf) {
    propagate_ekf(y, step, imu_now, depth_now);
  } else {
    propagate_paper(y, step, imu_now, depth_now, z_previous, depth_was_stale);
  }
  h.nonfinite_total += h.nonfinite_rejected;
  h.tags_fresh = h.time_since_tag <= params_.tag_timeout;
  h.dead_reckoning = !h.tags_fresh;

  // Output, with the last line of defence against non-finite internals.
  State& s = est_.x;
  bool internals_finite = true;
  if (params_.kind == EstimatorKind::kModelEkf) {
    s.x = ekf_.state();
    s.x[kPsi] = wrap_angle(s.x[kPsi]);
    const EkfMatrix& P = ekf_.P();
    est_.sigma = Eigen::Vector4d(P(kX, kX), P(kY, kY), P(kZ, kZ), P(kPsi, kPsi)).cwiseMax(0.0).cwiseSqrt();
    est_.current_I = ekf_.current_I();
    internals_finite = ekf_.x().allFinite() && P.allFinite();
  } else {
    s.p_I() = kf_.x().head<3>();
    s.x[kPhi] = roll_pitch_[0];
    s.x[kTheta] = roll_pitch_[1];
    s.x[kPsi] = kf_.x()[kKfPsi];
    s.v_B() = observer_.v_B();
    s.w_B() = w_B_;
    est_.sigma = kf_.P().diagonal().head<4>().cwiseMax(0.0).cwiseSqrt();
    internals_finite = kf_.P().allFinite() && observer_.state().allFinite();
  }
  if (!s.x.allFinite() || !internals_finite || !est_.sigma.allFinite() || !est_.current_I.allFinite()) {
    kf_.reset(last_good_.p_I(), last_good_.psi());
    observer_.reset(last_good_.v_B(), last_good_.p_I());
    ekf_.reset(last_good_.x);
    s = last_good_;
    est_.sigma = kf_.P().diagonal().head<4>().cwiseSqrt();
    est_.current_I.setZero();
    h.recovered = true;
  } else {
    last_good_ = s;
  }
  return est_;
}

void Estimator::propagate_paper(const MeasurementBundle& y, double step, bool imu_now, bool depth_now,
                                double z_previous, bool depth_was_stale) {
  EstimatorHealth& h = est_.health;

  if (step > 0.0) {
    kf_.predict(step);
    ObserverInput in;
    in.euler << roll_pitch_, kf_.x()[kKfPsi];
    in.w_B = w_B_;
    in.m0 = u_.m0;
    in.delta = u_.delta;
    in.z_start = depth_was_stale ? z_meas_ : z_previous;
    in.z_end = z_meas_;
    in.depth_valid = !h.depth_stale;
    observer_.step(in, step);
  }

  // 4. Measurement updates.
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
  if (depth_now) kf_.update_depth(z_meas_);

  // 5. Mode of Sec. 5.3.
  if (h.time_since_tag <= params_.tag_timeout) {
    observer_.set_planar_position(kf_.x().head<2>());
    if (imu_now && h.tags_accepted > 0) {
      const double e = wrap_angle(kf_.x()[kKfPsi] - imu_yaw_ - yaw_offset_);
      const double tau = params_.yaw_offset_time_constant;
      const double a = !yaw_offset_valid_ ? 1.0 : (step > 0.0 ? step / (tau + step) : 0.0);
      yaw_offset_ = wrap_angle(yaw_offset_ + a * e);
      yaw_offset_valid_ = true;
    }
  } else {
    const Eigen::Matrix3d R = rotation_ib(roll_pitch_[0], roll_pitch_[1], kf_.x()[kKfPsi]);
    const Eigen::Vector3d v_I = R * observer_.v_B();
    kf_.assign_planar(observer_.b_I().head<2>(), v_I.head<2>());
    if (!h.imu_stale && yaw_offset_valid_) {
      const double psi_rate = euler_rate_matrix(roll_pitch_[0], roll_pitch_[1]).row(2).dot(w_B_);
      kf_.assign_yaw(imu_yaw_ + yaw_offset_, psi_rate);
    }
  }

}

void Estimator::propagate_ekf(const MeasurementBundle& y, double step, bool imu_now, bool depth_now) {
  EstimatorHealth& h = est_.health;
  if (step > 0.0) ekf_.predict(u_, step);
  if (imu_now) ekf_.update_imu(Eigen::Vector3d(roll_pitch_[0], roll_pitch_[1], imu_yaw_), w_B_);
  if (depth_now) ekf_.update_depth(z_meas_);
  if (y.camera.valid) {
    int gated = 0, nonfinite = 0;
    h.tags_accepted = ekf_.update_tags(y.camera, gated, nonfinite);
    h.tags_gated = gated;
    h.nonfinite_rejected += nonfinite;
  }
  if (h.tags_accepted > 0) h.time_since_tag = 0.0;
}

}  // namespace glidetrack
