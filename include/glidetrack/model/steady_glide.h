// SPDX-License-Identifier: BSD-3-Clause
// Steady straight glide of the model (Sec. 2.1, with delta = 0, phi = 0, omega = 0, beta = 0):
// the equilibrium of Eq. (2) for fixed (m0, rp1), and its inverse.
//
// In the vertical plane the equilibrium has three unknowns (theta, v1, v3), or equivalently
// (V, alpha, theta), and three equations: v1_dot = v3_dot = 0 (force balance) and w2_dot = 0
// (pitch-moment balance). With glide angle gamma = theta - alpha, the force balance of Eq. (2)
// rotated into the velocity frame reads
//   D(alpha, V) = -m0 g sin(gamma),   L(alpha, V) = m0 g cos(gamma),
// so for a trial alpha: tan(gamma) = -D/L, V^2 = |m0| g / (0.5 rho S sqrt(C_D^2 + C_L^2)), and
// sign(C_L) = sign(m0) (a sinking glider, m0 > 0, needs positive lift and glides down,
// gamma < 0). The pitch balance of Eq. (2) at omega = 0,
//   M2 + (m3 - m1) v1 v3 - m_w g r_w3 sin(theta) - m_bar g rp1 cos(theta) = 0,
// then picks alpha. solve_steady_glide() scans |alpha| <= alpha_max for sign changes of the
// pitch balance, refines each bracket by bisection and polishes (theta, v1, v3) by Newton
// iteration on GliderModel::derivative() itself, so the reported residual is the model's own
// and sits at round-off.
//
// Choice among several equilibria: every equilibrium found in range is classified by the
// eigenvalues of the Jacobian of the attitude and velocity states [phi, theta, v1, v2, v3, w1,
// w2, w3] (yaw and position are neutral), and of its longitudinal block. The solver returns a
// stable one if there is any, else a longitudinally stable one, and among equally classified
// ones the one with the smallest |alpha|: the stable glide is the one
// an open-loop run settles into, and a small angle of attack is where the quadratic drag and
// linear lift of Eq. (4) were fitted. n_equilibria reports how many were found. For the Table 1
// parameters every (m0, rp1) on a 41 x 41 grid over the Sec. 4.1 ranges has at most one
// equilibrium in range, and it is stable (tests/model/test_steady_glide.cpp); several appear
// only for altered vehicles (a fold of the pitch balance gives a stable/unstable pair). Roots
// closer together than the scan spacing (2 alpha_max / (scan_points - 1)) can be missed.
#pragma once

#include <optional>
#include <string>

#include "glidetrack/model/actuator_limits.h"
#include "glidetrack/model/glider_model.h"

namespace glidetrack {

struct SteadyGlide {
  double V = 0.0;            ///< speed |v_B| [m/s]
  double theta = 0.0;        ///< pitch [rad]; < 0 nose down
  double alpha = 0.0;        ///< angle of attack atan2(v3, v1) [rad]
  double glide_angle = 0.0;  ///< theta - alpha [rad]; < 0 descending (z_dot = -V sin(glide_angle))
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero();  ///< body velocity [v1, 0, v3] [m/s]
  double m0 = 0.0;           ///< net buoyancy [kg]
  double rp1 = 0.0;          ///< movable-mass position [m]
  double residual = 0.0;     ///< max |v_dot| [m/s^2], |w_dot| [rad/s^2] of derivative() at the solution
  bool stable = false;       ///< all eigenvalues of the attitude/velocity Jacobian in the open left half plane
  double max_real_eigenvalue = 0.0;  ///< largest real part of those eigenvalues [1/s]
  /// The same for the longitudinal block [theta, v1, v3, w2] alone: the motion in the vertical
  /// plane, which a glider without lateral damping (ROGUE, SLOCUM-like) keeps when it starts there.
  bool stable_longitudinal = false;
  double max_real_eigenvalue_longitudinal = 0.0;  ///< [1/s]
  int n_equilibria = 1;      ///< equilibria found in |alpha| <= alpha_max (solve_steady_glide only)

  /// The equilibrium as a full state at position p_I [m, NED] and yaw psi [rad].
  Vector12 state(const Eigen::Vector3d& p_I = Eigen::Vector3d::Zero(), double psi = 0.0) const;
  /// The constant input that holds it (delta = 0).
  Input input() const { return {m0, rp1, 0.0}; }
  /// Velocity of the body origin in the inertial frame for yaw psi [m/s, NED].
  Eigen::Vector3d velocity_I(double psi = 0.0) const;
};

/// Result or a reason why no equilibrium exists.
struct SteadyGlideResult {
  std::optional<SteadyGlide> glide;
  std::string reason;  ///< empty when glide is set
  explicit operator bool() const { return glide.has_value(); }
};

/// Search ranges of the solver.
struct SteadyGlideBounds {
  double alpha_max = 0.6;  ///< |alpha| searched up to this [rad], in (0, pi/2)
  int scan_points = 600;   ///< grid points of the bracketing scan over [-alpha_max, alpha_max], >= 3
};

/// Equilibrium glide for given m0 [kg] and rp1 [m] with delta = 0. No glide exists for m0 = 0
/// (the only equilibrium is rest), nor when the pitch balance has no root in range; the reason
/// string says which.
SteadyGlideResult solve_steady_glide(const GliderModel& model, double m0, double rp1,
                                     const SteadyGlideBounds& bounds = {});

/// Inputs (m0, rp1) that give a steady glide at glide angle theta - alpha [rad] and speed V [m/s].
/// alpha solves D(alpha) cos(gamma) + L(alpha) sin(gamma) = 0 (a quadratic in alpha); of its
/// roots in range the one with the smallest |alpha| is taken. m0 then follows from the force
/// magnitude and rp1 from the pitch balance, which is linear in rp1.
SteadyGlideResult inverse_steady_glide(const GliderModel& model, double glide_angle, double V,
                                       const SteadyGlideBounds& bounds = {});

/// Angle of attack [rad] of the steady glide at glide angle `glide_angle` [rad], delta = 0: the
/// root of D cos(gamma) + L sin(gamma) = 0 with the smallest |alpha| <= alpha_max, or NaN if none.
/// It depends on the hydrodynamic coefficients only; allocation-free, for use in a control loop.
double steady_glide_alpha(const HydroCoefficients& c, double glide_angle, double alpha_max);

/// The shallowest descending glide angle magnitude [rad] that some |alpha| <= alpha_max can hold:
/// the glide at the best lift-to-drag ratio.
double shallowest_glide_angle(const HydroCoefficients& c, double alpha_max);

/// A steady turn, the spiral of a glider with its tail held or its movable mass rolled: body
/// velocities and rates constant, the body turning about the vertical at psi_dot = turn_rate, so
/// w_B = turn_rate R^T e_z and phi, theta stay put. A straight glide is the turn with turn_rate 0.
struct SteadyTurn {
  double V = 0.0;          ///< speed |v_B| [m/s]
  double alpha = 0.0;      ///< angle of attack [rad]
  double beta = 0.0;       ///< sideslip [rad]
  double phi = 0.0;        ///< roll [rad]
  double theta = 0.0;      ///< pitch [rad]
  double turn_rate = 0.0;  ///< psi_dot [rad/s]; > 0 turns to starboard (NED)
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero();  ///< [m/s]
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();  ///< [rad/s]
  Input u;                 ///< the inputs that hold it
  double residual = 0.0;   ///< max |v_dot|, |w_dot| of derivative() at the solution
  /// The turn as a full state at position p_I [m, NED] and yaw psi [rad].
  Vector12 state(const Eigen::Vector3d& p_I = Eigen::Vector3d::Zero(), double psi = 0.0) const;
  /// Radius of the circle the turn's horizontal path follows [m] (infinite for a straight glide).
  double radius() const;
};

struct SteadyTurnResult {
  std::optional<SteadyTurn> turn;
  std::string reason;  ///< empty when turn is set
  explicit operator bool() const { return turn.has_value(); }
};

/// The steady turn for the inputs u: Newton's method on the six body accelerations over
/// (V, alpha, beta, phi, theta, turn_rate), from the straight glide of (u.m0, u.rp1), following
/// the steering inputs (u.delta, u.gamma) from 0 to their values in `steps` equal steps.
SteadyTurnResult solve_steady_turn(const GliderModel& model, const Input& u, int steps = 16);

/// Empty if the glide's inputs lie within the ranges of `limits`, else a message naming the
/// first input out of range with its value and range.
std::string check_within_limits(const SteadyGlide& glide, const ActuatorLimits& limits);

}  // namespace glidetrack
