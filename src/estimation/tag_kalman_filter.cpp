// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/estimation/tag_kalman_filter.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

#include "glidetrack/model/kinematics.h"

namespace glidetrack {

Vector8 TagKalmanParams::q_diagonal() const {
  Vector8 q;
  q << q_position, q_position, q_position, q_yaw, q_velocity, q_velocity, q_velocity, q_yaw_rate;
  return q;
}

std::string check(const TagKalmanParams& p) { return check_params(p); }

TagKalmanFilter::TagKalmanFilter(const TagKalmanParams& params) : params_(params) {
  if (std::string m = check(params_); !m.empty()) throw std::invalid_argument("Kalman filter: " + m);
  q_ = params_.q_diagonal();
  reset(Eigen::Vector3d::Zero(), 0.0);
}

void TagKalmanFilter::reset(const Eigen::Vector3d& p_I, double psi) {
  x_.setZero();
  x_.head<3>() = p_I;
  x_[kKfPsi] = wrap_angle(psi);
  P_ = params_.initial_variance * Matrix8::Identity();
  last_nis_ = 0.0;
}

void TagKalmanFilter::predict(double dt) {
  if (!(std::isfinite(dt) && dt > 0.0)) return;
  // F = [I, dt I; 0, I] applied block-wise: with P = [A, B; B^T, D],
  // F P F^T = [A + dt (B + B^T) + dt^2 D, B + dt D; (B + dt D)^T, D].
  x_.head<4>() += dt * x_.tail<4>();
  x_[kKfPsi] = wrap_angle(x_[kKfPsi]);
  const Eigen::Matrix4d B = P_.topRightCorner<4, 4>();
  const Eigen::Matrix4d D = P_.bottomRightCorner<4, 4>();
  P_.topLeftCorner<4, 4>() += dt * (B + B.transpose()) + (dt * dt) * D;
  P_.topRightCorner<4, 4>() = B + dt * D;
  P_.bottomLeftCorner<4, 4>() = P_.topRightCorner<4, 4>().transpose();
  P_.diagonal() += q_ * (dt / params_.q_period);
}

TagKalmanFilter::Update TagKalmanFilter::update_tag(const Eigen::Vector3d& p_I, double psi) {
  if (!p_I.allFinite() || !std::isfinite(psi)) return Update::kRejectedNonFinite;
  Eigen::Vector4d y;
  y.head<3>() = p_I - x_.head<3>();
  y[3] = wrap_angle(psi - x_[kKfPsi]);
  const Eigen::Vector4d r(params_.r_tag_position, params_.r_tag_position, params_.r_tag_position, params_.r_tag_yaw);
  Eigen::Matrix4d S = P_.topLeftCorner<4, 4>();
  S.diagonal() += r;
  const Eigen::LLT<Eigen::Matrix4d> llt(S);
  last_nis_ = y.dot(llt.solve(y));
  if (!(last_nis_ <= params_.tag_gate)) return Update::kRejectedGate;
  // K = P H^T S^-1 with H = [I4, 0]; S is symmetric, so K^T = S^-1 (P H^T)^T.
  const Eigen::Matrix<double, 8, 4> PHt = P_.leftCols<4>();
  const Eigen::Matrix<double, 8, 4> K = llt.solve(PHt.transpose()).transpose();
  x_ += K * y;
  x_[kKfPsi] = wrap_angle(x_[kKfPsi]);
  P_.noalias() -= K * PHt.transpose();
  symmetrize();
  return Update::kAccepted;
}

TagKalmanFilter::Update TagKalmanFilter::update_depth(double z) {
  if (!std::isfinite(z)) return Update::kRejectedNonFinite;
  const double S = P_(kKfZ, kKfZ) + params_.r_depth;
  const Vector8 PHt = P_.col(kKfZ);
  const Vector8 K = PHt / S;
  x_ += K * (z - x_[kKfZ]);
  x_[kKfPsi] = wrap_angle(x_[kKfPsi]);
  P_.noalias() -= K * PHt.transpose();
  symmetrize();
  return Update::kAccepted;
}

void TagKalmanFilter::symmetrize() {
  // Averaging with the transpose removes the rounding asymmetry of the update.
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j) P_(i, j) = P_(j, i) = 0.5 * (P_(i, j) + P_(j, i));
}

void TagKalmanFilter::assign_planar(const Eigen::Vector2d& p_xy, const Eigen::Vector2d& v_xy) {
  if (!p_xy.allFinite() || !v_xy.allFinite()) return;
  x_.segment<2>(kKfX) = p_xy;
  x_.segment<2>(kKfXDot) = v_xy;
}

void TagKalmanFilter::assign_yaw(double psi, double psi_rate) {
  if (!std::isfinite(psi) || !std::isfinite(psi_rate)) return;
  x_[kKfPsi] = wrap_angle(psi);
  x_[kKfPsiDot] = psi_rate;
}

}  // namespace glidetrack
