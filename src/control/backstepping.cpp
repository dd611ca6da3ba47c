// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/control/backstepping.h"

#include "glidetrack/control/current_observer.h"

#include "glidetrack/control/lateral_response.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/model/steady_glide.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace glidetrack {

void validate(const BacksteppingConfig& c) {
  if (const std::string problem = check_params(c); !problem.empty())
    throw std::invalid_argument("backstepping preset: " + problem);
  validate(c.limits);
  if (!c.limits.delta.used && c.yaw != YawChannel::kTurnRate)
    throw std::invalid_argument(std::string("backstepping preset: yaw: ") +
                                (c.yaw == YawChannel::kSideslip ? "sideslip" : "faithful") +
                                " steers with a tail, which the vehicle does not have; expected yaw: turn_rate");
  turn_actuator(c.limits);
}

namespace {

constexpr double kGlideAlphaMax = 0.6;   // [rad]: the steady-glide solver's default search range
constexpr double kRefSpeedFloor = 1e-3;  // [m/s]: below this the reference has no horizontal direction
constexpr double kGlideSpeedFloor = 0.01;  // [m/s]: below this the glide-path shift is 0
constexpr double kSteepest = 1.1344640137963142;  // 65 degrees: the steepest glide asked for

// Unit horizontal direction of the reference and its rate (zero where the reference has no
// horizontal motion).
void track_direction(const ReferenceSample& ref, Eigen::Vector2d& t_hat, Eigen::Vector2d& t_hat_dot) {
  const Eigen::Vector2d v_d = ref.P_dot.head<2>(), a_d = ref.P_ddot.head<2>();
  const double n = std::sqrt(v_d.squaredNorm() + kRefSpeedFloor * kRefSpeedFloor);
  t_hat = v_d / n;
  t_hat_dot = (a_d - t_hat * t_hat.dot(a_d)) / n;
}

}  // namespace

BacksteppingController::BacksteppingController(const GliderModel& model, BacksteppingConfig config)
    : model_(model), config_(std::move(config)), steer_(model_, config_.limits) {
  validate(config_);
  gamma_min_ = shallowest_glide_angle(model_.params().hydro, kGlideAlphaMax);
}

void BacksteppingController::reset() {
  filters_ready_ = false;
  r_c_ = v_c_ = 0.0;
  steer_.reset();
  integral_ = IntegralState{};
  last_ = ErrorDynamics{};
}

double BacksteppingController::full_law_delta(const ErrorDynamics& ed, const Eigen::Vector3d& G,
                                              double delta_now) const {
  // Eliminate u1 (row 1) and u2 (row 3) of Eq. (11); row 2 becomes c2 u3^2 + c1 u3 + c0 = 0.
  const auto& F = ed.F;
  const double A0 = G[0] / F(0, 0), A1 = -F(0, 2) / F(0, 0), A2 = -F(0, 3) / F(0, 0);
  const double B0 = (G[2] - F(2, 0) * A0) / F(2, 1);
  const double B1 = (-F(2, 0) * A1 - F(2, 2)) / F(2, 1);
  const double B2 = (-F(2, 0) * A2 - F(2, 3)) / F(2, 1);
  const double c0 = F(1, 0) * A0 + F(1, 1) * B0 - G[1];
  const double c1 = F(1, 0) * A1 + F(1, 1) * B1 + F(1, 2);
  const double c2 = F(1, 0) * A2 + F(1, 1) * B2 + F(1, 3);
  if (std::abs(c2) <= 1e-12 * std::abs(c1)) return -c0 / c1;
  const double disc = c1 * c1 - 4.0 * c2 * c0;
  if (disc < 0.0) return -c1 / (2.0 * c2);
  // Numerically stable pair of roots, then the one nearest the achieved tail angle.
  const double qr = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
  const double r1 = qr / c2;
  const double r2 = qr != 0.0 ? c0 / qr : r1;
  return std::abs(r1 - delta_now) <= std::abs(r2 - delta_now) ? r1 : r2;
}

double BacksteppingController::sideslip_delta(const Vector12& x, const ErrorDynamics& ed,
                                              const ControlContext& ctx) {
  const SideslipYawGains& g = config_.sideslip;
  const Eigen::Vector3d v = x.segment<3>(6);
  const double V = v.norm();
  if (V < g.v_min) {
    filters_ready_ = false;
    return 0.0;
  }
  const double cphi = std::cos(x[kPhi]), sphi = std::sin(x[kPhi]), cth = std::cos(x[kTheta]);
  const double w2 = x[kW2], w3 = x[kW3], v2 = x[kV2];
  const Input& ua = ctx.achieved;
  const Eigen::Vector4d w_a(ua.m0, ua.rp1, ua.delta, ua.delta * ua.delta);

  // Step 1: virtual yaw rate. e_psi_dot = eta_dot - psi_dot, psi_dot = (s_phi w2 + c_phi w3) / c_theta.
  const double psi_dot = (sphi * w2 + cphi * w3) / cth;
  const double eta_dot = ed.zeta[1] + psi_dot;
  const double e_psi = ed.e_a[1];
  const double w3_des = (cth * (eta_dot + g.k_psi * e_psi) - sphi * w2) / cphi;
  if (!filters_ready_) r_c_ = w3_des;
  const double r_c_dot = (w3_des - r_c_) / g.tau_r;
  const double e_r = r_c_ - w3;

  // Step 2: virtual sway velocity. The yaw moment depends on v2 through beta (C_MY^beta).
  // The Eq. (5) split at the actual state (the full law evaluates it there already).
  const InputAffineAccel acc = config_.law == BacksteppingLaw::kFull ? ed.accel : model_.input_affine(x, ctx.achieved);
  const double w3_dot_now = acc.drift[5] + acc.B.row(5).dot(w_a);
  const double v2_dot_now = acc.drift[1] + acc.B.row(1).dot(w_a);
  const double h = 1e-6 * V;
  Vector12 xp = x, xm = x;
  xp[kV2] += h;
  xm[kV2] -= h;
  Vector12 dp, dm;
  model_.derivative(xp, ua, dp);
  model_.derivative(xm, ua, dm);
  const double Lambda = (dp[kW3] - dm[kW3]) / (2.0 * h);  // d(w3_dot)/d(v2)
  if (std::abs(Lambda) < 1e-12) return 0.0;
  const double v2_des = v2 + (r_c_dot + g.k_r * e_r - w3_dot_now) / Lambda;
  if (!filters_ready_) v_c_ = v2_des;
  const double v_c_dot = (v2_des - v_c_) / g.tau_v;
  const double e_v = v_c_ - v2;

  // Step 3: the tail angle that gives the wanted sway acceleration (side force C_Fs^delta).
  const double b2 = acc.B(1, 2) + 2.0 * acc.B(1, 3) * ua.delta;
  double delta = ua.delta;
  if (std::abs(b2) > 1e-12) delta += (v_c_dot + g.k_v * e_v - v2_dot_now) / b2;

  // Advance the command filters over one control period (exact first-order hold).
  r_c_ += (1.0 - std::exp(-ctx.period / g.tau_r)) * (w3_des - r_c_);
  v_c_ += (1.0 - std::exp(-ctx.period / g.tau_v)) * (v2_des - v_c_);
  filters_ready_ = true;
  // At low speed b2 ~ V^2 makes the inversion ask for far more than the tail has; the
  // command is kept within the range the law is told about.
  return clamp_to_range(config_.limits.delta, delta);
}

double BacksteppingController::turn_rate_command(const Vector12& x, const ReferenceSample& ref,
                                               const ErrorDynamics& ed, const ControlContext& ctx) {
  const TurnRateYawGains& g = config_.turn_rate;
  if (x.segment<3>(kV1).norm() < g.v_min) return steer_.centred();
  // Steady yaw rate per rad of the turning actuator at this state (turn_steering.h).
  if (!steer_.update_gain(x, ctx.achieved)) return 0.0;
  const double k_psi = std::min(g.k_psi, x.segment<3>(kV1).norm() / g.heading_distance);

  // Heading error and the rate of the direction aimed at: P_d itself (e_psi of Eq. 6) or the
  // point `lookahead` ahead of it along the reference's horizontal direction, so that a robot
  // slightly ahead of P_d keeps its course and lets the glide path (xi) take up the lead,
  // instead of turning round for a point behind it; shifted across the track by the
  // cross-track integrator, if any.
  const double cth = std::cos(x[kTheta]);
  const double psi_dot = (std::sin(x[kPhi]) * x[kW2] + std::cos(x[kPhi]) * x[kW3]) / cth;
  double e_psi = ed.e_a[1];
  double eta_dot = ed.zeta[1] + psi_dot;
  const double sigma_n = integral_.sigma_n;
  if (g.lookahead > 0.0 || sigma_n != 0.0) {
    Eigen::Vector2d t_hat, t_hat_dot;
    track_direction(ref, t_hat, t_hat_dot);
    const Eigen::Vector2d n_hat(-t_hat[1], t_hat[0]), n_hat_dot(-t_hat_dot[1], t_hat_dot[0]);
    const Eigen::Vector2d water_dir = (rotation_ib(x[kPhi], x[kTheta], x[kPsi]) * x.segment<3>(kV1)).head<2>();
    const Eigen::Vector2d p_dot = water_dir + integral_.current;
    const Eigen::Vector2d e = ref.P.head<2>() + g.lookahead * t_hat + sigma_n * n_hat - x.head<2>();
    const Eigen::Vector2d e_dot = ref.P_dot.head<2>() + g.lookahead * t_hat_dot + sigma_n * n_hat_dot - p_dot;
    const double r2 = e.squaredNorm();
    if (r2 > config_.errors.eps0 * config_.errors.eps0) {
      // With the current observer: the heading whose water-relative velocity, with the observed
      // current, moves over ground towards the aim point (the crab angle, taken at no less than
      // the reference's speed, so that it stays small through a slow turn).
      double crab = 0.0;
      if (config_.current_observer.active()) {
        const Eigen::Vector2d d = e / std::sqrt(r2), n(-d[1], d[0]);
        const double U = std::max(water_dir.norm(), ref.P_dot.head<2>().norm());
        if (U > g.v_min) crab = std::asin(std::clamp(integral_.current.dot(n) / U, -0.5, 0.5));
      }
      e_psi = wrap_angle(std::atan2(e[1], e[0]) - crab - x[kPsi]);
      eta_dot = (e[0] * e_dot[1] - e[1] * e_dot[0]) / r2;
    }
  }
  // The wanted yaw rate, bounded smoothly by the steady rate that tail_budget of the actuator's
  // range holds, and the actuator position of the steady lateral response that gives it.
  return steer_.command(eta_dot + k_psi * e_psi, g.tail_budget, g.tail_filter, ctx.period, ctx.achieved);
}

Input BacksteppingController::compute(const State& x, const ReferenceSample& ref, double /*t*/,
                                      const ControlContext& ctx) {
  const bool simplified = config_.law == BacksteppingLaw::kSimplified;
  ErrorDynamicsOptions options;
  options.assume_level = simplified;
  options.drop_eta_ddot = simplified;
  const IntegralGains& ig = config_.integral;
  // Glide-path scheduling shifts the pitch reference (held constant over the differentiation:
  // it moves with the along-track error, which is slow; docs/control.md).
  if (config_.current_observer.active()) observe_current(x.x, ctx.period);
  ReferenceSample r = ref;
  if (config_.glide_path.active()) {
    govern_depth(x.x, ref, ctx.period);
    r.P[2] += integral_.depth_offset;
    r.P_dot[2] += integral_.depth_offset_rate;
    r.P[3] += glide_path_offset(x.x, r);
  }
  last_ = error_dynamics(model_, x.x, r, config_.errors, options, ctx.achieved);
  const ErrorDynamics& ed = last_;
  const BacksteppingGains& k = config_.gains;
  const auto& F = ed.F;

  // Gamma_i of Eq. (11): the wanted zeta_dot minus the drift (and the depth integrator).
  const Eigen::Vector3d Gamma(-ed.f5[0] - k.k1 * ed.zeta[0] - k.k_z * ed.e_a[0] - ig.depth * integral_.sigma_z,
                              -ed.f5[1] - k.k2 * ed.zeta[1] - k.k_psi * ed.e_a[1],
                              -ed.f5[2] - k.k3 * ed.zeta[2] - k.k_xi * ed.e_a[2]);

  double delta_cmd = 0.0, gamma_cmd = 0.0;
  if (config_.yaw == YawChannel::kSideslip) {
    delta_cmd = sideslip_delta(x.x, ed, ctx);
  } else if (config_.yaw == YawChannel::kTurnRate) {
    (steer_.actuator() == TurnActuator::kTail ? delta_cmd : gamma_cmd) = turn_rate_command(x.x, r, ed, ctx);
  } else if (simplified) {
    delta_cmd = Gamma[1] / F(1, 2);  // Eq. (19)
  } else {
    delta_cmd = full_law_delta(ed, Gamma, ctx.achieved.delta);
  }

  // m0 and rp1 from rows 1 and 3 with the inputs that will actually act.
  const ActuatorLimits& lim = config_.limits;
  if (!std::isfinite(delta_cmd)) delta_cmd = ctx.achieved.delta;  // bounded_command finishes the job
  const double delta_eff = channel_step(lim.delta, ctx.achieved.delta, delta_cmd, ctx.period);
  const double m0_cmd = (Gamma[0] - F(0, 2) * delta_eff - F(0, 3) * delta_eff * delta_eff) / F(0, 0);
  double rp1_cmd = 0.0;
  if (simplified) {
    rp1_cmd = Gamma[2] / F(2, 1);  // Eq. (19)
  } else {
    const double m0_eff = channel_step(lim.m0, ctx.achieved.m0, m0_cmd, ctx.period);
    rp1_cmd = (Gamma[2] - F(2, 0) * m0_eff - F(2, 2) * delta_eff - F(2, 3) * delta_eff * delta_eff) / F(2, 1);
  }
  const Input cmd = bounded_command({m0_cmd, rp1_cmd, delta_cmd, gamma_cmd}, ctx.achieved, lim);
  if (ig.active() || config_.glide_path.k_i > 0.0) advance_integrators(x.x, ref, ed, cmd, ctx);
  // A state far outside the law's domain can leave a filter or an integrator non-finite; it
  // starts afresh rather than poisoning every later command.
  if (!(std::isfinite(r_c_) && std::isfinite(v_c_))) {
    filters_ready_ = false;
    r_c_ = v_c_ = 0.0;
  }
  steer_.drop_if_non_finite();
  if (!(std::isfinite(integral_.sigma_z) && std::isfinite(integral_.sigma_n) && std::isfinite(integral_.sigma_t) &&
        std::isfinite(integral_.pitch_offset) && std::isfinite(integral_.depth_offset)))
    integral_ = IntegralState{};
  return cmd;
}

double BacksteppingController::speed_ratio(const Vector12& x, const ReferenceSample& ref) const {
  const GlidePathGains& gp = config_.glide_path;
  Eigen::Vector2d t_hat, t_hat_dot;
  track_direction(ref, t_hat, t_hat_dot);
  const double e_t = (ref.P.head<2>() - x.head<2>()).dot(t_hat);
  // The water-relative speed along the track that gives the reference's ground speed.
  const double u_ref = ref.P_dot.head<2>().norm();
  const double feedforward = u_ref > kRefSpeedFloor ? -integral_.current.dot(t_hat) / u_ref : 0.0;
  return std::clamp(gp.k_t * e_t + integral_.sigma_t + feedforward, -gp.max_ratio, gp.max_ratio);
}

void BacksteppingController::observe_current(const Vector12& x, double dt) {
  IntegralState& s = integral_;
  CurrentEstimate e{s.current, s.last_position, s.last_period};
  glidetrack::observe_current(config_.current_observer.time_constant, config_.current_observer.max_speed, x, dt, e);
  s.current = e.current;
  s.last_position = e.last_position;
  s.last_period = e.last_period;
}

void BacksteppingController::govern_depth(const Vector12& x, const ReferenceSample& ref, double dt) {
  const GlidePathGains& gp = config_.glide_path;
  IntegralState& s = integral_;
  const double u_ref = ref.P_dot.head<2>().norm();
  const double w_ref = ref.P_dot[2];
  const double ratio = speed_ratio(x, ref);
  if (!(gp.depth_allowance > 0.0 && dt > 0.0 && u_ref > kRefSpeedFloor && std::isfinite(w_ref) &&
        std::isfinite(ratio))) {
    s.depth_offset_rate = 0.0;
    return;
  }
  if (std::abs(w_ref) > 1e-6) s.sink_sign = w_ref > 0.0 ? 1.0 : -1.0;
  // The sink rate at which the wanted horizontal speed is the model's shallowest glide.
  const double w_need = u_ref * (1.0 + ratio) * std::tan(gamma_min_);
  const double extra = s.sink_sign * std::max(0.0, w_need - std::abs(w_ref));
  const double lowest = std::max(-gp.depth_allowance, std::min(0.0, gp.min_depth - ref.P[2]));
  const double next =
      std::clamp(s.depth_offset + (extra - s.depth_offset / gp.depth_return) * dt, lowest, gp.depth_allowance);
  s.depth_offset_rate = (next - s.depth_offset) / dt;
  s.depth_offset = next;
}

double BacksteppingController::glide_path_offset(const Vector12& x, const ReferenceSample& ref) {
  const GlidePathGains& gp = config_.glide_path;
  const double u_ref = ref.P_dot.head<2>().norm();
  const double w_ref = ref.P_dot[2];  // sink rate [m/s], > 0 descending
  integral_.pitch_offset = 0.0;
  if (!(u_ref > kRefSpeedFloor && std::isfinite(w_ref))) return 0.0;
  const double ratio = speed_ratio(x, ref);
  if (!std::isfinite(ratio)) return 0.0;
  // Glide angles (< 0 descending) of the reference and of the wanted glide, kept between the
  // model's shallowest glide (with margin) and 65 degrees: steeper glides leave the pitch too
  // little room below the Euler-angle limit once xi adds its share.
  const double g_lo = std::min(gamma_min_ * (1.0 + gp.fold_margin), kSteepest);
  auto held = [&](double u) {
    const double g = std::atan2(-w_ref, u);
    const double m = std::clamp(std::abs(g), g_lo, kSteepest);
    return g < 0.0 ? -m : m;
  };
  const double g_ref = held(u_ref), g_want = held(u_ref * (1.0 + ratio));
  const HydroCoefficients& c = model_.params().hydro;
  const double a_ref = steady_glide_alpha(c, g_ref, kGlideAlphaMax);
  const double a_want = steady_glide_alpha(c, g_want, kGlideAlphaMax);
  if (!(std::isfinite(a_ref) && std::isfinite(a_want))) return 0.0;
  // The steady-glide map means nothing to a glider too slow to glide (through a turn at the
  // bottom or top of a yo-yo): there the shift fades out, from its full value at 2 cm/s to 0 at
  // 1 cm/s, and the law tracks the paper's theta_d.
  const double fade = std::clamp((x.segment<3>(kV1).norm() - kGlideSpeedFloor) / kGlideSpeedFloor, 0.0, 1.0);
  integral_.pitch_offset = fade * ((g_want + a_want) - (g_ref + a_ref));
  return integral_.pitch_offset;
}

void BacksteppingController::advance_integrators(const Vector12& x, const ReferenceSample& ref, const ErrorDynamics& ed,
                                                 const Input& cmd, const ControlContext& ctx) {
  const IntegralGains& ig = config_.integral;
  if (!(x.segment<3>(kV1).norm() >= ig.v_min)) return;  // no glide, no authority: hold
  const double dt = ctx.period;
  // Depth: conditional integration, so a saturated pump does not wind the integrator up
  // (m0 > 0 sinks: more depth wanted asks for a larger m0).
  const ChannelLimits& m0 = config_.limits.m0;
  const double e_z = ed.e_a[0];
  if (ig.depth > 0.0 && !((cmd.m0 >= m0.max && e_z > 0.0) || (cmd.m0 <= m0.min && e_z < 0.0)))
    integral_.sigma_z = std::clamp(integral_.sigma_z + e_z * dt, -ig.depth_max, ig.depth_max);
  // Along and across the reference's horizontal direction.
  Eigen::Vector2d t_hat, t_hat_dot;
  track_direction(ref, t_hat, t_hat_dot);
  const Eigen::Vector2d e = ref.P.head<2>() - x.head<2>();
  const double e_t = e.dot(t_hat);
  const double e_n = e[1] * t_hat[0] - e[0] * t_hat[1];
  const GlidePathGains& gp = config_.glide_path;
  if (gp.k_i > 0.0)
    integral_.sigma_t = std::clamp(integral_.sigma_t + gp.k_i * e_t * dt, -gp.max_ratio, gp.max_ratio);
  if (ig.cross_track > 0.0)
    integral_.sigma_n = std::clamp(integral_.sigma_n + ig.cross_track * e_n * dt, -ig.cross_max, ig.cross_max);
}

}  // namespace glidetrack
