// SPDX-License-Identifier: BSD-3-Clause
// Vehicle parameters: the gliding robotic fish of the paper (Sec. 2.1, Table 1) or any glider
// described as a rigid body with its movable mass, ballast and added-mass matrix (docs/vehicles.md).
// All values in SI units; angles in rad. Moment coefficients carry a length (m or
// m/rad), so every hydrodynamic moment is 0.5*rho*V^2*S*C; a file may give them in the
// dimensional form K*V^2 of Leonard & Graver instead, read as C = 2 K / (rho S).
#pragma once

#include <Eigen/Core>
#include <string>

#include "glidetrack/model/actuator_limits.h"

namespace glidetrack {

/// Hydrodynamic coefficients of Eq. (4) / Eq. (20).
struct HydroCoefficients {
  double C_D0 = 0.0;       ///< drag at zero incidence [-]
  double C_D_alpha = 0.0;  ///< drag growth with alpha^2 [rad^-2]
  double C_D_delta = 0.0;  ///< drag growth with delta^2 [rad^-2]
  double C_Fs_beta = 0.0;  ///< side force per sideslip [rad^-1]
  double C_Fs_delta = 0.0; ///< side force per tail angle [rad^-1]
  double C_L0 = 0.0;       ///< lift at zero incidence [-]
  double C_L_alpha = 0.0;  ///< lift slope [rad^-1]
  double C_MR_beta = 0.0;  ///< roll moment per sideslip [m/rad]
  double C_M0 = 0.0;       ///< pitch moment at zero incidence [m]
  double C_MP_alpha = 0.0; ///< pitch moment per alpha [m/rad]
  double C_MY_beta = 0.0;  ///< yaw moment per sideslip [m/rad]
  double C_MY_delta = 0.0; ///< yaw moment per tail angle [m/rad]
  double K_q1 = 0.0;       ///< roll damping [m s/rad]
  double K_q2 = 0.0;       ///< pitch damping [m s/rad]
  double K_q3 = 0.0;       ///< yaw damping [m s/rad]
};

/// Linear actuator maps of Sec. 5.1: value = (mu - centre) * scale, mu in [0, 1].
struct ActuatorMap {
  double m0_c = 0.0;   ///< normalised pump position giving m0 = 0 [-]
  double m0_s = 0.0;   ///< net-buoyancy scale [kg]
  double rp1_c = 0.0;  ///< normalised slider position giving rp1 = 0 [-]
  double rp1_s = 0.0;  ///< movable-mass scale [m]
};

/// How a vehicle's masses are described.
enum class MassModel {
  /// The paper's Eq. (2): M = diag(m1, m2, m3) and J = diag(J1, J2, J3) with the added mass in
  /// them, the movable mass m_bar at (rp1, 0, 0), m_w at (0, 0, r_w3) and the net buoyancy m0 at O.
  kLumped,
  /// A rigid hull with its centre of mass and inertia, a movable mass that shifts along body x
  /// and may roll about it, ballast, buoyancy at the centre of buoyancy, and the full added-mass
  /// matrix (Leonard & Graver 2001; the vehicles of OpenMAUVe).
  kRigidBody,
};

/// The added-mass matrix M_A of a body symmetric about its x-z plane, with the positive
/// convention (M_A = diag(X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot) plus the couplings).
struct AddedMass {
  double X_udot = 0.0, Y_vdot = 0.0, Z_wdot = 0.0;  ///< [kg], >= 0
  double K_pdot = 0.0, M_qdot = 0.0, N_rdot = 0.0;  ///< [kg m^2], >= 0
  double Y_rdot = 0.0;  ///< sway-yaw coupling = N_vdot [kg m]
  double Z_qdot = 0.0;  ///< heave-pitch coupling = M_wdot [kg m]
  /// The 6x6 matrix, rows and columns (u, v, w, p, q, r).
  Eigen::Matrix<double, 6, 6> matrix() const;
};

/// The rigid-body description (MassModel::kRigidBody). Positions are of the body frame,
/// origin O (where the hydrodynamic loads act), x forward, y right, z down.
struct RigidBodyParams {
  double hull_mass = 0.0;                                         ///< m_h [kg], > 0
  Eigen::Vector3d hull_com = Eigen::Vector3d::Zero();             ///< r_g [m]
  Eigen::Vector3d hull_inertia = Eigen::Vector3d::Zero();         ///< principal moments about r_g [kg m^2], > 0
  double volume = 0.0;                                            ///< displaced volume [m^3], > 0
  Eigen::Vector3d centre_of_buoyancy = Eigen::Vector3d::Zero();   ///< r_b [m]
  double movable_mass = 0.0;                                      ///< m_p [kg], > 0
  Eigen::Vector3d movable_rest = Eigen::Vector3d::Zero();         ///< r_mov at rp1 = 0 and gamma = 0 [m]
  Eigen::Vector3d movable_inertia = Eigen::Vector3d::Zero();      ///< about its own centre at gamma = 0 [kg m^2], >= 0
  Eigen::Vector3d ballast_position = Eigen::Vector3d::Zero();     ///< where the ballast's mass sits [m]
  AddedMass added_mass;
  /// Rotational damping besides the V^2 terms of Eq. (4): the moment -(linear_i w_i +
  /// quadratic_i |w_i| w_i) about body axis i [N m s/rad, N m s^2/rad^2], each >= 0.
  Eigen::Vector3d damping_linear = Eigen::Vector3d::Zero();
  Eigen::Vector3d damping_quadratic = Eigen::Vector3d::Zero();
};

/// Rigid-body, added-mass and environment parameters (Table 1), and the vehicle's actuators.
struct VehicleParams {
  std::string name;       ///< free-text vehicle name
  double m1 = 0.0, m2 = 0.0, m3 = 0.0;  ///< diagonal of M incl. added mass [kg], > 0
  double J1 = 0.0, J2 = 0.0, J3 = 0.0;  ///< diagonal of J [kg m^2], > 0
  double m_bar = 0.0;     ///< movable point mass [kg], > 0
  double m_w = 0.0;       ///< non-uniform offset point mass [kg], >= 0
  double r_w3 = 0.0;      ///< body-z offset of m_w [m]
  double g = 9.82;        ///< gravitational acceleration [m/s^2], > 0
  double rho = 992.2;     ///< water density [kg/m^3], > 0
  double S = 0.0;         ///< reference area [m^2], > 0
  HydroCoefficients hydro;
  ActuatorMap actuator_map;
  MassModel mass_model = MassModel::kLumped;
  RigidBodyParams rigid;  ///< kRigidBody only
  /// The actuators the vehicle has, with their ranges, rate limits and lags: a studies' limits
  /// unless it sets its own.
  ActuatorLimits actuators = ActuatorLimits::paper();
  double length = 0.0;  ///< hull length [m], > 0 in a vehicle file; the scale of its figures and references
  std::string source;   ///< where the numbers come from (free text)

  /// Net buoyancy with no ballast beyond the reference: m_h + m_p - rho V [kg] (kRigidBody; 0 for kLumped).
  double dry_net_buoyancy() const;
};

/// The Table 1 parameters of the Miniglider, with the Sec. 4.1 actuators, for use in code and tests.
/// The same values are stored in config/vehicles/miniglider.yaml.
VehicleParams miniglider_params();

/// Throws std::invalid_argument naming the first field that is not finite or
/// not physical (non-positive mass, inertia, area, density or gravity).
void validate(const VehicleParams& p);

}  // namespace glidetrack
