// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/guidance/mission.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "glidetrack/util/constants.h"
#include "glidetrack/util/format.h"
#include "glidetrack/model/kinematics.h"

namespace glidetrack {

namespace {

constexpr double kMinLeg = 1e-6;  // [m]

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument("mission: " + what); }

bool yoyo_band_valid(const Mission& m) {
  return std::isfinite(m.depth_min) && std::isfinite(m.depth_max) && m.depth_min >= 0.0 && m.depth_max > m.depth_min &&
         std::isfinite(m.glide_angle) && m.glide_angle > 0.0 && m.glide_angle < 0.5 * kPi;
}

// A triangle wave from depth z0 (clamped into [lo, hi]), descending first at slope m, at path
// distance u >= 0 from its start; its slope dz/du in *slope.
double triangle(double lo, double hi, double m, double z0, double u, double* slope) {
  const double h = hi - lo, half = h / m, period = 2.0 * half;
  const double phase = (std::clamp(z0, lo, hi) - lo) / m;
  double w = std::fmod(std::max(u, 0.0) + phase, period);
  if (w < 0.0) w += period;
  if (w < half) {
    if (slope) *slope = m;
    return lo + m * w;
  }
  if (slope) *slope = -m;
  return hi - m * (w - half);
}

}  // namespace

void validate(const Mission& m) {
  const int n = static_cast<int>(m.waypoints.size());
  if (n < 2) bad("expected at least 2 waypoints, got " + std::to_string(n));
  for (int i = 0; i < n; ++i)
    if (!m.waypoints[i].allFinite()) bad("waypoint " + std::to_string(i) + " is not finite");
  if (!(std::isfinite(m.speed) && m.speed > 0.0)) bad("expected a speed > 0, got " + shortest_decimal(m.speed));
  if (!(std::isfinite(m.switch_radius) && m.switch_radius > 0.0))
    bad("expected a switch radius > 0, got " + shortest_decimal(m.switch_radius));
  for (int i = 0; i + 1 < n; ++i) {
    const double L = (m.waypoints[i + 1] - m.waypoints[i]).head<2>().norm();
    if (!(L > kMinLeg)) bad("leg " + std::to_string(i) + " has no horizontal length");
    if (!(L > m.switch_radius))
      bad("leg " + std::to_string(i) + " is " + shortest_decimal(L) + " m long, not longer than the switch radius " +
          shortest_decimal(m.switch_radius) + " m");
  }
  if (m.depth == MissionDepth::kYoyo && !yoyo_band_valid(m))
    bad("a yo-yo needs 0 <= depth_min < depth_max and a glide angle in (0, pi/2)");
  if (m.depth == MissionDepth::kWaypoints)
    for (int i = 0; i < n; ++i)
      if (m.waypoints[i][2] < 0.0) bad("waypoint " + std::to_string(i) + " is above the surface (z < 0)");
  if (!(std::isfinite(m.loiter_radius) && m.loiter_radius >= 0.0))
    bad("expected a loiter radius >= 0, got " + shortest_decimal(m.loiter_radius));
  if (!(std::isfinite(m.loiter_duration) && m.loiter_duration >= 0.0))
    bad("expected a loiter duration >= 0, got " + shortest_decimal(m.loiter_duration));
  if (m.loiter_radius > 0.0 && m.depth == MissionDepth::kWaypoints && !yoyo_band_valid(m))
    bad("a loiter after 3-D waypoints yo-yos in the depth band: expected depth_min < depth_max and a glide angle");
  if (!(std::isfinite(m.time_limit) && m.time_limit > 0.0))
    bad("expected a time limit > 0, got " + shortest_decimal(m.time_limit));
  if (!(std::isfinite(m.progress_window) && m.progress_window >= 0.0))
    bad("expected a progress window >= 0, got " + shortest_decimal(m.progress_window));
}

MissionPath::MissionPath(const Mission& mission, double start_z) : mission_(mission), start_z_(start_z) {
  validate(mission_);
  const auto& w = mission_.waypoints;
  leg_start_.push_back(0.0);
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const Eigen::Vector2d d = (w[i + 1] - w[i]).head<2>();
    leg_start_.push_back(leg_start_.back() + d.norm());
    azimuth_.push_back(std::atan2(d[1], d[0]));
  }
  const double a = azimuth_.back();
  centre_ = w.back().head<2>() + mission_.loiter_radius * Eigen::Vector2d(-std::sin(a), std::cos(a));
  loiter_z_ = mission_.depth == MissionDepth::kYoyo ? depth(length()) : w.back()[2];
}

double MissionPath::total_length() const {
  return length() + (has_loiter() ? mission_.loiter_duration * mission_.speed : 0.0);
}

Eigen::Vector2d MissionPath::point(double s) const {
  const auto& w = mission_.waypoints;
  const int n = legs();
  if (s >= length() && has_loiter()) {
    const double R = mission_.loiter_radius, a = azimuth_.back() - 0.5 * kPi + (s - length()) / R;
    return centre_ + R * Eigen::Vector2d(std::cos(a), std::sin(a));
  }
  int k = static_cast<int>(std::upper_bound(leg_start_.begin(), leg_start_.end(), s) - leg_start_.begin()) - 1;
  k = std::clamp(k, 0, n - 1);
  const Eigen::Vector2d t(std::cos(azimuth_[k]), std::sin(azimuth_[k]));
  return w[k].head<2>() + (s - leg_start_[k]) * t;
}

double MissionPath::azimuth(double s) const {
  if (s >= length() && has_loiter()) return wrap_angle(azimuth_.back() + (s - length()) / mission_.loiter_radius);
  int k = static_cast<int>(std::upper_bound(leg_start_.begin(), leg_start_.end(), s) - leg_start_.begin()) - 1;
  return azimuth_[std::clamp(k, 0, legs() - 1)];
}

double MissionPath::depth(double s) const {
  double slope = 0.0;
  if (mission_.depth == MissionDepth::kYoyo)
    return triangle(mission_.depth_min, mission_.depth_max, std::tan(mission_.glide_angle), start_z_, s, &slope);
  if (s >= length() && has_loiter())
    return triangle(mission_.depth_min, mission_.depth_max, std::tan(mission_.glide_angle), loiter_z_, s - length(),
                    &slope);
  const auto& w = mission_.waypoints;
  int k = static_cast<int>(std::upper_bound(leg_start_.begin(), leg_start_.end(), s) - leg_start_.begin()) - 1;
  k = std::clamp(k, 0, legs() - 1);
  const double u = std::clamp((s - leg_start_[k]) / (leg_start_[k + 1] - leg_start_[k]), 0.0, 1.0);
  return w[k][2] + u * (w[k + 1][2] - w[k][2]);
}

double MissionPath::depth_slope(double s) const {
  double slope = 0.0;
  if (mission_.depth == MissionDepth::kYoyo) {
    triangle(mission_.depth_min, mission_.depth_max, std::tan(mission_.glide_angle), start_z_, s, &slope);
    return slope;
  }
  if (s >= length() && has_loiter()) {
    triangle(mission_.depth_min, mission_.depth_max, std::tan(mission_.glide_angle), loiter_z_, s - length(), &slope);
    return slope;
  }
  const auto& w = mission_.waypoints;
  int k = static_cast<int>(std::upper_bound(leg_start_.begin(), leg_start_.end(), s) - leg_start_.begin()) - 1;
  k = std::clamp(k, 0, legs() - 1);
  return (w[k + 1][2] - w[k][2]) / (leg_start_[k + 1] - leg_start_[k]);
}

double MissionPath::profile(double s, double flown, double s_vehicle) const {
  return mission_.depth == MissionDepth::kYoyo ? flown + (s - s_vehicle) : s;
}

PathErrors MissionPath::errors(const Eigen::Vector3d& p, int leg, int laps, double flown) const {
  PathErrors e;
  e.leg = std::clamp(leg, 0, legs());
  if (e.leg < legs() || !has_loiter()) {
    const int k = std::min(e.leg, legs() - 1);  // past the last waypoint: its leg, extended
    const double a = azimuth_[k];
    const Eigen::Vector2d d = p.head<2>() - mission_.waypoints[k].head<2>();
    e.along = std::cos(a) * d[0] + std::sin(a) * d[1];
    e.cross = -std::sin(a) * d[0] + std::cos(a) * d[1];
    e.pi_h = a;
    e.s = leg_start_[k] + e.along;
  } else {
    // On the loiter circle, turning to starboard: the centre lies to starboard of the path.
    const double R = mission_.loiter_radius;
    const Eigen::Vector2d d = p.head<2>() - centre_;
    const double r = d.norm();
    const double angle = r > 0.0 ? std::atan2(d[1], d[0]) : azimuth_.back() - 0.5 * kPi;
    e.pi_h = wrap_angle(angle + 0.5 * kPi);
    e.cross = R - r;
    e.curvature = 1.0 / R;
    // The angle turned since the last waypoint: in [0, 2 pi) on the lap `laps`.
    double turned = std::fmod(angle - (azimuth_.back() - 0.5 * kPi), 2.0 * kPi);
    if (turned < 0.0) turned += 2.0 * kPi;
    e.along = R * (turned + 2.0 * kPi * laps);
    e.s = length() + e.along;
  }
  e.profile = profile(e.s, flown, e.s);
  const double slope = depth_slope(e.profile);
  e.vertical = p[2] - depth(e.profile);
  e.pi_v = -std::atan(slope);
  return e;
}

PathErrors MissionPath::rounded(const Eigen::Vector3d& p, const PathErrors& e, double radius) const {
  if (!(radius > 0.0) || e.leg >= legs()) return e;
  const int k = e.leg;
  // The corner at the end of leg k (waypoint k + 1) and the one at its start (waypoint k).
  auto corner = [&](int w, double& rho, double& d, double& phi) {
    if (w <= 0 || w >= legs()) return false;  // the first and the last waypoint have no corner
    phi = wrap_angle(azimuth_[w] - azimuth_[w - 1]);
    if (std::abs(phi) < 1e-6) return false;
    const double half_min = 0.5 * std::min(leg_start_[w] - leg_start_[w - 1], leg_start_[w + 1] - leg_start_[w]);
    // The arc passes rho (1 / cos(phi / 2) - 1) from the waypoint: within 0.8 of the switch
    // radius, so that the vehicle on it still reaches the waypoint.
    rho = std::min(radius, 0.8 * mission_.switch_radius / (1.0 / std::cos(0.5 * std::abs(phi)) - 1.0));
    d = rho * std::tan(0.5 * std::abs(phi));
    if (d > half_min) {
      d = half_min;
      rho = d / std::tan(0.5 * std::abs(phi));
    }
    return true;
  };
  const double length_k = leg_start_[k + 1] - leg_start_[k];
  double rho = 0.0, d = 0.0, phi = 0.0;
  int w = -1;
  if (corner(k + 1, rho, d, phi) && e.along > length_k - d) w = k + 1;
  else if (corner(k, rho, d, phi) && e.along < d) w = k;
  if (w < 0) return e;
  // The arc from the point d before waypoint w on leg w - 1 to the point d after it on leg w;
  // its centre lies rho to the side the path turns.
  const double a0 = azimuth_[w - 1], side = phi > 0.0 ? 1.0 : -1.0;
  const Eigen::Vector2d start = mission_.waypoints[w].head<2>() - d * Eigen::Vector2d(std::cos(a0), std::sin(a0));
  const Eigen::Vector2d centre = start + side * rho * Eigen::Vector2d(-std::sin(a0), std::cos(a0));
  const Eigen::Vector2d r = p.head<2>() - centre;
  const double dist = r.norm();
  if (!(dist > 0.0)) return e;
  PathErrors out = e;
  const double bearing = std::atan2(r[1], r[0]);
  // The tangent turns with the path: to starboard (side > 0) the centre is to starboard.
  out.pi_h = wrap_angle(bearing + side * 0.5 * kPi);
  out.cross = side * (rho - dist);
  out.curvature = side / rho;
  // Beyond the arc's ends the straight leg is nearer: keep the arc within its angle.
  const double turned = wrap_angle(out.pi_h - a0) * side;
  if (turned < 0.0 || turned > std::abs(phi)) return e;
  return out;
}

MissionTracker::MissionTracker(const MissionPath& path) : path_(&path) { reset(); }

void MissionTracker::reset() {
  leg_ = 0;
  reached_ = passed_ = 0;
  closest_.assign(path_->mission().waypoints.size(), std::numeric_limits<double>::infinity());
  t_last_ = -1.0;
  done_ = switched_ = false;
  errors_ = PathErrors{};
  laps_ = 0;
  s_last_ = 0.0;
  flown_ = 0.0;
  started_ = false;
}

const PathErrors& MissionTracker::update(double t, const Eigen::Vector3d& p) {
  const MissionPath& path = *path_;
  const Mission& m = path.mission();
  switched_ = false;
  if (started_) flown_ += (p.head<2>() - last_p_).norm();
  started_ = true;
  last_p_ = p.head<2>();
  errors_ = path.errors(p, leg_, laps_, flown_);
  // On the loiter circle, count the laps so that s runs on round it, continuous with the last
  // leg's: a vehicle that switches within the radius before the last waypoint is a little
  // short of the circle's start, on lap -1.
  auto count_laps = [&] {
    if (!(leg_ == path.legs() && path.has_loiter())) return;
    const double lap = 2.0 * kPi * m.loiter_radius;
    if (errors_.s < s_last_ - 0.5 * lap) errors_ = path.errors(p, leg_, ++laps_, flown_);
    else if (errors_.s > s_last_ + 0.5 * lap) errors_ = path.errors(p, leg_, --laps_, flown_);
  };
  count_laps();
  if (leg_ < path.legs()) {
    const int next = leg_ + 1;
    const double d = (p.head<2>() - m.waypoints[next].head<2>()).norm();
    closest_[next] = std::min(closest_[next], d);
    const double leg_length = path.waypoint_s(next) - path.waypoint_s(leg_);
    const bool inside = m.switching == SwitchRule::kRadius && d < m.switch_radius;
    if (inside || errors_.along >= leg_length) {
      (closest_[next] < m.switch_radius ? reached_ : passed_) += 1;
      leg_ = next;
      switched_ = true;
      if (leg_ == path.legs()) {
        t_last_ = t;
        done_ = !path.has_loiter() || m.loiter_duration <= 0.0;
      }
      errors_ = path.errors(p, leg_, laps_, flown_);
      count_laps();
    }
  } else if (!done_ && t - t_last_ >= m.loiter_duration) {
    done_ = true;
  }
  s_last_ = errors_.s;
  return errors_;
}

}  // namespace glidetrack
