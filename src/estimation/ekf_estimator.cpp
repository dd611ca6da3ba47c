// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/estimation/ekf_estimator.h"

#include "glidetrack/model/kinematics.h"

namespace glidetrack {

ModelEkfEstimator::ModelEkfEstimator(const GliderModel& model, const EstimatorParams& params)
    : Estimator(params), ekf_(model, this->params().ekf) {
  reset(State{});
}

void ModelEkfEstimator::restart(const State& s, bool) { ekf_.reset(s.x); }

void ModelEkfEstimator::predict(double step) { ekf_.predict(samples().u, step); }

void ModelEkfEstimator::correct(const MeasurementBundle& y, double) {
  const Samples& s = samples();
  EstimatorHealth& h = health();
  if (s.imu_now) ekf_.update_imu(Eigen::Vector3d(s.roll_pitch[0], s.roll_pitch[1], s.imu_yaw), s.w_B);
  if (s.depth_now) ekf_.update_depth(s.z);
  if (y.camera.valid) {
    int gated = 0, nonfinite = 0;
    h.tags_accepted = ekf_.update_tags(y.camera, gated, nonfinite);
    h.tags_gated = gated;
    h.nonfinite_rejected += nonfinite;
  }
  if (h.tags_accepted > 0) h.time_since_tag = 0.0;
}

bool ModelEkfEstimator::write(Estimate& e) const {
  e.x.x = ekf_.state();
  e.x.x[kPsi] = wrap_angle(e.x.x[kPsi]);
  const EkfMatrix& P = ekf_.P();
  e.sigma = Eigen::Vector4d(P(kX, kX), P(kY, kY), P(kZ, kZ), P(kPsi, kPsi)).cwiseMax(0.0).cwiseSqrt();
  e.current_I = ekf_.current_I();
  return ekf_.x().allFinite() && P.allFinite();
}

}  // namespace glidetrack
