// SPDX-License-Identifier: BSD-3-Clause
// The 6-DOF glider model of Eq. (2), with the input structure of Eq. (5).
//
// Both mass models of model/vehicle_params.h are Kirchhoff's equations of a rigid body in an
// ideal fluid, for the body-fixed momenta p, h of the generalised mass matrix M6 (rigid body plus
// added mass) about the origin O:
//   p_dot = p x w + F,    h_dot = h x w + p x v + T,    [p; h] = M6 [v; w]
// with F the net weight m0 g R^T k and the hydrodynamic force of Eq. (4), and T their moments
// about O. For the paper's lumped model (kLumped) M6 = diag(M, J) and these are Eq. (2) as the
// paper writes it. For a rigid body (kRigidBody) M6 holds the masses of the hull, the movable
// mass and the ballast where they are, and the added-mass matrix with its couplings; it moves
// with the inputs rp1, gamma and m0, and the actuators' own motion relative to the hull exerts
// no force on it (quasi-static actuators, as in the equilibria of Leonard & Graver 2001).
// The model is immutable: it holds parameters only, and every method is const,
// so one model can serve many threads.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "glidetrack/model/hydrodynamics.h"
#include "glidetrack/model/plant_state.h"
#include "glidetrack/model/state.h"
#include "glidetrack/model/vehicle_params.h"

namespace glidetrack {

/// Accelerations written as affine in the input features w = [m0, rp1, delta, delta^2]
/// (Eq. 5): [v_dot; w_dot] = drift + B * w. For a rigid body the split is taken with the mass
/// matrix and the roll of the movable mass of the inputs it is evaluated at, so it is exact there.
struct InputAffineAccel {
  Eigen::Matrix<double, 6, 1> drift = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 4> B = Eigen::Matrix<double, 6, 4>::Zero();
};

class GliderModel {
 public:
  /// Validates the parameters (throws std::invalid_argument on bad values).
  explicit GliderModel(const VehicleParams& params);

  const VehicleParams& params() const { return params_; }

  /// State derivative dX/dt of Eq. (2) for state x and input u, as the paper writes it: the
  /// Euler angles move with S_omega w_B, singular at theta = +-pi/2. The controllers' model.
  /// Allocates nothing.
  void derivative(const Vector12& x, const Input& u, Vector12& dxdt) const;
  Vector12 derivative(const State& s, const Input& u) const;

  /// derivative() in a uniform water current c_I [m/s, inertial NED]. v_B is then the
  /// velocity relative to the water (all hydrodynamic and added-mass terms use it) and
  /// the position moves with R v_B + c_I. A slowly varying current is treated as uniform
  /// and steady at each instant: the fluid-acceleration (Froude-Krylov) force is neglected.
  void derivative(const Vector12& x, const Input& u, const Eigen::Vector3d& current_I, Vector12& dxdt) const;

  /// The plant's derivative: Eq. (2) with the attitude as a unit quaternion (plant_state.h),
  /// p_dot = R(q) v_B and q_dot = 1/2 q (x) (0, w_B), with the same body accelerations as the
  /// Euler-angle form. Regular at every attitude and free of trigonometry but for alpha and
  /// beta. q need not be exactly unit: R is that of q / |q|. Allocates nothing.
  void derivative(const Vector13& xq, const Input& u, Vector13& dxdt) const;
  /// The same in a uniform water current c_I [m/s, inertial NED], as for the Euler-angle form.
  void derivative(const Vector13& xq, const Input& u, const Eigen::Vector3d& current_I, Vector13& dxdt) const;

  /// The body-frame accelerations [v_dot; w_dot] split as in Eq. (5). Exact:
  /// drift + B*[m0, rp1, delta, delta^2] equals the accelerations of derivative() for the
  /// lumped model; for a rigid body it does at the inputs `at` (the mass matrix and gamma are
  /// taken there), and to first order in the inputs' change elsewhere.
  InputAffineAccel input_affine(const Vector12& x, const Input& at = {}) const;
  /// The generalised mass matrix M6 at inputs u [kg, kg m, kg m^2], rows and columns (v, w).
  Eigen::Matrix<double, 6, 6> mass_matrix(const Input& u) const;

  /// Hydrodynamic loads acting at state x with tail angle delta.
  HydroLoads loads(const Vector12& x, double delta) const;

 private:
  // [v_dot; w_dot] of Eq. (2) for the gravity direction k_B = R^T e_z in the body frame.
  Eigen::Matrix<double, 6, 1> body_accelerations(const Eigen::Vector3d& k_B, const Eigen::Vector3d& v,
                                                 const Eigen::Vector3d& w, const Input& u) const;
  // The same for a rigid body.
  Eigen::Matrix<double, 6, 1> rigid_accelerations(const Eigen::Vector3d& k_B, const Eigen::Vector3d& v,
                                                  const Eigen::Vector3d& w, const Input& u) const;
  InputAffineAccel rigid_input_affine(const Vector12& x, const Input& at) const;
  // Kirchhoff's right-hand side [p x w; h x w + p x v] of the momenta of M6 at velocity nu.
  static Eigen::Matrix<double, 6, 1> momentum_terms(const Eigen::Matrix<double, 6, 6>& M6,
                                                    const Eigen::Vector3d& v, const Eigen::Vector3d& w);
  // First moment of the masses about O, sum m_i r_i minus rho V r_b, at inputs u [kg m].
  Eigen::Vector3d mass_moment(const Input& u) const;

  VehicleParams params_;
  Eigen::Vector3d M_;     // diag(M)
  Eigen::Vector3d Minv_;  // diag(M)^-1
  Eigen::Vector3d J_;     // diag(J)
  Eigen::Vector3d Jinv_;  // diag(J)^-1
  bool rigid_ = false;
  Eigen::Matrix<double, 6, 6> added_mass_ = Eigen::Matrix<double, 6, 6>::Zero();  // M_A (kRigidBody)
  Eigen::Matrix3d hull_inertia_O_ = Eigen::Matrix3d::Zero();  // the hull's inertia about O (kRigidBody)
};

}  // namespace glidetrack
