// Steady straight glide of the model (Sec. 2.1, with delta = 0, phi = 0, omega = 0, beta = 0):
// the equilibrium of Eq. (2) for fixed (m0, rp1), and its inverse.
#pragma once

#include <optional>
#include <string>

#include "glidetrack/model/glider_model.h"

namespace glidetrack {

struct SteadyGlide {
  double V = 0.0;            ///< speed [m/s]
  double theta = 0.0;        ///< pitch [rad]; < 0 nose down
  double alpha = 0.0;        ///< angle of attack [rad]
  double glide_angle = 0.0;  ///< theta - alpha [rad]; < 0 descending
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero();  ///< body velocity [m/s]
  double m0 = 0.0;           ///< net buoyancy [kg]
  double rp1 = 0.0;          ///< movable-mass position [m]
  double residual = 0.0;     ///< max |v_dot|, |w_dot| at the solution

  /// The equilibrium as a full state at the given position and yaw.
  Vector12 state(const Eigen::Vector3d& p_I = Eigen::Vector3d::Zero(), double psi = 0.0) const;
};

/// Result or a reason why no equilibrium exists.
struct SteadyGlideResult {
  std::optional<SteadyGlide> glide;
  std::string reason;  ///< empty when glide is set
  explicit operator bool() const { return glide.has_value(); }
};

/// Search ranges of the solver.
struct SteadyGlideBounds {
  double alpha_max = 0.6;  ///< |alpha| searched up to this [rad]
};

/// Equilibrium glide for given m0 [kg] and rp1 [m] with delta = 0.
SteadyGlideResult solve_steady_glide(const GliderModel& model, double m0, double rp1,
                                     const SteadyGlideBounds& bounds = {});

/// Inputs (m0, rp1) that give a steady glide at glide angle theta - alpha [rad] and speed V [m/s].
SteadyGlideResult inverse_steady_glide(const GliderModel& model, double glide_angle, double V,
                                       const SteadyGlideBounds& bounds = {});

}  // namespace glidetrack
