// SPDX-License-Identifier: BSD-3-Clause
// A full-state extended Kalman filter on the Eq. (2) model, the recommended estimator of the
// output-feedback loop (docs/estimation.md). It replaces the paper's pair of a constant-velocity
// tag filter and a depth-driven velocity observer (Sec. 5.3) by one filter that
//   * propagates the whole state with the glider model and the inputs the actuators report,
//   * fuses every sensor where it carries information: IMU roll, pitch and yaw and the gyro
//     rates, the pressure depth and each AprilTag fix (position and yaw),
//   * estimates the horizontal water current and the IMU heading offset as extra states.
// So the attitude and body rates are smoothed by the rigid-body dynamics instead of being
// passed on raw, the yaw is carried by the gyro between fixes, and dead reckoning without tags
// is the same filter without tag updates.
//
// State (19): s = [p_I (3), Euler ZYX (phi, theta, psi) (3), v_B (3), w_B (3), c_xy (2), b_psi,
//                   dC_D0, dC_L^alpha, dC_M0, d(m_w r_w3)]
//   p_I   position of O, frame I [m];   v_B velocity relative to the water, frame B [m/s]
//   w_B   body rates [rad/s];            c_xy horizontal current, frame I [m/s] (random walk)
//   b_psi IMU heading offset: psi_imu = psi + b_psi [rad] (random walk)
//   the last four: offsets of the model's drag, lift slope, pitch moment and pendulum moment
//   from the vehicle file (random walks), which the glide-path loads depend on most. They
//   carry the model error that would otherwise bias the velocity and make dead reckoning drift.
// Process:  p_dot = R v_B + [c_xy, 0],  Psi_dot = S_w w_B,  (v_dot, w_dot) of Eq. (2) with the
// achieved inputs; the model error enters as white accelerations (q_velocity, q_rate).
// Discretisation: RK4 substeps for the mean; Phi = I + A dt + (A dt)^2 / 2 with A the Jacobian
// of the model by forward differences at the start of the step; Q_d = Q_c dt.
// Updates: sequential scalar updates, each with the innovation wrapped for angles. The fixes
// of one camera frame are each gated against the prediction (chi-square, 4 dof) and the
// accepted ones fused as their inverse-variance mean, with the variance
// (sigma0 + sigma_per_m * range)^2 of each fix.
// Fixed-size Eigen throughout: nothing allocates.
#pragma once

#include <Eigen/Core>
#include <string>

#include "glidetrack/estimation/measurements.h"
#include "glidetrack/io/param_schema.h"
#include "glidetrack/model/glider_model.h"

namespace glidetrack {

inline constexpr int kEkfStates = 19;
using EkfVector = Eigen::Matrix<double, kEkfStates, 1>;
using EkfMatrix = Eigen::Matrix<double, kEkfStates, kEkfStates>;

/// Index of the states beyond the 12 of Eq. (1), which keep their StateIndex positions.
enum EkfIndex : int {
  kEkfCurrentX = 12,
  kEkfCurrentY = 13,
  kEkfYawBias = 14,
  kEkfDragOffset = 15,           ///< offset of C_D0 [-]
  kEkfLiftSlopeOffset = 16,      ///< offset of C_L^alpha [1/rad]
  kEkfPitchMomentOffset = 17,    ///< offset of C_M0 [m]
  kEkfGravityMomentOffset = 18,  ///< offset of m_w r_w3 [kg m]
};

/// Settings of the filter; each one's key, unit, range and meaning: ParamSchema below.
struct ModelEkfParams {
  // Process noise: continuous-time spectral densities (variance per second).
  double q_position = 1e-6;
  double q_attitude = 1e-6;
  double q_velocity = 1e-7;
  double q_rate = 1e-5;
  double q_current = 1e-7;
  double q_yaw_bias = 1e-7;
  double q_parameter_share = 1e-3;
  // Measurement noise: standard deviations.
  double imu_roll_pitch_sigma = 0.0087266462599716;  // 0.5 deg
  double imu_yaw_sigma = 0.0174532925199433;         // 1 deg
  double gyro_sigma = 0.005;
  double depth_sigma = 0.002;
  double tag_position_sigma0 = 0.01;
  double tag_position_sigma_per_m = 0.015;
  double tag_yaw_sigma0 = 0.0174532925199433;       // 1 deg
  double tag_yaw_sigma_per_m = 0.0174532925199433;  // 1 deg per m
  double tag_gate = 18.47;
  // Initial standard deviations.
  double initial_position_sigma = 0.05;
  double initial_attitude_sigma = 0.05;
  double initial_velocity_sigma = 0.02;
  double initial_rate_sigma = 0.01;
  double initial_current_sigma = 0.005;
  double initial_yaw_bias_sigma = 0.1;
  double initial_parameter_share = 0.2;
  int substeps = 2;
  double max_speed = 1.0;
};

/// The `model_ekf` map of an estimator file (config/sensors/estimator_ekf.yaml).
template <>
struct ParamSchema<ModelEkfParams> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using P = ModelEkfParams;
    v.field(number("process_noise.position", "q_position", &P::q_position, "m^2/s", non_negative(),
                   "unmodelled motion of O"));
    v.field(number("process_noise.attitude", "q_attitude", &P::q_attitude, "rad^2/s", non_negative(),
                   "unmodelled attitude motion"));
    v.field(number("process_noise.velocity", "q_velocity", &P::q_velocity, "(m/s^2)^2 s", non_negative(),
                   "model error in v_dot"));
    v.field(
        number("process_noise.rate", "q_rate", &P::q_rate, "(rad/s^2)^2 s", non_negative(), "model error in w_dot"));
    v.field(number("process_noise.current", "q_current", &P::q_current, "(m/s)^2/s", non_negative(),
                   "drift of the water current"));
    v.field(number("process_noise.yaw_bias", "q_yaw_bias", &P::q_yaw_bias, "rad^2/s", non_negative(),
                   "drift of the IMU heading offset"));
    v.field(number("process_noise.parameter_share", "q_parameter_share", &P::q_parameter_share, "1/sqrt(s)",
                   non_negative(), "drift of each model offset, as a share of its nominal coefficient"));
    v.field(number("measurement_sigma.imu_roll_pitch", "imu_roll_pitch_sigma", &P::imu_roll_pitch_sigma, "rad",
                   positive(), "IMU roll and pitch"));
    v.field(number("measurement_sigma.imu_yaw", "imu_yaw_sigma", &P::imu_yaw_sigma, "rad", positive(), "IMU yaw"));
    v.field(number("measurement_sigma.gyro", "gyro_sigma", &P::gyro_sigma, "rad/s", positive(), "gyro rates"));
    v.field(number("measurement_sigma.depth", "depth_sigma", &P::depth_sigma, "m", positive(), "pressure depth"));
    v.field(number("measurement_sigma.tag_position0", "tag_position_sigma0", &P::tag_position_sigma0, "m", positive(),
                   "a tag fix's position at range 0: sigma(d) = tag_position0 + tag_position_per_m d"));
    v.field(number("measurement_sigma.tag_position_per_m", "tag_position_sigma_per_m", &P::tag_position_sigma_per_m,
                   "m/m", non_negative(), "growth of a tag fix's position sigma with range"));
    v.field(number("measurement_sigma.tag_yaw0", "tag_yaw_sigma0", &P::tag_yaw_sigma0, "rad", positive(),
                   "a tag fix's yaw at range 0"));
    v.field(number("measurement_sigma.tag_yaw_per_m", "tag_yaw_sigma_per_m", &P::tag_yaw_sigma_per_m, "rad/m",
                   non_negative(), "growth of a tag fix's yaw sigma with range"));
    v.field(number("initial_sigma.position", "initial_position_sigma", &P::initial_position_sigma, "m", positive(),
                   "initial standard deviation of p_I"));
    v.field(number("initial_sigma.attitude", "initial_attitude_sigma", &P::initial_attitude_sigma, "rad", positive(),
                   "of the Euler angles"));
    v.field(number("initial_sigma.velocity", "initial_velocity_sigma", &P::initial_velocity_sigma, "m/s", positive(),
                   "of v_B"));
    v.field(number("initial_sigma.rate", "initial_rate_sigma", &P::initial_rate_sigma, "rad/s", positive(), "of w_B"));
    v.field(number("initial_sigma.current", "initial_current_sigma", &P::initial_current_sigma, "m/s", positive(),
                   "of the horizontal current"));
    v.field(number("initial_sigma.yaw_bias", "initial_yaw_bias_sigma", &P::initial_yaw_bias_sigma, "rad", positive(),
                   "of the IMU heading offset"));
    v.field(number("initial_sigma.parameter_share", "initial_parameter_share", &P::initial_parameter_share, "1",
                   positive(), "of each model offset, as a share of its nominal coefficient"));
    v.field(
        number("tag_gate", &P::tag_gate, "1", positive(), "NIS limit of one fix (18.47: chi-square, 4 dof, 99.9 %)"));
    v.field(integer("substeps", &P::substeps, "1", in_closed(1.0, 100.0), "RK4 substeps per prediction"));
    v.field(number("max_speed", &P::max_speed, "m/s", positive(), "guard on |v_B|"));
  }
};

/// Empty string if valid, else the first problem ("key: expected ..., got ...").
std::string check(const ModelEkfParams& p);

class ModelEkf {
 public:
  /// Copies the model. Throws std::invalid_argument on invalid parameters.
  ModelEkf(const GliderModel& model, const ModelEkfParams& params);

  /// Mean = the given state, zero current, zero heading offset; P from the initial sigmas.
  void reset(const Vector12& x);

  /// Propagates over dt [s] with the inputs u held; ignored unless dt is finite and > 0.
  void predict(const Input& u, double dt);

  /// IMU attitude (roll, pitch, yaw) and gyro rates. Returns false (nothing fused) if not finite.
  bool update_imu(const Eigen::Vector3d& euler, const Eigen::Vector3d& w_B);
  /// Pressure depth [m].
  bool update_depth(double z);
  /// The fixes of one camera frame. Returns the number accepted; `gated` counts those rejected.
  int update_tags(const CameraFrame& frame, int& gated, int& nonfinite);

  /// Writes the planar position and yaw of the mean (used to restore a known pose).
  const EkfVector& x() const { return x_; }
  const EkfMatrix& P() const { return P_; }
  Vector12 state() const { return x_.head<12>(); }
  Eigen::Vector3d current_I() const { return {x_[kEkfCurrentX], x_[kEkfCurrentY], 0.0}; }
  /// The vehicle parameters with the estimated offsets applied.
  VehicleParams corrected_params() const;
  const ModelEkfParams& params() const { return params_; }

 private:
  void scalar_update(int index, double innovation, double variance);
  void process_model(const EkfVector& s, const Input& u, EkfVector& ds) const;

  GliderModel model_;
  ModelEkfParams params_;
  Eigen::Vector4d nominal_;  // |C_D0|, |C_L^alpha|, |C_M0|, |m_w r_w3| of the model (scales of the offsets)
  EkfVector x_ = EkfVector::Zero();
  EkfMatrix P_ = EkfMatrix::Identity();
};

}  // namespace glidetrack
