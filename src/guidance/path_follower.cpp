// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/guidance/path_follower.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "glidetrack/util/constants.h"
#include "glidetrack/util/format.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/util/constants.h"

namespace glidetrack {

const char* to_string(GuidanceLaw law) {
  switch (law) {
    case GuidanceLaw::kAlos: return "alos";
    case GuidanceLaw::kIlos: return "ilos";
    case GuidanceLaw::kBackstepping: return "backstepping";
    case GuidanceLaw::kPathParameter: return "path_parameter";
    case GuidanceLaw::kTracking: return "tracking";
  }
  return "?";
}

namespace {

constexpr double kGlideAlphaMax = 0.6;            // [rad]: the steady-glide solver's search range
constexpr double kGlideFoldMargin = 0.3;          // glides stay this share steeper than the shallowest
constexpr double kSteepestGlide = 1.1344640137963142;  // 65 degrees

SteadyGlide glide_or_throw(const GliderModel& model, double glide_angle, double speed, const ActuatorLimits& limits,
                           const std::string& where) {
  const SteadyGlideResult r = inverse_steady_glide(model, glide_angle, speed);
  const std::string what = where + ": the " + (glide_angle < 0.0 ? "descending" : "climbing") + " glide at " +
                           significant(std::abs(glide_angle) / kRadPerDeg, 4, kInMessage) + " deg and " +
                           significant(speed, 4, kInMessage) + " m/s";
  if (!r) throw std::invalid_argument(what + " does not exist: " + r.reason);
  if (const std::string out = check_within_limits(*r.glide, limits); !out.empty())
    throw std::invalid_argument(what + " needs " + out);
  return *r.glide;
}

}  // namespace

GlideBounds glide_bounds(const GliderModel& model) {
  GlideBounds b;
  b.shallowest = (1.0 + kGlideFoldMargin) * shallowest_glide_angle(model.params().hydro, kGlideAlphaMax);
  b.steepest = kSteepestGlide;
  return b;
}

GlideSchedule::GlideSchedule(const GliderModel& model, const MissionPath& path, const ActuatorLimits& limits)
    : path_(&path) {
  const Mission& m = path.mission();
  std::array<SteadyGlide, 2> yoyo{};
  const bool band = m.depth == MissionDepth::kYoyo || path.has_loiter();
  if (band)
    yoyo = {glide_or_throw(model, -m.glide_angle, m.speed, limits, "the yo-yo"),
            glide_or_throw(model, m.glide_angle, m.speed, limits, "the yo-yo")};
  for (int k = 0; k < path.legs(); ++k) {
    if (m.depth == MissionDepth::kYoyo) {
      glides_.push_back(yoyo);
      continue;
    }
    // A 3-D leg is one glide at the leg's own angle.
    const double L = path.waypoint_s(k + 1) - path.waypoint_s(k);
    const double angle = -std::atan((m.waypoints[k + 1][2] - m.waypoints[k][2]) / L);  // > 0 climbing
    const SteadyGlide g = glide_or_throw(model, angle, m.speed, limits, "leg " + std::to_string(k));
    glides_.push_back({g, g});
  }
  glides_.push_back(band ? yoyo : glides_.back());
}

const SteadyGlide& GlideSchedule::at(const PathErrors& e) const { return at(e.leg, glide_sense(e.pi_v)); }

const SteadyGlide& GlideSchedule::at(int leg, int sense) const {
  return glides_[std::clamp(leg, 0, static_cast<int>(glides_.size()) - 1)][sense];
}

const SteadyGlide& GlideSchedule::at_s(double s, double u) const {
  const MissionPath& p = *path_;
  int leg = p.legs();
  if (!(s >= p.length() && p.has_loiter())) {
    leg = 0;
    while (leg + 1 < p.legs() && s >= p.waypoint_s(leg + 1)) ++leg;
  }
  return glides_[leg][p.depth_slope(u) > 0.0 ? 0 : 1];
}

PathFollower::PathFollower(const GliderModel& model, const MissionPath& path, const PathFollowerConfig& config,
                           const ActuatorLimits& limits)
    : path_(path),
      config_(config),
      limits_(limits),
      glides_(model, path, limits),
      tracker_(path),
      bounds_(glide_bounds(model)),
      alos_(config.los, glides_.descending().alpha, glides_.climbing().alpha, bounds_),
      ilos_(config.los, bounds_),
      psi_filter_(config.filter),
      theta_filter_(config.filter) {
  if (const std::string problem = check_params(config_.los); !problem.empty())
    throw std::invalid_argument("guidance " + config_.name + ": " + problem);
  if (const std::string problem = check_params(config_.course); !problem.empty())
    throw std::invalid_argument("guidance " + config_.name + ": " + problem);
  if (config_.law == GuidanceLaw::kAlos || config_.law == GuidanceLaw::kIlos ||
      config_.law == GuidanceLaw::kBackstepping) {
    autopilot_.emplace(model, limits, config_.autopilot);
  } else {
    config_.controller.limits = limits;
    tracker_law_.emplace(model, config_.controller);
  }
}

void PathFollower::reset(const Vector12& x0) {
  tracker_.reset();
  alos_.reset();
  ilos_.reset();
  psi_filter_.reset(x0[kPsi]);
  theta_filter_.reset(x0[kTheta]);
  if (autopilot_) autopilot_->reset();
  if (tracker_law_) tracker_law_->reset();
  s_ref_ = 0.0;
  started_ = false;
  status_ = FollowerStatus{};
  current_ = CurrentEstimate{};
  sense_ = GlideSenseSwitch{};
}

Input PathFollower::course_law(const Vector12& x, const PathErrors& straight, const ControlContext& ctx) {
  const CourseGains& g = config_.course;
  // The horizontal errors on the path with rounded corners; the vertical ones are the path's.
  const PathErrors e = path_.rounded(x.head<3>(), straight, g.turn_radius);
  observe_current(g.current_time_constant, g.current_max, x, ctx.period, current_);
  const Eigen::Vector3d v_I = rotation_ib(x[kPhi], x[kTheta], x[kPsi]) * x.segment<3>(kV1);
  const Eigen::Vector2d ground = v_I.head<2>() + current_.current;
  const double U = ground.norm();
  const double chi = U > config_.autopilot.v_min ? std::atan2(ground[1], ground[0]) : x[kPsi];
  // Horizontal: the course chi_d of the LOS virtual control, and the yaw rate that makes
  // V = y^2 / 2 + Delta^2 z^2 / 2 decrease (docs/guidance.md).
  const double D = g.delta_h, y = e.cross;
  const double y_dot = U * std::sin(chi - e.pi_h);
  const double s_dot = U * std::cos(chi - e.pi_h);
  const double chi_d = e.pi_h - std::atan(y / D);
  const double chi_d_dot = e.curvature * s_dot - D * y_dot / (D * D + y * y);
  const double z = wrap_angle(chi - chi_d);
  const double yaw_rate = chi_d_dot - g.k_course * std::sin(z) - U * y * std::cos(chi_d - e.pi_h) / (D * D);
  // Vertical: the flight path relative to the water, gamma = theta - alpha, asked to follow the
  // LOS angle gamma_d; alpha is the body velocity's angle of attack, within alpha_band of the
  // steady glide's (the model's where the glider is slower than half its glide, through an
  // inflection: there alpha swings through large angles and would feed back into the pitch).
  const double Dv = g.delta_v, ze = e.vertical * std::cos(e.pi_v);
  const double gamma_los = e.pi_v + std::atan(ze / Dv);
  const int sense = sense_.update(gamma_los, g.inflection_margin);
  const double gamma_d = bounds_.bound(gamma_los, sense);
  const SteadyGlide& glide = glides_.at(e.leg, sense);
  const double alpha_measured = std::atan2(x[kV3], x[kV1]);
  const double alpha = x.segment<3>(kV1).norm() >= 0.5 * glide.V
                           ? glide.alpha + std::clamp(alpha_measured - glide.alpha, -g.alpha_band, g.alpha_band)
                           : glide.alpha;
  const double profile_rate = path_.depth_slope(e.profile) * U;  // dz_p/dt along the distance flown
  const double ze_dot = (v_I[2] - profile_rate) * std::cos(e.pi_v);
  AttitudeCommand& c = status_.command;
  c.psi = chi_d;
  c.r = yaw_rate;
  c.theta = gamma_d + alpha;
  c.q = gamma_d == gamma_los ? -Dv * ze_dot / (Dv * Dv + ze * ze) : 0.0;
  c.m0 = glide.m0;
  c.rp1 = glide.rp1;
  status_.los.sense = sense;
  status_.estimate_h = wrap_angle(chi - x[kPsi]);
  status_.estimate_v = alpha;
  return autopilot_->compute_with_yaw_rate(x, yaw_rate, c, ctx);
}

ReferenceSample PathFollower::reference(double s, double u, double s_dot, double s_ddot) const {
  ReferenceSample r;
  const double a = path_.azimuth(s);
  const Eigen::Vector2d t(std::cos(a), std::sin(a)), n(-std::sin(a), std::cos(a));
  const double kappa = s >= path_.length() && path_.has_loiter() ? 1.0 / path_.mission().loiter_radius : 0.0;
  const double slope = path_.depth_slope(u);
  r.P << path_.point(s), path_.depth(u), glides_.at_s(s, u).theta;
  r.P_dot << t * s_dot, slope * s_dot, 0.0;
  r.P_ddot << t * s_ddot + kappa * s_dot * s_dot * n, slope * s_ddot, 0.0;
  return r;
}

Input PathFollower::compute(const Vector12& x, double t, const ControlContext& ctx) {
  const PathErrors& e = tracker_.update(t, x.head<3>());
  status_.errors = e;
  const double dt = ctx.period;
  if (config_.law == GuidanceLaw::kBackstepping) return course_law(x, e, ctx);
  if (autopilot_) {
    if (!started_) {
      psi_filter_.reset(x[kPsi]);
      theta_filter_.reset(x[kTheta]);
    }
    started_ = true;
    const bool adaptive = config_.law == GuidanceLaw::kAlos;
    status_.los = adaptive ? alos_.update(e, dt) : ilos_.update(e, dt);
    const int sense = status_.los.sense;
    status_.estimate_h = adaptive ? alos_.beta_hat() : ilos_.y_int();
    status_.estimate_v = adaptive ? alos_.alpha_hat(sense) : ilos_.z_int(sense);
    psi_filter_.update(status_.los.psi, dt);
    theta_filter_.update(status_.los.theta, dt);
    AttitudeCommand& c = status_.command;
    c.psi = psi_filter_.angle();
    c.r = psi_filter_.rate();
    c.theta = theta_filter_.angle();
    c.q = theta_filter_.rate();
    c.m0 = glides_.at(e.leg, sense).m0;
    c.rp1 = glides_.at(e.leg, sense).rp1;
    return autopilot_->compute(x, c, ctx);
  }
  if (!started_) s_ref_ = e.s;
  started_ = true;
  const double u_ref = path_.profile(s_ref_, tracker_.flown(), e.s);
  const SteadyGlide& g = glides_.at_s(s_ref_, u_ref);
  const double U = g.V * std::cos(g.glide_angle);
  double s_dot = U, s_ddot = 0.0;
  if (config_.law == GuidanceLaw::kPathParameter) {
    const double L = config_.speed.distance, d = std::tanh((s_ref_ - e.s) / L);
    s_dot = U * (1.0 - d);
    const Eigen::Vector3d v_I = rotation_ib(x[kPhi], x[kTheta], x[kPsi]) * x.segment<3>(kV1);
    const double s_dot_vehicle = v_I[0] * std::cos(e.pi_h) + v_I[1] * std::sin(e.pi_h);
    s_ddot = -U * (1.0 - d * d) * (s_dot - s_dot_vehicle) / L;
  }
  status_.s_ref = s_ref_;
  status_.s_ref_rate = s_dot;
  status_.reference = reference(s_ref_, u_ref, s_dot, s_ddot);
  State state;
  state.x = x;
  const Input u = tracker_law_->compute(state, status_.reference, t, ctx);
  s_ref_ += s_dot * dt;
  return u;
}

}  // namespace glidetrack
