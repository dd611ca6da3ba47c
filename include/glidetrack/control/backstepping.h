// SPDX-License-Identifier: BSD-3-Clause
// Backstepping trajectory-tracking controller of Sec. 3.1 (Eqs. 10, 11, 19) for pitch
// and 3-D position. With c > 0 in the error settings it is the proposed design with the
// modified error xi (Eq. 8); with c = 0 it is the baseline backstepping design (Sec. 4).
//
// Target dynamics (Eq. 10): zeta_i_dot = -k_i zeta_i - k_a e_a for
// (e_a, zeta_i) = (e_z, k_z, k1), (e_psi, k_psi, k2), (xi, k_xi, k3).
//
// Laws:
//  - kSimplified: the paper's Eq. (19), with f_ij evaluated under phi = 0 and
//    eta_ddot = 0 and the f_ij the paper treats as zero ignored.
//  - kFull: Eq. (11) solved exactly: u1 and u2 are eliminated, leaving a quadratic in
//    u3 = delta; of its real roots the one closest to the tail angle now achieved is
//    taken (the other root is a distant branch that would demand a jump of the tail
//    the rate limit cannot make; closest-root keeps delta continuous in time). With no
//    real root, the vertex (least-squares delta) is used.
//
// Yaw channels:
//  - kFaithful: delta from the law above (u3 = Gamma_2 / f23 for kSimplified).
//  - kSideslip: the tail steers through side force -> sideslip -> yaw moment
//    (C_Fs^delta, C_MY^beta), a path that enters the yaw error at relative degree 3.
//    Backstepping is carried through that chain: virtual yaw rate w3, virtual sway
//    velocity v2, then delta, with first-order command filters giving the derivatives
//    of the virtual controls (dynamic-surface / command-filtered backstepping).
//    See docs/control.md for the derivation and why the faithful channel fails.
//  - kTurnRate (recommended): the heading loop asks for a yaw rate psi_dot_d = eta_dot + k_psi e_psi
//    toward P_d or a point ahead of it on the reference (lookahead), bounded smoothly by the
//    steady yaw rate that a share of the tail range holds; the tail angle is the model's steady
//    lateral inverse of it (lateral_response.h), through a first-order command filter. The
//    lateral mode is the fast subsystem and the heading the slow one (two time scales, as in
//    Sec. 3.2). No derivative of a virtual control is formed, so estimate noise reaches the tail
//    with gain k_psi / G instead of through the inverse of d(v2_dot)/d(delta) ~ V^2.
//
// In every case m0 and rp1 are solved from their rows of Eq. (11) with the tail angle
// that will actually act over the next control period (range and rate limits applied),
// so depth and pitch are not computed against a tail angle the actuator cannot reach.
#pragma once

#include <string>

#include "glidetrack/actuators/actuators.h"
#include "glidetrack/control/controller.h"
#include "glidetrack/control/error_dynamics.h"
#include "glidetrack/model/glider_model.h"

namespace glidetrack {

/// Gains of Eq. (10); all > 0.
struct BacksteppingGains {
  double k_z = 1.0, k_psi = 1.0, k_xi = 1.0;  ///< position-like gains [1/s^2]
  double k1 = 10.0, k2 = 1.0, k3 = 2.0;       ///< velocity-like gains [1/s]
};

/// Gains of the sideslip yaw channel; all > 0.
struct SideslipYawGains {
  double k_psi = 0.15;   ///< yaw-error gain of the virtual yaw rate [1/s]
  double k_r = 0.5;      ///< yaw-rate error gain [1/s]
  double k_v = 0.5;      ///< sway-velocity error gain [1/s]
  double tau_r = 1.0;    ///< command-filter time constant of the virtual yaw rate [s]
  double tau_v = 1.0;    ///< command-filter time constant of the virtual sway velocity [s]
  double v_min = 0.01;   ///< below this speed the tail has no authority and is centred [m/s]
};

/// Gains of the turn-rate yaw channel (docs/control.md).
struct TurnRateYawGains {
  double k_psi = 0.12;       ///< heading-error gain of the wanted yaw rate [1/s], > 0
  /// The heading gain is at most V / heading_distance [m], > 0: the heading converges over a
  /// distance travelled rather than a time, because the lateral mode it acts through slows with V.
  double heading_distance = 0.25;
  double tail_budget = 0.6;  ///< share of the tail range the wanted yaw rate may use, in (0, 1]
  /// Below this speed the tail is centred [m/s], > 0. Only a numerical floor: the steady yaw-rate
  /// gain G scales with V, and the wanted yaw rate is bounded by G, so the tail stays within its
  /// budget at any speed.
  double v_min = 0.002;
  /// Distance ahead of P_d along the reference's horizontal direction at which the heading loop
  /// aims [m], >= 0; 0 aims at P_d itself (e_psi of Eq. 6).
  double lookahead = 1.5;
  /// Time constant of the first-order filter on the tail command [s], >= 0 (0: none). It keeps
  /// estimate noise off the servo; the lateral mode it drives is slower still.
  double tail_filter = 2.0;
};

/// Glide-path scheduling of the recommended design (docs/control.md, "Glide-path scheduling"):
/// a robot behind its reference along the track flies a shallower glide, one ahead a steeper
/// one, at the reference's sink rate. The glide angle, not the pitch, is what sets the
/// horizontal speed at a given sink rate, and it does so monotonically; the pitch that holds it
/// comes from the model's steady-glide angle of attack, and an integrator on the along-track
/// error takes up what a wrong model or a current gets wrong. k_t = k_i = 0 (the default) is the
/// paper's law.
struct GlidePathGains {
  double k_t = 0.0;        ///< along-track error -> horizontal-speed ratio [1/m], >= 0
  double k_i = 0.0;        ///< its integral [1/(m s)], >= 0
  double max_ratio = 0.3;  ///< |u_wanted / u_reference - 1| at most this [1], in (0, 1)
  /// Glide angles stay this share steeper than the model's shallowest (best lift-to-drag)
  /// glide, so a plant whose polar is worse than the model's is not asked for one past its own.
  double fold_margin = 0.3;
  /// Sink-rate governor (docs/control.md, "Sink-rate governor"): where the horizontal speed
  /// the speed ratio asks for needs, at the reference's sink rate, a glide flatter than the
  /// model's shallowest, the depth reference is moved by up to this much [m], >= 0 (0: off),
  /// so the glider keeps pace along the track at the cost of a depth error.
  double depth_allowance = 0.0;
  double depth_return = 30.0;  ///< time constant [s] > 0 with which the moved depth returns
  /// The governor moves the depth reference no shallower than this [m] (nor than z_d, where
  /// the reference itself is shallower): the surface clearance of the place it flies in.
  double min_depth = 0.0;
  bool active() const { return k_t > 0.0 || k_i > 0.0; }
};

/// Integral action of the recommended design (docs/control.md, "Integral action"): slow,
/// bounded integrators that remove the steady errors a model error or a current leaves in depth
/// and across the track. All gains 0 (the default) is the paper's law.
struct IntegralGains {
  /// Depth: Gamma_1 gains -depth * sigma_z with sigma_z_dot = e_z [1/s^3]; >= 0, and
  /// depth < k1 * k_z keeps the third-order depth error dynamics Hurwitz.
  double depth = 0.0;
  double depth_max = 2.0;  ///< bound on sigma_z [m s], > 0 (projection)
  /// Across the track: the heading loop aims at a point shifted by sigma_n across the track,
  /// sigma_n_dot = cross_track * e_n [1/s]; >= 0. It takes up a cross current or a yaw-rate
  /// model error. Only with the turn-rate yaw channel.
  double cross_track = 0.0;
  double cross_max = 1.0;  ///< bound on sigma_n [m], > 0
  /// The integrators hold below this speed, where the glide has no authority [m/s], > 0.
  double v_min = 0.005;

  bool active() const { return depth > 0.0 || cross_track > 0.0; }
};

/// Current observer of the recommended design (docs/control.md, "Current observer"): a
/// low-pass filter on the difference between the ground velocity, from successive positions,
/// and the water-relative velocity R v. The turn-rate channel then steers the course, not the
/// heading, and glide-path scheduling asks for the water-relative speed that gives the
/// reference's ground speed. Only with the turn-rate yaw channel.
struct CurrentObserverGains {
  double time_constant = 0.0;  ///< [s], >= 0; 0: off
  double max_speed = 0.1;      ///< bound on the observed current [m/s], > 0
  bool active() const { return time_constant > 0.0; }
};

/// Integrator states of IntegralGains, GlidePathGains and CurrentObserverGains.
struct IntegralState {
  double sigma_z = 0.0;       ///< [m s]
  double sigma_n = 0.0;       ///< aim-point shift across the track [m]
  double sigma_t = 0.0;       ///< integral part of the horizontal-speed ratio [1]
  double pitch_offset = 0.0;  ///< last shift of the pitch reference [rad] (for logs and tests)
  double depth_offset = 0.0;  ///< depth reference moved by the sink-rate governor [m]
  double depth_offset_rate = 0.0;  ///< its rate [m/s]
  double sink_sign = 1.0;     ///< sense of the reference's last non-zero sink rate
  Eigen::Vector2d current = Eigen::Vector2d::Zero();   ///< observed horizontal current [m/s]
  Eigen::Vector2d last_position = Eigen::Vector2d::Zero();
  double last_period = 0.0;   ///< time since last_position [s]; 0 before the first update
};

enum class BacksteppingLaw { kSimplified, kFull };
enum class YawChannel { kFaithful, kSideslip, kTurnRate };

struct BacksteppingConfig {
  std::string name = "backstepping";
  BacksteppingGains gains;
  ErrorSettings errors;  ///< c = 0 gives the baseline design
  BacksteppingLaw law = BacksteppingLaw::kFull;
  YawChannel yaw = YawChannel::kTurnRate;
  SideslipYawGains sideslip;
  TurnRateYawGains turn_rate;
  IntegralGains integral;
  GlidePathGains glide_path;
  CurrentObserverGains current_observer;
  ActuatorLimits limits = ActuatorLimits::paper();  ///< known to the law as inputs
};

/// Throws std::invalid_argument on non-positive gains or c outside [0, pi/2).
void validate(const BacksteppingConfig& config);

class BacksteppingController final : public Controller {
 public:
  /// The controller keeps a reference to `model`, which must outlive it.
  BacksteppingController(const GliderModel& model, BacksteppingConfig config);

  Input compute(const State& x, const ReferenceSample& ref, double t, const ControlContext& ctx) override;
  void reset() override;
  std::unique_ptr<Controller> clone() const override { return std::make_unique<BacksteppingController>(*this); }
  std::string name() const override { return config_.name; }

  const BacksteppingConfig& config() const { return config_; }
  /// Error dynamics of the last compute() (for logging and tests).
  const ErrorDynamics& last() const { return last_; }
  /// Integrator states after the last compute().
  const IntegralState& integrators() const { return integral_; }

 private:
  double sideslip_delta(const Vector12& x, const ErrorDynamics& ed, const ControlContext& ctx);
  double turn_rate_delta(const Vector12& x, const ReferenceSample& ref, const ErrorDynamics& ed,
                         const ControlContext& ctx);
  double speed_ratio(const Vector12& x, const ReferenceSample& ref) const;
  void observe_current(const Vector12& x, double dt);
  void govern_depth(const Vector12& x, const ReferenceSample& ref, double dt);
  double glide_path_offset(const Vector12& x, const ReferenceSample& ref);
  void advance_integrators(const Vector12& x, const ReferenceSample& ref, const ErrorDynamics& ed, const Input& cmd,
                           const ControlContext& ctx);
  double full_law_delta(const ErrorDynamics& ed, const Eigen::Vector3d& Gamma, double delta_now) const;

  const GliderModel& model_;
  BacksteppingConfig config_;
  ErrorDynamics last_;
  // Command-filter states of the sideslip yaw channel.
  bool filters_ready_ = false;
  double r_c_ = 0.0;  // filtered virtual yaw rate [rad/s]
  double v_c_ = 0.0;  // filtered virtual sway velocity [m/s]
  // Turn-rate channel: the last steady yaw-rate gain of the tail [rad/s per rad] and the
  // filtered tail command [rad].
  double G_ = 0.0;
  bool tail_ready_ = false;
  double tail_f_ = 0.0;
  IntegralState integral_;
  double gamma_min_ = 0.0;  // shallowest glide angle magnitude of the model [rad]
};

}  // namespace glidetrack
