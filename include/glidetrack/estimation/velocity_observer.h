// SPDX-License-Identifier: BSD-3-Clause
// The model-based velocity observer of Sec. 5.3, driven by the depth error z - z_hat:
//   v_hat_dot = M^-1 ((M v_hat) x w_B + m0 g R^T k + F_ext(v_hat, delta)) + K1 R^T [0, 0, z - z_hat]
//   b_hat_dot = R v_hat + K2 [0, 0, z - z_hat]
// with R = R(phi, theta, psi) of Eq. (2) built from the IMU roll and pitch and the estimated yaw,
// w_B the IMU body rates, m0 and delta the inputs applied to the plant, z the pressure-sensor
// depth and z_hat the third element of b_hat. The first term is the v_dot row of Eq. (2),
// evaluated by GliderModel::derivative() (rp1 does not enter it). K1 and K2 are diagonal;
// only the third entry of K2 acts. b_hat carries the planar position when no tags are seen.
// Integration: one classical RK4 step per call. Attitude, rates and inputs are held over the
// step; the measured depth is interpolated linearly from its value at the start of the step
// to its value at the end (holding it would bias z_hat and v_hat by the half-step lag z_dot dt/2).
// As a guard against corrupt inputs, |v_hat| is limited to max_speed and a step that would
// turn the state non-finite is discarded.
#pragma once

#include <Eigen/Core>
#include <string>

#include "glidetrack/io/param_schema.h"
#include "glidetrack/model/glider_model.h"

namespace glidetrack {

using Vector6 = Eigen::Matrix<double, 6, 1>;

/// Settings of the observer; each one's key, unit, range and meaning: ParamSchema below.
struct VelocityObserverParams {
  Eigen::Vector3d K1{1.0, 1.0, 1.0};
  Eigen::Vector3d K2{0.5, 0.5, 0.5};
  double max_speed = 1.0;
};

/// The `observer` map of an estimator file (config/sensors/estimator.yaml).
template <>
struct ParamSchema<VelocityObserverParams> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using O = VelocityObserverParams;
    v.field(vector3("K1", &O::K1, "1/s^2", finite(), "diagonal of K1, the depth-error gain of v_hat_dot"));
    v.field(
        vector3("K2", &O::K2, "1/s", finite(), "diagonal of K2, the depth-error gain of b_hat_dot; only K2[2] acts"));
    // The glider moves at < 0.2 m/s: a larger |v_hat| is a corrupt input.
    v.field(number("max_speed", &O::max_speed, "m/s", positive(), "limit on |v_hat|"));
  }
};

/// Empty string if valid, else the first problem ("key: expected ..., got ...").
std::string check(const VelocityObserverParams& p);

/// What the observer reads at one step, held constant over the step.
struct ObserverInput {
  Eigen::Vector3d euler = Eigen::Vector3d::Zero();  ///< roll, pitch (IMU), yaw (estimate) [rad]
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();    ///< body rates (IMU) [rad/s]
  double m0 = 0.0;       ///< net buoyancy [kg]
  double delta = 0.0;    ///< tail angle [rad]
  double z_start = 0.0;  ///< measured depth at the start of the step [m]
  double z_end = 0.0;    ///< measured depth at the end of the step [m]
  bool depth_valid = false;  ///< false: no depth, the correction terms are switched off
};

class VelocityObserver {
 public:
  /// Throws std::invalid_argument on invalid parameters.
  VelocityObserver(const GliderModel& model, const VelocityObserverParams& params);

  void reset(const Eigen::Vector3d& v_B, const Eigen::Vector3d& b_I);

  /// d/dt of s = [v_hat (body) [m/s]; b_hat (frame I) [m]] for the given input and measured
  /// depth z [m] (ignored unless in.depth_valid).
  Vector6 derivative(const Vector6& s, const ObserverInput& in, double z) const;

  /// One RK4 step of dt [s]. Returns false (state unchanged) if dt is not finite and > 0, the
  /// input is not finite, or the step would turn the state non-finite. Allocates nothing.
  bool step(const ObserverInput& in, double dt);

  /// Re-anchors the planar position of b_hat [m] (to the tag-based position while tags are seen).
  void set_planar_position(const Eigen::Vector2d& p_xy);

  Eigen::Vector3d v_B() const { return s_.head<3>(); }
  Eigen::Vector3d b_I() const { return s_.tail<3>(); }
  const Vector6& state() const { return s_; }
  const VelocityObserverParams& params() const { return params_; }

 private:
  GliderModel model_;
  VelocityObserverParams params_;
  Vector6 s_ = Vector6::Zero();
};

}  // namespace glidetrack
