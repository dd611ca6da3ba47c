// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/estimation/model_ekf.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

#include "glidetrack/integration/rk4.h"
#include "glidetrack/model/hydrodynamics.h"
#include "glidetrack/model/kinematics.h"

namespace glidetrack {

std::string check(const ModelEkfParams& p) { return check_params(p); }

namespace {
const ModelEkfParams& checked(const ModelEkfParams& p) {
  if (std::string m = check(p); !m.empty()) throw std::invalid_argument("model EKF: " + m);
  return p;
}
}  // namespace

ModelEkf::ModelEkf(const GliderModel& model, const ModelEkfParams& params)
    : model_(model), params_(checked(params)) {
  const VehicleParams& v = model_.params();
  nominal_ << std::abs(v.hydro.C_D0), std::abs(v.hydro.C_L_alpha), std::abs(v.hydro.C_M0), std::abs(v.m_w * v.r_w3);
  nominal_ = nominal_.cwiseMax(1e-6);
  reset(Vector12::Zero());
}

void ModelEkf::reset(const Vector12& x) {
  x_.setZero();
  x_.head<12>() = x;
  x_[kPsi] = wrap_angle(x_[kPsi]);
  EkfVector sd;
  const ModelEkfParams& p = params_;
  sd << Eigen::Vector3d::Constant(p.initial_position_sigma), Eigen::Vector3d::Constant(p.initial_attitude_sigma),
      Eigen::Vector3d::Constant(p.initial_velocity_sigma), Eigen::Vector3d::Constant(p.initial_rate_sigma),
      p.initial_current_sigma, p.initial_current_sigma, p.initial_yaw_bias_sigma,
      p.initial_parameter_share * nominal_;
  P_ = sd.cwiseAbs2().asDiagonal();
}

VehicleParams ModelEkf::corrected_params() const {
  VehicleParams v = model_.params();
  v.hydro.C_D0 += x_[kEkfDragOffset];
  v.hydro.C_L_alpha += x_[kEkfLiftSlopeOffset];
  v.hydro.C_M0 += x_[kEkfPitchMomentOffset];
  if (v.r_w3 != 0.0) v.m_w += x_[kEkfGravityMomentOffset] / v.r_w3;
  return v;
}

namespace {

// d(v_dot, w_dot)/d(offsets) at state s: the loads of dC_D0, dC_L^alpha (times alpha), dC_M0 and
// d(m_w r_w3) per unit offset, divided by the mass and inertia diagonals (Eq. 4, Eq. 2).
Eigen::Matrix<double, 6, 4> offset_sensitivity(const VehicleParams& v, const EkfVector& s) {
  const FlowAngles flow = flow_angles(s.segment<3>(kV1));
  const double q = 0.5 * v.rho * flow.V * flow.V * v.S;
  const Eigen::Matrix3d Rbv = rotation_bv(flow.alpha, flow.beta);
  const double sth = std::sin(s[kTheta]), cth = std::cos(s[kTheta]);
  const Eigen::Vector3d k_B(-sth, cth * std::sin(s[kPhi]), cth * std::cos(s[kPhi]));
  const Eigen::Vector3d Minv(1.0 / v.m1, 1.0 / v.m2, 1.0 / v.m3), Jinv(1.0 / v.J1, 1.0 / v.J2, 1.0 / v.J3);
  Eigen::Matrix<double, 6, 4> D = Eigen::Matrix<double, 6, 4>::Zero();
  D.block<3, 1>(0, 0) = -q * Minv.cwiseProduct(Rbv.col(0));
  D.block<3, 1>(0, 1) = -q * flow.alpha * Minv.cwiseProduct(Rbv.col(2));
  D.block<3, 1>(3, 2) = q * Jinv.cwiseProduct(Rbv.col(1));
  D.block<3, 1>(3, 3) = v.g * Jinv.cwiseProduct(Eigen::Vector3d(-k_B[1], k_B[0], 0.0));
  return D;
}

}  // namespace

void ModelEkf::process_model(const EkfVector& s, const Input& u, EkfVector& ds) const {
  Vector12 dx;
  const Eigen::Vector3d c(s[kEkfCurrentX], s[kEkfCurrentY], 0.0);
  model_.derivative(s.head<12>(), u, c, dx);
  ds.head<12>() = dx;
  ds.segment<6>(kV1) += offset_sensitivity(model_.params(), s) * s.tail<4>();
  ds.tail<kEkfStates - 12>().setZero();
}

void ModelEkf::predict(const Input& u, double dt) {
  if (!(std::isfinite(dt) && dt > 0.0)) return;
  // Jacobian of the 12 rates of Eq. (2) with respect to the whole state at the start of the
  // step (the extra states are random walks: zero rows). Attitude, velocity and rate columns by
  // forward differences; position enters nothing; the current enters the position rate and the
  // model offsets the accelerations linearly.
  Eigen::Matrix<double, 12, kEkfStates> A = Eigen::Matrix<double, 12, kEkfStates>::Zero();
  EkfVector f0, f1;
  process_model(x_, u, f0);
  for (int j = kPhi; j <= kW3; ++j) {
    const double h = j >= kV1 && j <= kV3 ? 1e-7 : 1e-6;
    EkfVector s = x_;
    s[j] += h;
    process_model(s, u, f1);
    A.col(j) = (f1.head<12>() - f0.head<12>()) / h;
  }
  A(kX, kEkfCurrentX) = 1.0;
  A(kY, kEkfCurrentY) = 1.0;
  A.block<6, 4>(kV1, kEkfDragOffset) = offset_sensitivity(model_.params(), x_);

  // Mean: RK4 substeps with the inputs held.
  const int n = params_.substeps;
  const double h = dt / n;
  for (int i = 0; i < n; ++i)
    rk4_step([&](const EkfVector& s, EkfVector& ds, double) { process_model(s, u, ds); }, x_, 0.0, h);
  x_[kPsi] = wrap_angle(x_[kPsi]);
  const double speed = x_.segment<3>(kV1).norm();
  if (speed > params_.max_speed) x_.segment<3>(kV1) *= params_.max_speed / speed;

  // Covariance: Phi = I + A dt + (A dt)^2 / 2, whose last rows are those of I, so only its first
  // 12 rows are formed and P <- Phi P Phi^T is done blockwise.
  const Eigen::Matrix<double, 12, kEkfStates> Adt = A * dt;
  Eigen::Matrix<double, 12, kEkfStates> Phi = Adt;
  Phi.noalias() += 0.5 * Adt.leftCols<12>() * Adt;
  Phi.leftCols<12>().diagonal().array() += 1.0;
  Eigen::Matrix<double, 12, kEkfStates> B;
  B.noalias() = Phi * P_;
  Eigen::Matrix<double, 12, 12> Ptt;
  Ptt.noalias() = B * Phi.transpose();
  P_.topLeftCorner<12, 12>() = Ptt;
  P_.topRightCorner<12, kEkfStates - 12>() = B.rightCols<kEkfStates - 12>();
  P_.bottomLeftCorner<kEkfStates - 12, 12>() = B.rightCols<kEkfStates - 12>().transpose();
  const ModelEkfParams& p = params_;
  EkfVector q;
  q << Eigen::Vector3d::Constant(p.q_position), Eigen::Vector3d::Constant(p.q_attitude),
      Eigen::Vector3d::Constant(p.q_velocity), Eigen::Vector3d::Constant(p.q_rate), p.q_current, p.q_current,
      p.q_yaw_bias, (p.q_parameter_share * nominal_).cwiseAbs2();
  P_.diagonal() += q * dt;
}

void ModelEkf::scalar_update(int i, double innovation, double variance) {
  const double S = P_(i, i) + variance;
  if (!(S > 0.0)) return;
  const EkfVector PHt = P_.col(i);
  const EkfVector K = PHt / S;
  x_ += K * innovation;
  P_.noalias() -= K * PHt.transpose();
}

bool ModelEkf::update_imu(const Eigen::Vector3d& euler, const Eigen::Vector3d& w_B) {
  if (!euler.allFinite() || !w_B.allFinite()) return false;
  const ModelEkfParams& p = params_;
  const double r_rp = p.imu_roll_pitch_sigma * p.imu_roll_pitch_sigma;
  scalar_update(kPhi, euler[0] - x_[kPhi], r_rp);
  scalar_update(kTheta, euler[1] - x_[kTheta], r_rp);
  // psi_imu = psi + b_psi: h has ones at psi and b_psi.
  {
    const double r = p.imu_yaw_sigma * p.imu_yaw_sigma;
    const EkfVector PHt = P_.col(kPsi) + P_.col(kEkfYawBias);
    const double S = PHt[kPsi] + PHt[kEkfYawBias] + r;
    if (S > 0.0) {
      const EkfVector K = PHt / S;
      x_ += K * wrap_angle(euler[2] - x_[kPsi] - x_[kEkfYawBias]);
      P_.noalias() -= K * PHt.transpose();
    }
  }
  const double r_g = p.gyro_sigma * p.gyro_sigma;
  for (int a = 0; a < 3; ++a) scalar_update(kW1 + a, w_B[a] - x_[kW1 + a], r_g);
  x_[kPsi] = wrap_angle(x_[kPsi]);
  x_[kEkfYawBias] = wrap_angle(x_[kEkfYawBias]);
  P_ = 0.5 * (P_ + P_.transpose()).eval();
  return true;
}

bool ModelEkf::update_depth(double z) {
  if (!std::isfinite(z)) return false;
  scalar_update(kZ, z - x_[kZ], params_.depth_sigma * params_.depth_sigma);
  P_ = 0.5 * (P_ + P_.transpose()).eval();
  return true;
}

int ModelEkf::update_tags(const CameraFrame& frame, int& gated, int& nonfinite) {
  gated = nonfinite = 0;
  if (!frame.valid) return 0;
  const ModelEkfParams& p = params_;
  // Prior covariance of the measured block [x, y, z, psi].
  constexpr int idx[4] = {kX, kY, kZ, kPsi};
  Eigen::Matrix4d P4;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) P4(r, c) = P_(idx[r], idx[c]);
  Eigen::Vector3d sum_p = Eigen::Vector3d::Zero();
  double w_p = 0.0, sum_psi = 0.0, w_psi = 0.0;
  int accepted = 0;
  const int n = std::min(std::max(frame.count, 0), kMaxTagFixes);
  for (int k = 0; k < n; ++k) {
    const TagFix& f = frame.fixes[static_cast<std::size_t>(k)];
    if (!f.p_I.allFinite() || !std::isfinite(f.psi) || !std::isfinite(f.range)) {
      ++nonfinite;
      continue;
    }
    const double sp = p.tag_position_sigma0 + p.tag_position_sigma_per_m * std::max(f.range, 0.0);
    const double sy = p.tag_yaw_sigma0 + p.tag_yaw_sigma_per_m * std::max(f.range, 0.0);
    Eigen::Vector4d y;
    y << f.p_I - x_.head<3>(), wrap_angle(f.psi - x_[kPsi]);
    Eigen::Matrix4d S = P4;
    S.diagonal() += Eigen::Vector4d(sp * sp, sp * sp, sp * sp, sy * sy);
    const double nis = y.dot(S.ldlt().solve(y));
    if (!(nis <= p.tag_gate)) {
      ++gated;
      continue;
    }
    sum_p += y.head<3>() / (sp * sp);
    w_p += 1.0 / (sp * sp);
    sum_psi += y[3] / (sy * sy);
    w_psi += 1.0 / (sy * sy);
    ++accepted;
  }
  if (accepted == 0) return 0;
  // The accepted fixes as one measurement: their inverse-variance mean, relative to the prior.
  const Eigen::Vector3d mean_p = x_.head<3>() + sum_p / w_p;
  const double mean_psi = x_[kPsi] + sum_psi / w_psi;
  for (int a = 0; a < 3; ++a) scalar_update(kX + a, mean_p[a] - x_[kX + a], 1.0 / w_p);
  scalar_update(kPsi, wrap_angle(mean_psi - x_[kPsi]), 1.0 / w_psi);
  x_[kPsi] = wrap_angle(x_[kPsi]);
  P_ = 0.5 * (P_ + P_.transpose()).eval();
  return accepted;
}

}  // namespace glidetrack
