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
#include "glidetrack/control/lateral_response.h"
#include "glidetrack/control/turn_steering.h"
#include "glidetrack/control/error_dynamics.h"
#include "glidetrack/io/param_schema.h"
#include "glidetrack/model/glider_model.h"

namespace glidetrack {

// Every gain below is declared once, in the ParamSchema that follows its struct: key in the
// preset file, unit, valid range, whether a preset must give it, and its meaning
// (docs/parameters.md is generated from these declarations).

/// Gains of Eq. (10).
struct BacksteppingGains {
  double k_z = 1.0, k_psi = 1.0, k_xi = 1.0;  ///< position-like gains
  double k1 = 10.0, k2 = 1.0, k3 = 2.0;       ///< velocity-like gains
};

template <>
struct ParamSchema<BacksteppingGains> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using G = BacksteppingGains;
    v.field(number("k_z", &G::k_z, "1/s^2", positive(), "Eq. (10): gain of the depth error e_z in zeta_1_dot"));
    v.field(number("k_psi", &G::k_psi, "1/s^2", positive(), "Eq. (10): gain of the yaw error e_psi in zeta_2_dot"));
    v.field(number("k_xi", &G::k_xi, "1/s^2", positive(), "Eq. (10): gain of the pitch error xi in zeta_3_dot"));
    v.field(number("k1", &G::k1, "1/s", positive(), "Eq. (10): decay rate of zeta_1 (depth)"));
    v.field(number("k2", &G::k2, "1/s", positive(), "Eq. (10): decay rate of zeta_2 (yaw)"));
    v.field(number("k3", &G::k3, "1/s", positive(), "Eq. (10): decay rate of zeta_3 (pitch)"));
  }
};

/// Gains of the sideslip yaw channel.
struct SideslipYawGains {
  double k_psi = 0.15;
  double k_r = 0.5;
  double k_v = 0.5;
  double tau_r = 1.0;
  double tau_v = 1.0;
  double v_min = 0.01;
};

template <>
struct ParamSchema<SideslipYawGains> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using G = SideslipYawGains;
    v.field(number("k_psi", &G::k_psi, "1/s", positive(), "yaw-error gain of the virtual yaw rate w3"));
    v.field(number("k_r", &G::k_r, "1/s", positive(), "gain of the yaw-rate error w3 - w3_c"));
    v.field(number("k_v", &G::k_v, "1/s", positive(), "gain of the sway-velocity error v2 - v2_c"));
    v.field(number("tau_r", &G::tau_r, "s", positive(), "time constant of the command filter of the virtual yaw rate"));
    v.field(number("tau_v", &G::tau_v, "s", positive(),
                   "time constant of the command filter of the virtual sway velocity"));
    v.field(number("v_min", &G::v_min, "m/s", positive(), "below this speed the tail has no authority and is centred"));
  }
};

/// Gains of the turn-rate yaw channel (docs/control.md).
struct TurnRateYawGains {
  double k_psi = 0.12;
  double heading_distance = 0.25;
  double tail_budget = 0.6;
  double v_min = 0.002;
  double lookahead = 1.5;
  double tail_filter = 2.0;
};

template <>
struct ParamSchema<TurnRateYawGains> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using G = TurnRateYawGains;
    v.field(number("k_psi", &G::k_psi, "1/s", positive(),
                   "heading-error gain of the wanted yaw rate psi_dot_d = eta_dot + k_psi e_psi"));
    // The heading converges over a distance travelled rather than a time, because the lateral
    // mode it acts through slows with V.
    v.field(number("heading_distance", &G::heading_distance, "m", positive(),
                   "the heading gain is at most V / heading_distance"));
    v.field(number("tail_budget", &G::tail_budget, "1", in_open_closed(0.0, 1.0),
                   "share of the turning actuator's range (tail or rolling mass) the steady yaw rate asked for may use"));
    // Only a numerical floor: the steady yaw-rate gain G scales with V and the wanted yaw rate
    // is bounded by G, so the tail stays within its budget at any speed.
    v.field(number("v_min", &G::v_min, "m/s", positive(), "below this speed the turning actuator is centred"));
    v.field(number("lookahead", &G::lookahead, "m", non_negative(),
                   "distance ahead of P_d along the reference at which the heading loop aims; 0: P_d (Eq. 6)"));
    // The filter keeps estimate noise off the servo; the lateral mode it drives is slower still.
    v.field(number("tail_filter", &G::tail_filter, "s", non_negative(),
                   "time constant of the first-order filter on the tail (or rolling-mass) command; 0: none"));
  }
};

/// Glide-path scheduling of the recommended design (docs/control.md, "Glide-path scheduling"):
/// a robot behind its reference along the track flies a shallower glide, one ahead a steeper
/// one, at the reference's sink rate. The glide angle, not the pitch, is what sets the
/// horizontal speed at a given sink rate, and it does so monotonically; the pitch that holds it
/// comes from the model's steady-glide angle of attack, and an integrator on the along-track
/// error takes up what a wrong model or a current gets wrong. k_t = k_i = 0 (the default) is the
/// paper's law. The sink-rate governor (docs/control.md, "Sink-rate governor") moves the depth
/// reference where the speed ratio asks for a glide flatter than the model's shallowest, so
/// the glider keeps pace along the track at the cost of a depth error.
struct GlidePathGains {
  double k_t = 0.0;
  double k_i = 0.0;
  double max_ratio = 0.3;
  double fold_margin = 0.3;
  double depth_allowance = 0.0;
  double depth_return = 30.0;
  double min_depth = 0.0;
  bool active() const { return k_t > 0.0 || k_i > 0.0; }
};

template <>
struct ParamSchema<GlidePathGains> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using G = GlidePathGains;
    v.field(number("k_t", &G::k_t, "1/m", non_negative(),
                   "gain from the along-track error to the horizontal-speed ratio; k_t = k_i = 0: the paper's law"));
    v.field(number("k_i", &G::k_i, "1/(m s)", non_negative(), "gain of the integral of the along-track error"));
    v.field(number("max_ratio", &G::max_ratio, "1", in_open(0.0, 1.0),
                   "bound on |u_wanted / u_reference - 1|; below 1, so the wanted horizontal speed stays > 0"));
    // A plant whose polar is worse than the model's is not asked for a glide past its own.
    v.field(
        number("fold_margin", &G::fold_margin, "1", non_negative(),
               "glide angles stay this share steeper than the model's shallowest (best L/D) one; capped at 65 deg"));
    v.field(number("depth_allowance", &G::depth_allowance, "m", non_negative(),
                   "sink-rate governor: the most the depth reference is moved; 0: off")
                .optional());
    // An explicit Euler step of the control period: keep it well above that period.
    v.field(number("depth_return", &G::depth_return, "s", positive(),
                   "time constant with which the moved depth reference returns")
                .optional());
    v.field(number("min_depth", &G::min_depth, "m", non_negative(),
                   "surface clearance (z = 0 is the surface): the moved depth reference stays below it, and below z_d")
                .optional());
  }
};

/// Integral action of the recommended design (docs/control.md, "Integral action"): slow,
/// bounded integrators that remove the steady errors a model error or a current leaves in depth
/// and across the track. All gains 0 (the default) is the paper's law.
struct IntegralGains {
  double depth = 0.0;
  double depth_max = 2.0;
  double cross_track = 0.0;
  double cross_max = 1.0;
  double v_min = 0.005;

  bool active() const { return depth > 0.0 || cross_track > 0.0; }
};

template <>
struct ParamSchema<IntegralGains> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using G = IntegralGains;
    // depth < k1 k_z keeps the third-order depth error dynamics Hurwitz (a rule of the preset).
    v.field(number("depth", &G::depth, "1/s^3", non_negative(),
                   "Gamma_1 gains -depth sigma_z, sigma_z_dot = e_z; below k1 k_z"));
    v.field(number("depth_max", &G::depth_max, "m s", positive(), "bound on sigma_z (projection)"));
    // It takes up a cross current or a yaw-rate model error.
    v.field(number(
        "cross_track", &G::cross_track, "1/s", non_negative(),
        "the heading loop aims sigma_n across the track, sigma_n_dot = cross_track e_n; turn-rate channel only"));
    v.field(number("cross_max", &G::cross_max, "m", positive(), "bound on sigma_n"));
    v.field(number("v_min", &G::v_min, "m/s", positive(), "the integrators hold below this speed (no authority)"));
  }
};

/// Current observer of the recommended design (docs/control.md, "Current observer"): a
/// low-pass filter on the difference between the ground velocity, from successive positions,
/// and the water-relative velocity R v. The turn-rate channel then steers the course, not the
/// heading, and glide-path scheduling asks for the water-relative speed that gives the
/// reference's ground speed. Only with the turn-rate yaw channel.
struct CurrentObserverGains {
  double time_constant = 0.0;
  double max_speed = 0.1;
  bool active() const { return time_constant > 0.0; }
};

template <>
struct ParamSchema<CurrentObserverGains> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using G = CurrentObserverGains;
    v.field(number("time_constant", &G::time_constant, "s", non_negative(),
                   "time constant of the low-pass filter; 0: off; turn-rate channel only"));
    v.field(number("max_speed", &G::max_speed, "m/s", positive(), "bound on the observed current").optional());
  }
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

/// A backstepping preset of config/controllers/*.yaml, in reading order.
template <>
struct ParamSchema<BacksteppingConfig> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using C = BacksteppingConfig;
    v.not_a_parameter(not_a_parameter("name", &C::name, "the preset's key in its file"));
    v.choice(choice("law", &C::law, {{"full", BacksteppingLaw::kFull}, {"simplified", BacksteppingLaw::kSimplified}},
                    "full: Eq. (11) solved exactly; simplified: Eq. (19)"));
    v.choice(choice("yaw", &C::yaw,
                    {{"sideslip", YawChannel::kSideslip},
                     {"turn_rate", YawChannel::kTurnRate},
                     {"faithful", YawChannel::kFaithful}},
                    "yaw channel: turn_rate (recommended), sideslip (through v2), faithful (u3 = Gamma_2 / f23)"));
    v.field(number("c", "errors.c", &C::errors, &ErrorSettings::c, "rad", in_closed_open(0.0, kHalfPi, "[0, pi/2)"),
                   "Eq. (8): weight of the planar error in xi; 0 gives the baseline design"));
    v.block(block("gains", &C::gains, "gains of Eq. (10)"));
    v.block(block("sideslip", &C::sideslip, "gains of the sideslip yaw channel (command-filtered backstepping)")
                .when([](const C& c) { return c.yaw == YawChannel::kSideslip; }, "yaw: sideslip"));
    v.block(block("turn_rate", &C::turn_rate, "gains of the turn-rate yaw channel")
                .when([](const C& c) { return c.yaw == YawChannel::kTurnRate; }, "yaw: turn_rate"));
    v.block(block("integral", &C::integral, "integral action in depth and across the track").optional());
    v.block(block("glide_path", &C::glide_path, "glide-path scheduling and the sink-rate governor").optional());
    v.block(block("current_observer", &C::current_observer, "the current observer").optional());
    v.block(block("regularisation", "errors", &C::errors, "the e_psi regularisation of Sec. 4.1").optional());
    v.not_a_parameter(not_a_parameter("limits", &C::limits, "the vehicle's actuator limits, from the run's file"));
    v.rule(
        "integral.depth", "integral.depth < gains.k1 * gains.k_z (the depth error dynamics are Hurwitz only then)",
        [](const C& c) { return c.integral.depth < c.gains.k1 * c.gains.k_z; },
        [](const C& c) {
          return "expected a depth integral gain below k1 * k_z = " + shortest_decimal(c.gains.k1 * c.gains.k_z) +
                 " (the depth error dynamics are Hurwitz only then), got " + shortest_decimal(c.integral.depth);
        });
    v.rule(
        "integral.cross_track", "integral.cross_track = 0 unless yaw: turn_rate",
        [](const C& c) { return !(c.integral.cross_track > 0.0) || c.yaw == YawChannel::kTurnRate; },
        [](const C&) {
          return std::string("expected cross_track: 0 unless yaw: turn_rate (it acts through that channel)");
        });
    v.rule(
        "current_observer.time_constant", "current_observer.time_constant = 0 unless yaw: turn_rate",
        [](const C& c) { return !c.current_observer.active() || c.yaw == YawChannel::kTurnRate; },
        [](const C&) {
          return std::string("expected time_constant: 0 unless yaw: turn_rate (the observer steers that channel)");
        });
  }

 private:
  static constexpr double kHalfPi = 1.57079632679489661923;
};

/// Throws std::invalid_argument naming the first setting outside its range (ParamSchema above)
/// or the first rule broken, and on invalid actuator limits.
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
  // The command of the turning actuator (tail or rolling mass) of the turn-rate channel [rad].
  double turn_rate_command(const Vector12& x, const ReferenceSample& ref, const ErrorDynamics& ed,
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
  // Turn-rate channel: the actuator it turns with, its steady yaw-rate gain and filter.
  TurnSteering steer_;
  IntegralState integral_;
  double gamma_min_ = 0.0;  // shallowest glide angle magnitude of the model [rad]
};

}  // namespace glidetrack
