// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/model/glider_model.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

#include "glidetrack/model/kinematics.h"

namespace glidetrack {

namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0.0, -a[2], a[1], a[2], 0.0, -a[0], -a[1], a[0], 0.0;
  return S;
}

// The inertia of a point mass m at r about O: m (|r|^2 I - r r^T).
Eigen::Matrix3d point_inertia(double m, const Eigen::Vector3d& r) {
  return m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
}

// Rotation about body x by gamma (the rolling mass).
Eigen::Matrix3d roll_x(double gamma) {
  const double c = std::cos(gamma), s = std::sin(gamma);
  Eigen::Matrix3d R;
  R << 1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c;
  return R;
}

}  // namespace

GliderModel::GliderModel(const VehicleParams& params) : params_(params) {
  validate(params_);
  if (params_.mass_model == MassModel::kRigidBody) {
    rigid_ = true;
    const RigidBodyParams& r = params_.rigid;
    added_mass_ = r.added_mass.matrix();
    hull_inertia_O_ = Eigen::Matrix3d(r.hull_inertia.asDiagonal()) + point_inertia(r.hull_mass, r.hull_com);
    // The mass matrix must be positive definite wherever the actuators can be.
    for (double rp1 : {params_.actuators.rp1.min, params_.actuators.rp1.max}) {
      Input u;
      u.rp1 = rp1;
      u.m0 = params_.actuators.m0.min;
      if (Eigen::LLT<Matrix6>(mass_matrix(u)).info() != Eigen::Success)
        throw std::invalid_argument("the generalised mass matrix (rigid body plus added mass) must be positive definite");
    }
    M_ = mass_matrix(Input{}).diagonal().head<3>();
    J_ = mass_matrix(Input{}).diagonal().tail<3>();
  } else {
    M_ << params_.m1, params_.m2, params_.m3;
    J_ << params_.J1, params_.J2, params_.J3;
  }
  Minv_ = M_.cwiseInverse();
  Jinv_ = J_.cwiseInverse();
}

Matrix6 GliderModel::mass_matrix(const Input& u) const {
  Matrix6 M = Matrix6::Zero();
  if (!rigid_) {
    M.diagonal() << M_, J_;
    return M;
  }
  const RigidBodyParams& r = params_.rigid;
  const Eigen::Matrix3d Rx = roll_x(u.gamma);
  const Eigen::Vector3d r_p = Rx * r.movable_rest + Eigen::Vector3d(u.rp1, 0.0, 0.0);
  const double m_b = u.m0 - params_.dry_net_buoyancy();
  const double m = r.hull_mass + r.movable_mass + m_b;
  const Eigen::Vector3d s = r.hull_mass * r.hull_com + r.movable_mass * r_p + m_b * r.ballast_position;
  const Eigen::Matrix3d I_O = hull_inertia_O_ + Rx * r.movable_inertia.asDiagonal() * Rx.transpose() +
                              point_inertia(r.movable_mass, r_p) + point_inertia(m_b, r.ballast_position);
  M.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  M.topRightCorner<3, 3>() = -skew(s);
  M.bottomLeftCorner<3, 3>() = skew(s);
  M.bottomRightCorner<3, 3>() = I_O;
  return M + added_mass_;
}

Eigen::Vector3d GliderModel::mass_moment(const Input& u) const {
  const RigidBodyParams& r = params_.rigid;
  const Eigen::Vector3d r_p = roll_x(u.gamma) * r.movable_rest + Eigen::Vector3d(u.rp1, 0.0, 0.0);
  const double m_b = u.m0 - params_.dry_net_buoyancy();
  return r.hull_mass * r.hull_com + r.movable_mass * r_p + m_b * r.ballast_position -
         params_.rho * r.volume * r.centre_of_buoyancy;
}

Vector6 GliderModel::momentum_terms(const Matrix6& M6, const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  Vector6 nu;
  nu << v, w;
  const Vector6 ph = M6 * nu;
  const Eigen::Vector3d p = ph.head<3>(), h = ph.tail<3>();
  Vector6 out;
  out << p.cross(w), h.cross(w) + p.cross(v);
  return out;
}

Vector6 GliderModel::rigid_accelerations(const Eigen::Vector3d& k_B, const Eigen::Vector3d& v, const Eigen::Vector3d& w,
                                         const Input& u) const {
  const Matrix6 M6 = mass_matrix(u);
  const FlowFrame flow = flow_frame(v);
  const HydroLoads h = hydro_loads(params_.hydro, params_.rho, params_.S, flow.angles, u.delta, w);
  const RigidBodyParams& r = params_.rigid;
  Vector6 rhs = momentum_terms(M6, v, w);
  rhs.head<3>() += u.m0 * params_.g * k_B + flow.R_bv * Eigen::Vector3d(-h.D, h.Fs, -h.L);
  rhs.tail<3>() += params_.g * mass_moment(u).cross(k_B) + flow.R_bv * Eigen::Vector3d(h.M1, h.M2, h.M3) -
                   r.damping_linear.cwiseProduct(w) - r.damping_quadratic.cwiseProduct(w.cwiseAbs().cwiseProduct(w));
  return Eigen::LDLT<Matrix6>(M6).solve(rhs);
}

HydroLoads GliderModel::loads(const Vector12& x, double delta) const {
  const Eigen::Vector3d v = x.segment<3>(6);
  return hydro_loads(params_.hydro, params_.rho, params_.S, flow_angles(v), delta, x.segment<3>(9));
}

Eigen::Matrix<double, 6, 1> GliderModel::body_accelerations(const Eigen::Vector3d& k_B, const Eigen::Vector3d& v,
                                                            const Eigen::Vector3d& w, const Input& u) const {
  if (rigid_) return rigid_accelerations(k_B, v, w, u);
  const FlowFrame flow = flow_frame(v);
  const HydroLoads h = hydro_loads(params_.hydro, params_.rho, params_.S, flow.angles, u.delta, w);
  const Eigen::Vector3d F_ext = flow.R_bv * Eigen::Vector3d(-h.D, h.Fs, -h.L);
  const Eigen::Vector3d T_ext = flow.R_bv * Eigen::Vector3d(h.M1, h.M2, h.M3);
  const Eigen::Vector3d Mv = M_.cwiseProduct(v);
  const Eigen::Vector3d Jw = J_.cwiseProduct(w);
  const Eigen::Vector3d r_w(0.0, 0.0, params_.r_w3);
  const Eigen::Vector3d r_p(u.rp1, 0.0, 0.0);
  Eigen::Matrix<double, 6, 1> a;
  a.head<3>() = Minv_.cwiseProduct(Mv.cross(w) + u.m0 * params_.g * k_B + F_ext);
  // J is taken constant (J_dot = 0): the movable mass changes J2 by at most m_bar*rp1^2, 1.2 %
  // of J2, and the J_dot*w term is below 0.1 % of its gravity moment (docs/notation.md).
  a.tail<3>() = Jinv_.cwiseProduct(Jw.cross(w) + Mv.cross(v) + T_ext + params_.m_w * params_.g * r_w.cross(k_B) +
                                   params_.m_bar * params_.g * r_p.cross(k_B));
  return a;
}

void GliderModel::derivative(const Vector12& x, const Input& u, Vector12& dxdt) const {
  const double phi = x[kPhi], theta = x[kTheta], psi = x[kPsi];
  const Eigen::Vector3d v = x.segment<3>(6);
  const Eigen::Vector3d w = x.segment<3>(9);
  const Eigen::Matrix3d R = rotation_ib(phi, theta, psi);
  // Gravity direction k = [0, 0, 1] expressed in the body frame: R^T k.
  const Eigen::Vector3d k_B = R.row(2).transpose();
  dxdt.segment<3>(0) = R * v;
  dxdt.segment<3>(3) = euler_rate_matrix(phi, theta) * w;
  dxdt.segment<6>(6) = body_accelerations(k_B, v, w, u);
}

void GliderModel::derivative(const Vector13& xq, const Input& u, Vector13& dxdt) const {
  const Eigen::Vector4d q = xq.segment<4>(kPlantQ);
  const Eigen::Vector3d v = xq.segment<3>(kPlantV);
  const Eigen::Vector3d w = xq.segment<3>(kPlantW);
  const Eigen::Matrix3d R = rotation_from_quaternion(q);
  const Eigen::Vector3d k_B = R.row(2).transpose();
  dxdt.segment<3>(kPlantP) = R * v;
  dxdt.segment<4>(kPlantQ) = quaternion_rate(q, w);
  dxdt.segment<6>(kPlantV) = body_accelerations(k_B, v, w, u);
}

void GliderModel::derivative(const Vector13& xq, const Input& u, const Eigen::Vector3d& current_I,
                             Vector13& dxdt) const {
  derivative(xq, u, dxdt);
  dxdt.segment<3>(kPlantP) += current_I;
}

void GliderModel::derivative(const Vector12& x, const Input& u, const Eigen::Vector3d& current_I,
                             Vector12& dxdt) const {
  derivative(x, u, dxdt);
  dxdt.segment<3>(0) += current_I;
}

Vector12 GliderModel::derivative(const State& s, const Input& u) const {
  Vector12 d;
  derivative(s.x, u, d);
  return d;
}

InputAffineAccel GliderModel::rigid_input_affine(const Vector12& x, const Input& at) const {
  const Eigen::Vector3d v = x.segment<3>(6);
  const Eigen::Vector3d w = x.segment<3>(9);
  const Eigen::Vector3d k_B = rotation_ib(x[kPhi], x[kTheta], x[kPsi]).row(2).transpose();
  const Matrix6 M6 = mass_matrix(at);
  const Eigen::LDLT<Matrix6> ldlt(M6);
  const FlowFrame flow = flow_frame(v);
  const double q = 0.5 * params_.rho * flow.angles.V * flow.angles.V * params_.S;
  const HydroLoads h0 = hydro_loads(params_.hydro, params_.rho, params_.S, flow.angles, 0.0, w);
  const HydroCoefficients& c = params_.hydro;
  const RigidBodyParams& r = params_.rigid;
  // The weight's moment without the inputs' linear parts: ballast m0 = 0, shift rp1 = 0, roll at `at`.
  Input rest = at;
  rest.m0 = 0.0;
  rest.rp1 = 0.0;
  Vector6 drift = momentum_terms(M6, v, w);
  drift.head<3>() += flow.R_bv * Eigen::Vector3d(-h0.D, h0.Fs, -h0.L);
  drift.tail<3>() += params_.g * mass_moment(rest).cross(k_B) + flow.R_bv * Eigen::Vector3d(h0.M1, h0.M2, h0.M3) -
                     r.damping_linear.cwiseProduct(w) - r.damping_quadratic.cwiseProduct(w.cwiseAbs().cwiseProduct(w));
  Eigen::Matrix<double, 6, 4> B = Eigen::Matrix<double, 6, 4>::Zero();
  B.block<3, 1>(0, 0) = params_.g * k_B;
  B.block<3, 1>(3, 0) = params_.g * r.ballast_position.cross(k_B);
  B.block<3, 1>(3, 1) = r.movable_mass * params_.g * Eigen::Vector3d::UnitX().cross(k_B);
  B.block<3, 1>(0, 2) = flow.R_bv.col(1) * (q * c.C_Fs_delta);
  B.block<3, 1>(3, 2) = flow.R_bv.col(2) * (q * c.C_MY_delta);
  B.block<3, 1>(0, 3) = flow.R_bv.col(0) * (-q * c.C_D_delta);
  InputAffineAccel a;
  a.drift = ldlt.solve(drift);
  a.B = ldlt.solve(B);
  return a;
}

InputAffineAccel GliderModel::input_affine(const Vector12& x, const Input& at) const {
  if (rigid_) return rigid_input_affine(x, at);
  // Eq. (5): the accelerations are affine in m0, rp1 and delta, plus delta^2 through drag.
  const double phi = x[kPhi], theta = x[kTheta], psi = x[kPsi];
  const Eigen::Vector3d v = x.segment<3>(6);
  const Eigen::Vector3d w = x.segment<3>(9);
  const Eigen::Matrix3d R = rotation_ib(phi, theta, psi);
  const Eigen::Vector3d k_B = R.row(2).transpose();
  const FlowFrame flow = flow_frame(v);
  const double q = 0.5 * params_.rho * flow.angles.V * flow.angles.V * params_.S;
  const Eigen::Matrix3d& Rbv = flow.R_bv;
  const HydroLoads h0 = hydro_loads(params_.hydro, params_.rho, params_.S, flow.angles, 0.0, w);
  const HydroCoefficients& c = params_.hydro;

  const Eigen::Vector3d Mv = M_.cwiseProduct(v);
  const Eigen::Vector3d Jw = J_.cwiseProduct(w);
  const Eigen::Vector3d r_w(0.0, 0.0, params_.r_w3);

  InputAffineAccel a;
  a.drift.head<3>() = Minv_.cwiseProduct(Mv.cross(w) + Rbv * Eigen::Vector3d(-h0.D, h0.Fs, -h0.L));
  a.drift.tail<3>() = Jinv_.cwiseProduct(Jw.cross(w) + Mv.cross(v) + Rbv * Eigen::Vector3d(h0.M1, h0.M2, h0.M3) +
                                         params_.m_w * params_.g * r_w.cross(k_B));
  a.B.setZero();
  a.B.block<3, 1>(0, 0) = Minv_.cwiseProduct(params_.g * k_B);
  a.B.block<3, 1>(3, 1) = Jinv_.cwiseProduct(params_.m_bar * params_.g * Eigen::Vector3d::UnitX().cross(k_B));
  a.B.block<3, 1>(0, 2) = Minv_.cwiseProduct(Rbv.col(1) * (q * c.C_Fs_delta));
  a.B.block<3, 1>(3, 2) = Jinv_.cwiseProduct(Rbv.col(2) * (q * c.C_MY_delta));
  a.B.block<3, 1>(0, 3) = Minv_.cwiseProduct(Rbv.col(0) * (-q * c.C_D_delta));
  return a;
}

}  // namespace glidetrack
