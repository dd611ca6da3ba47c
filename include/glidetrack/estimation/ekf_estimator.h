// SPDX-License-Identifier: BSD-3-Clause
// The recommended estimator: one extended Kalman filter on the Eq. (2) model (model_ekf.h),
// with the water current in its state.
//
// predict(step):  the filter's prediction over step with the inputs.
// correct(y):     the IMU attitude and rates, then the depth, then every tag fix inside the gate.
// Estimate:       the filter's state (yaw wrapped), its standard deviations and current.
#pragma once

#include "glidetrack/estimation/estimator.h"

namespace glidetrack {

class ModelEkfEstimator final : public Estimator {
 public:
  /// Copies the model. Throws std::invalid_argument on invalid params.
  ModelEkfEstimator(const GliderModel& model, const EstimatorParams& params);

  const ModelEkf& filter() const { return ekf_; }

 private:
  void restart(const State& s, bool new_run) override;
  void predict(double step) override;
  void correct(const MeasurementBundle& y, double step) override;
  bool write(Estimate& e) const override;

  ModelEkf ekf_;
};

}  // namespace glidetrack
