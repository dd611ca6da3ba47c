// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/model/vehicle_params.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace glidetrack {

VehicleParams miniglider_params() {
  VehicleParams p;
  p.name = "Miniglider";
  p.m1 = 15.011;
  p.m2 = 6.077;
  p.m3 = 8.291;
  p.J1 = 0.801;
  p.J2 = 0.076;
  p.J3 = 1.60;
  p.m_bar = 0.287;
  p.m_w = 0.819;
  p.r_w3 = 0.011;
  p.g = 9.82;
  p.rho = 992.2;
  p.S = 0.013;
  HydroCoefficients& c = p.hydro;
  c.C_D0 = 1.985;
  c.C_D_alpha = 39.50;
  c.C_D_delta = 4.694;
  c.C_Fs_beta = -4.650;
  c.C_Fs_delta = -3.529;
  c.C_L0 = 0.588;
  c.C_L_alpha = 24.66;
  c.C_MR_beta = 0.631;
  c.C_M0 = 0.321;
  c.C_MP_alpha = 0.279;
  c.C_MY_beta = 14.0;
  c.C_MY_delta = -0.210;
  c.K_q1 = -11.97;
  c.K_q2 = -14.96;
  c.K_q3 = -12.1;
  p.actuator_map = {0.446, -0.051, 0.445, -0.1};
  return p;
}

namespace {
void require_finite(double v, const char* name) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string(name) + " must be finite");
}
void require_positive(double v, const char* name) {
  require_finite(v, name);
  if (!(v > 0.0)) throw std::invalid_argument(std::string(name) + " must be > 0, got " + std::to_string(v));
}
}  // namespace

Eigen::Matrix<double, 6, 6> AddedMass::matrix() const {
  Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
  M.diagonal() << X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot;
  M(1, 5) = M(5, 1) = Y_rdot;
  M(2, 4) = M(4, 2) = Z_qdot;
  return M;
}

double VehicleParams::dry_net_buoyancy() const {
  if (mass_model != MassModel::kRigidBody) return 0.0;
  return rigid.hull_mass + rigid.movable_mass - rho * rigid.volume;
}

namespace {

void require_finite3(const Eigen::Vector3d& v, const char* name) {
  if (!v.allFinite()) throw std::invalid_argument(std::string(name) + " must be finite");
}
void require_non_negative3(const Eigen::Vector3d& v, const char* name) {
  require_finite3(v, name);
  if (!(v.array() >= 0.0).all()) throw std::invalid_argument(std::string(name) + " must be >= 0");
}

void validate_rigid(const VehicleParams& p) {
  const RigidBodyParams& r = p.rigid;
  require_positive(r.hull_mass, "hull_mass");
  require_finite3(r.hull_com, "hull_com");
  require_finite3(r.hull_inertia, "hull_inertia");
  if (!(r.hull_inertia.array() > 0.0).all()) throw std::invalid_argument("hull_inertia must be > 0");
  require_positive(r.volume, "volume");
  require_finite3(r.centre_of_buoyancy, "centre_of_buoyancy");
  require_positive(r.movable_mass, "movable_mass");
  require_finite3(r.movable_rest, "movable_rest");
  require_non_negative3(r.movable_inertia, "movable_inertia");
  require_finite3(r.ballast_position, "ballast_position");
  const AddedMass& a = r.added_mass;
  for (double v : {a.X_udot, a.Y_vdot, a.Z_wdot, a.K_pdot, a.M_qdot, a.N_rdot})
    if (!(std::isfinite(v) && v >= 0.0)) throw std::invalid_argument("added_mass: the diagonal must be >= 0");
  require_finite(a.Y_rdot, "Y_rdot");
  require_finite(a.Z_qdot, "Z_qdot");
  require_non_negative3(r.damping_linear, "damping_linear");
  require_non_negative3(r.damping_quadratic, "damping_quadratic");
}

}  // namespace

void validate(const VehicleParams& p) {
  validate(p.actuators);
  if (!(std::isfinite(p.length) && p.length >= 0.0)) throw std::invalid_argument("length must be >= 0");
  require_positive(p.g, "g");
  require_positive(p.rho, "rho");
  require_positive(p.S, "S");
  if (p.mass_model == MassModel::kRigidBody) {
    validate_rigid(p);
  } else {
    require_positive(p.m1, "m1");
    require_positive(p.m2, "m2");
    require_positive(p.m3, "m3");
    require_positive(p.J1, "J1");
    require_positive(p.J2, "J2");
    require_positive(p.J3, "J3");
    require_positive(p.m_bar, "m_bar");
    require_finite(p.m_w, "m_w");
    if (p.m_w < 0.0) throw std::invalid_argument("m_w must be >= 0");
    require_finite(p.r_w3, "r_w3");
  }
  const HydroCoefficients& c = p.hydro;
  for (double v : {c.C_D0, c.C_D_alpha, c.C_D_delta, c.C_Fs_beta, c.C_Fs_delta, c.C_L0, c.C_L_alpha,
                   c.C_MR_beta, c.C_M0, c.C_MP_alpha, c.C_MY_beta, c.C_MY_delta, c.K_q1, c.K_q2, c.K_q3}) {
    require_finite(v, "hydrodynamic coefficient");
  }
  if (p.mass_model == MassModel::kRigidBody) return;  // the Sec. 5.1 maps are the Miniglider's robot's
  require_finite(p.actuator_map.m0_c, "m0_c");
  require_finite(p.actuator_map.rp1_c, "rp1_c");
  if (!(std::isfinite(p.actuator_map.m0_s) && p.actuator_map.m0_s != 0.0))
    throw std::invalid_argument("m0_s must be finite and non-zero");
  if (!(std::isfinite(p.actuator_map.rp1_s) && p.actuator_map.rp1_s != 0.0))
    throw std::invalid_argument("rp1_s must be finite and non-zero");
}

}  // namespace glidetrack
