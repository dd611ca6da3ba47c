// SPDX-License-Identifier: BSD-3-Clause
// Tracking errors of Sec. 2.2 and Sec. 3.1 (Eqs. 6-8), with the regularisation of
// e_psi near e_rho = 0 from Sec. 4.1.
//
// Convention: e_psi = eta - psi, wrapped to (-pi, pi]. (The paper writes eta - psi
// in Sec. 2.2 and psi - eta in Sec. 4.1; glidetrack uses eta - psi everywhere, so
// that every error is "desired minus actual".)
//
// The functions are templates so that the controller can differentiate them exactly
// with dual numbers (util/dual.h, util/jet.h).
#pragma once

#include <cmath>

#include "glidetrack/io/param_schema.h"
#include "glidetrack/util/constants.h"
#include "glidetrack/util/dual.h"

namespace glidetrack {

/// Settings of the error functions (units and ranges: ParamSchema below).
struct ErrorSettings {
  double c = kPi / 9.0;  ///< weight of the planar error in xi (Eq. 8) [rad]
  double eps0 = 0.05;    ///< e_rho below which e_psi is regularised (Sec. 4.1) [m]
  double l = 0.15;       ///< lateral offset of the two auxiliary points (Sec. 4.1) [m]
  /// Length over which the planar error's weight in xi saturates [m]: Eq. (8) takes
  /// tanh(e_rho cos(e_psi)), i.e. 1 m, the Miniglider's scale.
  double xi_length = 1.0;
  bool regularise = true;
};

/// The `regularisation` map of a controller preset. c is the backstepping law's setting
/// (ParamSchema<BacksteppingConfig>); the PID law does not weigh xi.
template <>
struct ParamSchema<ErrorSettings> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using E = ErrorSettings;
    v.field(number("eps0", &E::eps0, "m", positive(), "Sec. 4.1: e_rho below which e_psi is regularised"));
    v.field(number("l", &E::l, "m", positive(),
                   "Sec. 4.1: lateral offset of the two auxiliary points that regularise e_psi; above eps0"));
    // Eq. (8) weighs tanh(e_rho cos(e_psi)) with e_rho in metres: the pitch target switches
    // by 2 c tanh(theta) as the along-track error crosses about a metre. An ocean glider,
    // twenty times larger, needs that switch spread over its own scale.
    v.field(number("xi_length", &E::xi_length, "m", positive(),
                   "Eq. (8) with tanh(e_rho cos(e_psi) / xi_length): the along-track error over which "
                   "xi's planar term saturates; 1 m is the paper's")
                .optional());
    v.not_a_parameter(not_a_parameter("c", &E::c, "the backstepping preset's key `c` (Eq. 8)"));
    v.not_a_parameter(not_a_parameter("regularise", &E::regularise, "always on in a run; tests turn it off"));
    // For e_rho < l the two auxiliary directions stay on either side of psi (Sec. 4.1).
    v.rule(
        "l", "l > eps0", [](const E& e) { return e.l > e.eps0; },
        [](const E& e) {
          return "expected l > eps0 = " + shortest_decimal(e.eps0) + " m, got " + shortest_decimal(e.l);
        });
  }
};

/// Errors of Eq. (6) and their cylindrical form; angles in rad, lengths in m.
template <typename T>
struct TrackingErrorsT {
  T e_x, e_y, e_z, e_theta;  ///< Eq. (6): desired minus actual
  T e_rho;                   ///< planar error magnitude
  T eta;                     ///< direction of the planar error, atan2(e_y, e_x)
  T e_psi;                   ///< eta - psi (regularised when e_rho < eps0)
  T xi;                      ///< Eq. (8) with theta_g ~= theta
};
using TrackingErrors = TrackingErrorsT<double>;

/// Errors for pose (x, y, z, theta, psi) and reference (x_d, y_d, z_d, theta_d).
/// The glide angle theta_g = theta - alpha is approximated by theta, as in the paper.
template <typename T>
TrackingErrorsT<T> tracking_errors(const T& x, const T& y, const T& z, const T& theta, const T& psi,
                                   const T& x_d, const T& y_d, const T& z_d, const T& theta_d,
                                   const ErrorSettings& s) {
  constexpr double kHalfPi = kPi / 2;
  TrackingErrorsT<T> e;
  e.e_x = x_d - x;
  e.e_y = y_d - y;
  e.e_z = z_d - z;
  e.e_theta = theta_d - theta;
  // A 1e-9 m floor keeps d(e_rho)/dt finite at e_rho = 0; it changes e_rho by < 1e-9 m.
  e.e_rho = sqrt(e.e_x * e.e_x + e.e_y * e.e_y + 1e-18);
  e.eta = atan2(e.e_y, e.e_x);
  if (s.regularise && e.e_rho < s.eps0) {
    // Sec. 4.1: directions to the target from two points offset by l to either side.
    // Both are measured from psi before averaging, so the mean is continuous across +-pi:
    // for e_rho < l the two relative angles stay in (0, pi) and (-pi, 0).
    const T ex_p = e.e_x + s.l * cos(psi + kHalfPi), ey_p = e.e_y + s.l * sin(psi + kHalfPi);
    const T ex_m = e.e_x + s.l * cos(psi - kHalfPi), ey_m = e.e_y + s.l * sin(psi - kHalfPi);
    const T rel_p = wrap_angle_t(atan2(ey_p, ex_p) - psi);
    const T rel_m = wrap_angle_t(atan2(ey_m, ex_m) - psi);
    e.e_psi = 0.5 * (rel_p + rel_m);
  } else {
    e.e_psi = wrap_angle_t(e.eta - psi);
  }
  e.xi = e.e_theta - s.c * tanh(theta) * tanh(e.e_rho * cos(e.e_psi) / s.xi_length);
  return e;
}

/// Convenience overload for doubles.
TrackingErrors tracking_errors(double x, double y, double z, double theta, double psi, double x_d, double y_d,
                               double z_d, double theta_d, const ErrorSettings& s);

}  // namespace glidetrack
