// SPDX-License-Identifier: BSD-3-Clause
// The Kalman filter of Sec. 5.3 that fuses AprilTag positions, AprilTag yaw angles and the
// pressure-sensor depth. Eight states, constant-velocity model (values of the authors' field code):
//   s = [x, y, z, psi, x_dot, y_dot, z_dot, psi_dot]       (frame I, [m], [rad], [m/s], [rad/s])
//   predict:  s <- F s,  F = [I4, dt I4; 0, I4],  P <- F P F^T + Q (dt / q_period)
//   tag:      y = [x, y, z, psi],  R = diag(0.1, 0.1, 0.1, (10 deg)^2)
//   depth:    y = z,               R = 0.02
// P0 = 0.5 I, Q = diag(0.25, 0.25, 0.25, 3 deg, 0.05, 0.05, 0.05, 1.5 deg), the angle entries
// being the radian values used as variances, as in the field code. Q is the process noise
// added over one period q_period = 0.1 s (the 10 Hz loop of Sec. 5.3); other steps scale it by
// dt / q_period so the filter behaves the same at any rate.
// The yaw innovation is wrapped to (-pi, pi] and the yaw state is kept in (-pi, pi].
// Measurement updates use P <- P - K (P H^T)^T followed by symmetrisation (as PX4's EKF does),
// four times cheaper than the Joseph form for 8 states; P stays symmetric positive definite
// (tests/estimation/test_kalman.cpp checks it over 5000 random predict/update cycles).
// Fixed-size Eigen throughout: nothing allocates.
#pragma once

#include <Eigen/Core>
#include <string>

#include "glidetrack/io/param_schema.h"

namespace glidetrack {

using Vector8 = Eigen::Matrix<double, 8, 1>;
using Matrix8 = Eigen::Matrix<double, 8, 8>;

/// Index of each filter state.
enum TagKfIndex : int { kKfX = 0, kKfY, kKfZ, kKfPsi, kKfXDot, kKfYDot, kKfZDot, kKfPsiDot };

/// Settings of the filter; each one's key, unit, range and meaning: ParamSchema below.
struct TagKalmanParams {
  double initial_variance = 0.5;
  double q_period = 0.1;
  double q_position = 0.25;
  double q_yaw = 0.05235987755982988;  // 3 deg as a number
  double q_velocity = 0.05;
  double q_yaw_rate = 0.02617993877991494;  // 1.5 deg as a number
  double r_tag_position = 0.1;
  double r_tag_yaw = 0.030461741978670857;  // (10 deg)^2
  double r_depth = 0.02;
  double tag_gate = 18.47;
  Vector8 q_diagonal() const;
};

/// The `kalman_filter` map of an estimator file (config/sensors/estimator.yaml).
template <>
struct ParamSchema<TagKalmanParams> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using K = TagKalmanParams;
    v.field(number("initial_variance", &K::initial_variance, "m^2, rad^2, ...", positive(), "P0 = initial_variance I"));
    v.field(number("process_noise.period", "q_period", &K::q_period, "s", positive(),
                   "period over which Q is added; other steps scale it by dt / period"));
    v.field(number("process_noise.position", "q_position", &K::q_position, "m^2", non_negative(), "Q of x, y, z"));
    v.field(number("process_noise.yaw", "q_yaw", &K::q_yaw, "rad^2", non_negative(), "Q of psi"));
    v.field(number("process_noise.velocity", "q_velocity", &K::q_velocity, "(m/s)^2", non_negative(),
                   "Q of x_dot, y_dot, z_dot"));
    v.field(
        number("process_noise.yaw_rate", "q_yaw_rate", &K::q_yaw_rate, "(rad/s)^2", non_negative(), "Q of psi_dot"));
    v.field(number("measurement_variance.tag_position", "r_tag_position", &K::r_tag_position, "m^2", positive(),
                   "variance of a tag fix's x, y, z"));
    v.field(number("measurement_variance.tag_yaw", "r_tag_yaw", &K::r_tag_yaw, "rad^2", positive(),
                   "variance of a tag fix's yaw"));
    v.field(number("measurement_variance.depth", "r_depth", &K::r_depth, "m^2", positive(),
                   "variance of the pressure depth"));
    v.field(number("tag_gate", &K::tag_gate, "1", positive(),
                   "a fix whose NIS y^T S^-1 y exceeds this is an outlier (18.47: chi-square, 4 dof, 99.9 %)"));
  }
};

/// Empty string if valid, else the first problem ("key: expected ..., got ...").
std::string check(const TagKalmanParams& p);

class TagKalmanFilter {
 public:
  enum class Update { kAccepted, kRejectedGate, kRejectedNonFinite };

  /// Throws std::invalid_argument on invalid parameters.
  explicit TagKalmanFilter(const TagKalmanParams& params);

  /// Mean [p_I, psi, 0, 0, 0, 0] and P = P0.
  void reset(const Eigen::Vector3d& p_I, double psi);

  /// Constant-velocity prediction over dt [s]; ignored unless dt is finite and > 0.
  void predict(double dt);

  /// Fuses one tag fix: robot position p_I [m] and yaw psi [rad]. Non-finite fixes and fixes
  /// beyond the gate leave the filter unchanged.
  Update update_tag(const Eigen::Vector3d& p_I, double psi);

  /// Fuses a depth z [m]. Non-finite depths leave the filter unchanged.
  Update update_depth(double z);

  /// Sets the planar position [m] and velocity [m/s] of the mean, leaving P alone: the
  /// dead-reckoning mode of Sec. 5.3, where the observer carries the planar position.
  void assign_planar(const Eigen::Vector2d& p_xy, const Eigen::Vector2d& v_xy);
  /// Sets yaw [rad] (wrapped) and yaw rate [rad/s] of the mean, leaving P alone: the IMU
  /// carries the yaw in dead-reckoning mode.
  void assign_yaw(double psi, double psi_rate);

  const Vector8& x() const { return x_; }
  const Matrix8& P() const { return P_; }
  const TagKalmanParams& params() const { return params_; }
  /// Normalised innovation squared of the last update_tag() call (also when rejected).
  double last_nis() const { return last_nis_; }

 private:
  void symmetrize();
  TagKalmanParams params_;
  Vector8 q_;
  Vector8 x_ = Vector8::Zero();
  Matrix8 P_ = Matrix8::Identity();
  double last_nis_ = 0.0;
};

}  // namespace glidetrack
