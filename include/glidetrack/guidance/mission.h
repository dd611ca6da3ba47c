// SPDX-License-Identifier: BSD-3-Clause
// A mission as gliders fly it (docs/guidance.md): waypoints and a depth profile, with no clock.
//
// The path is a horizontal polyline through the waypoints, legs 0..n-2 from waypoint i to
// i + 1, then, with a loiter, the circle of the loiter radius that leaves the last waypoint
// tangent to the last leg and turns to starboard. s is the horizontal distance along it [m],
// from the first waypoint. Its depth z_p(s) is one of
//   - a yo-yo: a triangle wave at the glide angle between the band's minimum and maximum
//     depths, from the start depth (clamped into the band), descending first, in the
//     horizontal distance the vehicle has flown over ground (not in s: a glider held off its
//     track by a current still dives and climbs through the whole band, as a field glider
//     does, instead of yo-yoing about the depth of a point it makes no progress past);
//   - the waypoints' own depths: z_p linear in s along each leg (3-D waypoints); a loiter then
//     yo-yos in the band, from the last waypoint's depth.
// Errors (Fossen 2021, Sec. 12.4; MSS ALOS3D): for leg k at azimuth pi_h, the along-track
// x_e and cross-track y_e of the position p are [x_e, y_e] = R(pi_h)^T (p - p_k), y_e > 0 to
// starboard of the leg; on the loiter circle y_e = R - |p - c|. The vertical-track error is
// e_v = z - z_p(s) (> 0 below the path), at the path's elevation pi_v = -atan(dz_p/ds) (> 0
// climbing); the error normal to the path in the leg's vertical plane is z_e = e_v cos(pi_v).
//
// Switching (MissionTracker): leg k hands over to k + 1 when the vehicle is within the switch
// radius of waypoint k + 1 (rule radius) or crosses the plane normal to the leg through it;
// with rule radius the normal plane is the backstop that keeps a glider that misses the circle
// from flying on for ever. A waypoint is reached if the vehicle came within the switch radius
// of it before the switch (both rules), else passed.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace glidetrack {

enum class MissionDepth {
  kYoyo,       ///< a triangle wave between the band's depths
  kWaypoints,  ///< the waypoints' depths, linear along each leg
};

enum class SwitchRule {
  kRadius,       ///< within the switch radius, or across the normal plane
  kNormalPlane,  ///< across the plane normal to the leg through its end
};

struct Mission {
  std::string name;
  /// Waypoints in NED [m]; z is read only with MissionDepth::kWaypoints.
  std::vector<Eigen::Vector3d> waypoints;
  MissionDepth depth = MissionDepth::kYoyo;
  double depth_min = 0.0;  ///< yo-yo band: shallowest depth [m], >= 0
  double depth_max = 0.0;  ///< deepest depth [m], > depth_min
  /// Magnitude of the yo-yo's glide angle, below the horizontal [rad], in (0, pi/2).
  double glide_angle = 0.0;
  double speed = 0.0;      ///< water-relative speed the glides are set for [m/s], > 0
  SwitchRule switching = SwitchRule::kRadius;
  double switch_radius = 0.0;  ///< [m], > 0, below every leg's length
  double loiter_radius = 0.0;  ///< [m]; 0: no loiter
  double loiter_duration = 0.0;  ///< time on the loiter circle [s]
  double time_limit = 0.0;  ///< the run ends here at the latest [s], > 0
  /// The run is infeasible if the vehicle's progress along the path over this window [s] is
  /// below a tenth of what the mission speed would give; 0: no watchdog.
  double progress_window = 0.0;
};

/// Throws std::invalid_argument naming the first bad value: fewer than 2 waypoints, non-finite
/// values, a leg shorter than the switch radius or than 1e-6 m, a bad band or glide angle.
void validate(const Mission& mission);

/// Where a position lies relative to one part of the path.
struct PathErrors {
  int leg = 0;           ///< active leg; legs() for the loiter circle
  double s = 0.0;        ///< path distance of the position's projection [m]
  double along = 0.0;    ///< x_e: along-track distance from the leg's start [m]
  double cross = 0.0;    ///< y_e: cross-track error [m], > 0 to starboard
  double pi_h = 0.0;     ///< azimuth of the path at the projection [rad]
  double curvature = 0.0;  ///< d(pi_h)/ds [1/m]; 1/R on the loiter circle
  double vertical = 0.0;   ///< e_v = z - z_p [m], > 0 below the path
  double pi_v = 0.0;       ///< elevation of the path there [rad], > 0 climbing
  double profile = 0.0;    ///< where z_p is taken: s, or for a yo-yo the distance flown [m]
};

class MissionPath {
 public:
  /// The path of `mission` for a vehicle starting at depth start_z [m]. Throws as validate().
  MissionPath(const Mission& mission, double start_z);

  const Mission& mission() const { return mission_; }
  int legs() const { return static_cast<int>(leg_start_.size()) - 1; }
  /// Path distance at waypoint i [m].
  double waypoint_s(int i) const { return leg_start_[i]; }
  /// Length of the legs, first to last waypoint [m].
  double length() const { return leg_start_.back(); }
  /// Length including the loiter circle's turns over its duration at the mission speed [m].
  double total_length() const;
  bool has_loiter() const { return mission_.loiter_radius > 0.0; }
  /// Horizontal position [m, NED] and its azimuth [rad] at path distance s (s beyond the legs
  /// lies on the loiter circle, or on the last leg's extension without one).
  Eigen::Vector2d point(double s) const;
  double azimuth(double s) const;
  /// Depth z_p [m] and its slope dz_p/du [1] at profile distance u: s, or for a yo-yo the
  /// distance flown (PathErrors::profile).
  double depth(double u) const;
  double depth_slope(double u) const;
  /// The profile distance of path distance s for a vehicle that has flown `flown` [m] and
  /// stands at path distance s_vehicle: s for 3-D waypoints, flown + (s - s_vehicle) for a yo-yo.
  double profile(double s, double flown, double s_vehicle) const;
  /// Errors of position p [m, NED] relative to leg `leg` (0..legs()-1) or, for leg == legs(),
  /// the loiter circle on its lap `laps` (0 first; -1 just short of its start), or without a
  /// loiter the last leg extended;
  /// `flown` [m] is the horizontal distance flown so far (the yo-yo's profile distance).
  PathErrors errors(const Eigen::Vector3d& p, int leg, int laps = 0, double flown = 0.0) const;
  /// The errors e (of the active leg) taken instead on the path with each corner rounded by an
  /// arc of radius `radius` [m] tangent to both legs (shrunk where the legs are too short for
  /// it, and to pass within 0.8 of the switch radius from the waypoint, so that a vehicle on
  /// it still reaches the waypoint): a law that turns on that arc starts its turn before the
  /// corner, so it does not overshoot the next leg by its turning radius. Only the horizontal errors change (cross,
  /// pi_h, curvature); the metrics keep the straight legs. radius <= 0 returns e.
  PathErrors rounded(const Eigen::Vector3d& p, const PathErrors& e, double radius) const;
  /// Centre of the loiter circle [m, NED].
  const Eigen::Vector2d& loiter_centre() const { return centre_; }

 private:
  Mission mission_;
  std::vector<double> leg_start_;  // path distance at each waypoint
  std::vector<double> azimuth_;    // of each leg
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
  double start_z_ = 0.0;
  double loiter_z_ = 0.0;  // depth at which the loiter's yo-yo starts
};

/// The progress of one vehicle through a mission: the active leg, the switches, the waypoints
/// reached, the time on the loiter circle. Every guidance law and the metrics use one each, so
/// the errors of all laws are measured alike.
class MissionTracker {
 public:
  explicit MissionTracker(const MissionPath& path);
  void reset();
  /// Advances to time t [s] with the vehicle at p; returns the errors on the active part.
  const PathErrors& update(double t, const Eigen::Vector3d& p);
  const PathErrors& errors() const { return errors_; }
  int leg() const { return leg_; }
  /// Waypoints 1..n-1 reached (within the switch radius) and passed (by the normal plane).
  int reached() const { return reached_; }
  int passed() const { return passed_; }
  /// Closest approach to waypoint i [m] so far (infinite before its leg was active).
  double closest(int i) const { return closest_[i]; }
  /// Time at which the last waypoint was reached or passed [s]; -1 before.
  double t_last_waypoint() const { return t_last_; }
  /// True when the mission is done: the last waypoint reached or passed and the loiter flown.
  bool done() const { return done_; }
  /// True when the active leg just changed at the last update().
  bool switched() const { return switched_; }
  /// Horizontal distance flown over ground so far [m].
  double flown() const { return flown_; }
  const MissionPath& path() const { return *path_; }

 private:
  const MissionPath* path_;
  PathErrors errors_;
  int leg_ = 0;
  int reached_ = 0, passed_ = 0;
  std::vector<double> closest_;
  double t_last_ = -1.0;
  bool done_ = false;
  bool switched_ = false;
  int laps_ = 0;
  double s_last_ = 0.0;
  double flown_ = 0.0;
  Eigen::Vector2d last_p_ = Eigen::Vector2d::Zero();
  bool started_ = false;
};

}  // namespace glidetrack
