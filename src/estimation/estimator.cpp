// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/estimation/estimator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "glidetrack/estimation/ekf_estimator.h"
#include "glidetrack/estimation/paper_estimator.h"
#include "glidetrack/model/kinematics.h"

namespace glidetrack {

std::string check(const EstimatorParams& p) { return check_params(p); }

namespace {
const EstimatorParams& checked(const EstimatorParams& p) {
  if (std::string m = check(p); !m.empty()) throw std::invalid_argument("estimator: " + m);
  return p;
}
}  // namespace

Estimator::Estimator(const EstimatorParams& params) : params_(checked(params)) {}

std::unique_ptr<Estimator> make_estimator(const GliderModel& model, const EstimatorParams& params) {
  if (params.kind == EstimatorKind::kModelEkf) return std::make_unique<ModelEkfEstimator>(model, params);
  return std::make_unique<PaperEstimator>(model, params);
}

void Estimator::reset(const State& initial, double t0) {
  if (!initial.x.allFinite() || !std::isfinite(t0))
    throw std::invalid_argument("estimator: the initial state and time must be finite");
  restart(initial, true);
  samples_ = Samples{};
  samples_.roll_pitch = initial.euler().head<2>();
  samples_.w_B = initial.w_B();
  samples_.z = initial.x[kZ];
  est_ = Estimate{};
  est_.t = t0;
  est_.x = initial;
  est_.x.x[kPsi] = wrap_angle(initial.psi());
  Estimate restarted;
  write(restarted);
  est_.sigma = restarted.sigma;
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
  Samples& s = samples_;
  s.imu_now = false;
  if (y.imu.valid) {
    if (y.imu.euler.allFinite() && y.imu.w_B.allFinite()) {
      s.roll_pitch = y.imu.euler.head<2>();
      s.imu_yaw = y.imu.euler[2];
      s.w_B = y.imu.w_B;
      s.have_imu = s.imu_now = true;
      h.time_since_imu = 0.0;
    } else {
      ++h.nonfinite_rejected;
    }
  }
  s.z_previous = s.z;
  s.depth_was_stale = h.depth_stale;
  s.depth_now = false;
  if (y.depth.valid) {
    if (std::isfinite(y.depth.z)) {
      s.z = y.depth.z;
      s.have_depth = s.depth_now = true;
      h.time_since_depth = 0.0;
    } else {
      ++h.nonfinite_rejected;
    }
  }
  if (std::isfinite(u.m0) && std::isfinite(u.delta)) {
    s.u = u;
  } else {
    h.input_rejected = true;
  }
  h.imu_stale = !s.have_imu || h.time_since_imu > params_.imu_timeout;
  h.depth_stale = !s.have_depth || h.time_since_depth > params_.depth_timeout;

  // 2 and 3. The pipeline's prediction and correction.
  if (step > 0.0) predict(step);
  correct(y, step);
  h.nonfinite_total += h.nonfinite_rejected;
  h.tags_fresh = h.time_since_tag <= params_.tag_timeout;
  h.dead_reckoning = !h.tags_fresh;

  // 4. Output, with the last line of defence against a non-finite state.
  const bool internals_finite = write(est_);
  if (!est_.x.x.allFinite() || !internals_finite || !est_.sigma.allFinite() || !est_.current_I.allFinite()) {
    restart(last_good_, false);
    Estimate restarted;
    write(restarted);
    est_.x = last_good_;
    est_.sigma = restarted.sigma;
    est_.current_I.setZero();
    h.recovered = true;
  } else {
    last_good_ = est_.x;
  }
  return est_;
}

}  // namespace glidetrack
