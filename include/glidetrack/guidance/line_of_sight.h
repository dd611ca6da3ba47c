// SPDX-License-Identifier: BSD-3-Clause
// Line-of-sight guidance for straight-line paths (docs/guidance.md): the adaptive LOS law of
// Fossen and Aguiar (Automatica 163:111556, 2024), the integral LOS law (Borhaug, Pavlov and
// Pettersen 2008; Fossen 2021, Sec. 12.4.2), the smooth projection the adaptive law runs under,
// and the reference filter after them. Errors are those of guidance/mission.h.
//
// ALOS, horizontal and vertical planes:
//   psi_ref   = pi_h - beta_hat  - atan(y_e / Delta_h)
//   theta_ref = pi_v + alpha_hat + atan(z_e / Delta_v)
//   beta_hat_dot  = gamma_h Delta_h / sqrt(Delta_h^2 + y_e^2) Proj(beta_hat, y_e)
//   alpha_hat_dot = gamma_v Delta_v / sqrt(Delta_v^2 + z_e^2) Proj(alpha_hat, z_e)
// beta_hat estimates the crab angle (course minus heading: sideslip and current), alpha_hat the
// angle of attack and the vertical drift. A glider's angle of attack changes its sign at every
// inflection, so alpha_hat is kept per sense of the glide (descending, climbing), each starting
// at the model's steady angle of attack of its glide; the sense is that of the flight path
// asked for, pi_v + atan(z_e / Delta_v), which is what the buoyancy must follow.
//
// ILOS:
//   psi_ref = pi_h - atan(K_p (y_e + kappa y_int)),   K_p = 1 / Delta_h,
//   y_int_dot = Delta_h y_e / (Delta_h^2 + (y_e + kappa y_int)^2)
// and the same in the vertical plane with z_e, z_int (one per sense of the glide) and
// theta_ref = pi_v + atan(K_p (z_e + kappa z_int)).
//
// For a glider both laws bound the flight path they ask for (pi_v + atan(.)) to the glides the
// vehicle can hold in that sense (GlideBounds): flatter than its best glide, a glider with its
// buoyancy set stalls and sinks.
//
// Projection (Krstic, Kanellakopoulos and Kokotovic 1995, Eq. E.4; used by Fossen and Aguiar):
//   Proj(t, tau) = tau                     if |t| <= M or t tau <= 0,
//                = (1 - c(t)) tau          otherwise,  c(t) = min(1, (t^2 - M^2) / (M_hat^2 - M^2)),
// with M_hat = M + eps: the update fades from full at |t| = M to none at |t| = M_hat, so the
// estimate stays in [-M_hat, M_hat] and moves smoothly. (MSS's proj() writes the numerator as
// M_hat^2 - M^2, so c = 1 as soon as |t| > M: a hard stop at M.)
//
// Reference filter (a second-order LOS observer, cf. MSS LOSobserver): the commanded angle's
// step at a waypoint switch becomes a smooth angle a_f and rate r_f,
//   a_f_dot = r_f,  r_f_dot = w^2 ssa(a_ref - a_f) - 2 zeta w r_f,
// with a_f unwrapped, so a command through +-pi turns the short way and never spins round.
#pragma once

#include "glidetrack/guidance/mission.h"
#include "glidetrack/io/param_schema.h"

namespace glidetrack {

/// Proj(theta_hat, tau) above, with bound M > 0 and margin eps > 0.
double projection(double theta_hat, double tau, double M, double eps);

/// Gains of the LOS laws. Defaults are MSS's for a 1.6 m AUV; docs/guidance.md scales them.
struct LosGains {
  double delta_h = 20.0;   ///< look-ahead distance, horizontal [m]
  double delta_v = 20.0;   ///< look-ahead distance, vertical [m]
  double gamma_h = 0.001;  ///< ALOS adaptation gain, horizontal [1/(m s)]
  double gamma_v = 0.001;  ///< ALOS adaptation gain, vertical [1/(m s)]
  double max_estimate = 0.349066;  ///< M: bound on |beta_hat|, |alpha_hat| [rad] (20 deg)
  double margin = 0.001;   ///< eps: M_hat = M + eps [rad]
  double kappa = 0.02;     ///< ILOS integral weight [1]
  /// The glide changes sense when the flight path asked for passes this angle the other way
  /// [rad] (hysteresis, so the pump does not chatter about a level command).
  double inflection_margin = 0.0872665;
};

template <>
struct ParamSchema<LosGains> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using G = LosGains;
    v.field(number("delta_h", &G::delta_h, "m", positive(), "look-ahead distance Delta_h in the horizontal plane"));
    v.field(number("delta_v", &G::delta_v, "m", positive(), "look-ahead distance Delta_v in the vertical plane"));
    v.field(number("gamma_h", &G::gamma_h, "1/(m s)", non_negative(), "ALOS: adaptation gain of beta_hat").optional());
    v.field(number("gamma_v", &G::gamma_v, "1/(m s)", non_negative(), "ALOS: adaptation gain of alpha_hat").optional());
    v.field(number("max_estimate", &G::max_estimate, "rad", in_open(0.0, 1.5707963267948966),
                   "ALOS: projection bound M on |beta_hat| and |alpha_hat|").optional());
    v.field(number("margin", &G::margin, "rad", positive(), "ALOS: projection margin, M_hat = M + margin").optional());
    v.field(number("kappa", &G::kappa, "1", non_negative(), "ILOS: weight of the integral state").optional());
    v.field(number("inflection_margin", &G::inflection_margin, "rad", in_closed_open(0.0, 1.5707963267948966),
                   "the glide changes sense when the flight path asked for passes this angle the other way")
                .optional());
  }
};

/// What a LOS law asks of the inner loops: heading and pitch [rad], and the sense of the glide
/// that flies them (glide_sense of the flight-path angle asked for, pi_v + atan(z_e / Delta_v)):
/// a glider far enough below a descending path climbs to it, by its buoyancy.
struct LosCommand {
  double psi = 0.0;
  double theta = 0.0;
  int sense = 0;
};

/// The glide's sense for a flight-path (or path elevation) angle [rad]: 0 descending, 1
/// climbing (the index of the per-sense vertical states).
inline int glide_sense(double flight_path) { return flight_path > 0.0 ? 1 : 0; }

/// The flight paths a glider can hold: no flatter than its shallowest glide (best L/D, with a
/// margin) and no steeper than `steepest` [rad], magnitudes. Asked for a flatter one, a glider
/// with its buoyancy set stalls and sinks instead, which takes it further from the path.
struct GlideBounds {
  double shallowest = 0.0;
  double steepest = 1.5707963267948966;
  /// fp bounded for the sense (0 descending: [-steepest, -shallowest]; 1 climbing: the mirror).
  double bound(double fp, int sense) const {
    if (sense == 0) return fp > -shallowest ? -shallowest : (fp < -steepest ? -steepest : fp);
    return fp < shallowest ? shallowest : (fp > steepest ? steepest : fp);
  }
};

/// The sense of the glide with hysteresis: it changes when the flight path asked for passes
/// the margin the other way.
struct GlideSenseSwitch {
  int sense = 0;
  int update(double flight_path, double margin) {
    if (sense == 0 && flight_path > margin) sense = 1;
    else if (sense == 1 && flight_path < -margin) sense = 0;
    return sense;
  }
};

class AdaptiveLos {
 public:
  /// alpha0: the starting angle-of-attack estimate per sense [rad] (descending, climbing).
  AdaptiveLos(const LosGains& gains, double alpha0_descending, double alpha0_climbing, const GlideBounds& bounds = {});
  void reset();
  /// The command for errors e, then the estimates advanced over dt [s] (explicit Euler, as MSS).
  LosCommand update(const PathErrors& e, double dt);
  double beta_hat() const { return beta_hat_; }
  double alpha_hat(int sense) const { return alpha_hat_[sense]; }

 private:
  LosGains g_;
  GlideBounds bounds_;
  double alpha0_[2];
  double beta_hat_ = 0.0;
  double alpha_hat_[2] = {0.0, 0.0};
  GlideSenseSwitch sense_;
};

class IntegralLos {
 public:
  explicit IntegralLos(const LosGains& gains, const GlideBounds& bounds = {});
  void reset();
  LosCommand update(const PathErrors& e, double dt);
  double y_int() const { return y_int_; }
  double z_int(int sense) const { return z_int_[sense]; }

 private:
  LosGains g_;
  GlideBounds bounds_;
  double y_int_ = 0.0;
  double z_int_[2] = {0.0, 0.0};
  GlideSenseSwitch sense_;
};

/// Gains of the reference filter.
struct ReferenceFilterGains {
  double frequency = 0.2;  ///< w [rad/s]
  double damping = 1.0;    ///< zeta [1]
};

template <>
struct ParamSchema<ReferenceFilterGains> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using G = ReferenceFilterGains;
    v.field(number("frequency", &G::frequency, "rad/s", positive(), "natural frequency of the reference filter"));
    v.field(number("damping", &G::damping, "1", positive(), "damping ratio of the reference filter").optional());
  }
};

/// The reference filter for one angle.
class AngleFilter {
 public:
  explicit AngleFilter(const ReferenceFilterGains& gains) : g_(gains) {}
  /// Starts at angle a with rate 0.
  void reset(double a);
  /// Advances over dt [s] toward `command`, by semi-implicit Euler steps of at most 0.05 / w.
  void update(double command, double dt);
  double angle() const { return a_; }  ///< unwrapped [rad]
  double rate() const { return r_; }   ///< [rad/s]

 private:
  ReferenceFilterGains g_;
  double a_ = 0.0, r_ = 0.0;
};

}  // namespace glidetrack
