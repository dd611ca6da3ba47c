// SPDX-License-Identifier: BSD-3-Clause
// Path following of a mission (docs/guidance.md): a guidance law and the inner loops it feeds,
// with no clock.
//
// Laws:
//  - kAlos, kIlos: line_of_sight.h's heading and pitch, through the reference filter, to the
//    autopilot (autopilot.h): buoyancy of the steady glide per leg and sense, pitch, heading.
//  - kBackstepping: the project's law, backstepping on the path errors with the course and the
//    flight-path angle as virtual controls (docs/guidance.md, "The project's law"):
//      chi_d = pi_h - atan(y_e / Delta_h),   z = ssa(chi - chi_d),
//      psi_dot_wanted = chi_d_dot - k_chi sin z - U_g y_e cos(chi_d - pi_h) / Delta_h^2,
//    which makes V = y_e^2 / 2 + Delta_h^2 (1 - cos z) decrease, V_dot = -U_g y_e^2 cos z /
//    sqrt(Delta_h^2 + y_e^2) - k_chi Delta_h^2 sin^2 z, with the course chi and ground speed U_g
//    measured over ground (water
//    velocity plus the current observer's current), not adapted; and in the vertical plane
//      gamma_d = pi_v + atan(z_e / Delta_v) within glide_bounds(),   theta_d = gamma_d + alpha,
//    alpha the angle of attack of the body velocity (within a band about the steady glide's),
//    so the flight path relative to the water follows gamma_d at once, through every inflection. The autopilot's buoyancy schedule and
//    pitch loop fly it; its heading loop holds psi_dot_wanted.
//  - kPathParameter: the proposed backstepping controller (backstepping.h,
//    the vehicle's preset) tracks a reference point P_d(s_d) on the path whose path parameter
//    s_d has a speed assignment instead of a clock:
//      s_d_dot = U (1 - tanh((s_d - s) / L)),   U = V cos(glide angle) of the leg's glide,
//    s the vehicle's own path distance: the point runs at the glide's horizontal speed while
//    abreast of the vehicle, waits for it when a current holds it back, and catches up when it
//    is ahead, so the tracker's errors are errors across and below the path, never in time.
//    P_d = [p(s_d), z_p(u_d), theta_s], theta_s the pitch of the steady glide there and u_d the
//    profile distance of s_d (MissionPath::profile), with
//    P_dot = [t s_d_dot, z_p' s_d_dot, 0] and P_ddot = [t s_d_ddot + kappa n s_d_dot^2,
//    z_p' s_d_ddot, 0].
//  - kTracking: the kPathParameter controller and path with s_d_dot = U: trajectory tracking on a clock,
//    to compare against (docs/guidance.md, "Path following against trajectory tracking").
// Every law measures its errors with the same MissionTracker (mission.h).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "glidetrack/control/backstepping.h"
#include "glidetrack/control/current_observer.h"
#include "glidetrack/guidance/autopilot.h"
#include "glidetrack/guidance/line_of_sight.h"
#include "glidetrack/guidance/mission.h"
#include "glidetrack/model/steady_glide.h"

namespace glidetrack {

enum class GuidanceLaw { kAlos, kIlos, kBackstepping, kPathParameter, kTracking };

/// "alos", "ilos", "backstepping", "path_parameter", "tracking".
const char* to_string(GuidanceLaw law);

/// Gains of the project's law (kBackstepping).
struct CourseGains {
  double delta_h = 20.0;  ///< look-ahead distance of the course virtual control [m]
  double delta_v = 20.0;  ///< look-ahead distance of the flight-path virtual control [m]
  double k_course = 0.05; ///< course-error gain k_chi [1/s]
  double current_time_constant = 60.0;  ///< time constant of the current observer [s]
  double current_max = 1.0;             ///< bound on the observed current [m/s]
  double inflection_margin = 0.0872665; ///< hysteresis of the glide's sense [rad], as LosGains
  double alpha_band = 0.0523599;        ///< the angle of attack used stays this near the steady glide's [rad]
  double turn_radius = 0.0;             ///< corners are flown on arcs of this radius [m]; 0: none
};

template <>
struct ParamSchema<CourseGains> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    using G = CourseGains;
    v.field(number("delta_h", &G::delta_h, "m", positive(), "look-ahead distance of the course virtual control"));
    v.field(number("delta_v", &G::delta_v, "m", positive(), "look-ahead distance of the flight-path virtual control"));
    v.field(number("k_course", &G::k_course, "1/s", positive(), "gain k_chi of the course error"));
    v.field(number("current_time_constant", &G::current_time_constant, "s", positive(),
                   "time constant of the current observer (ground minus water velocity)")
                .optional());
    v.field(number("current_max", &G::current_max, "m/s", positive(), "bound on the observed current").optional());
    v.field(number("inflection_margin", &G::inflection_margin, "rad", in_closed_open(0.0, 1.5707963267948966),
                   "the glide changes sense when the flight path asked for passes this angle the other way")
                .optional());
    v.field(number("alpha_band", &G::alpha_band, "rad", non_negative(),
                   "the measured angle of attack is used within this band about the steady glide's")
                .optional());
    v.field(number("turn_radius", &G::turn_radius, "m", non_negative(),
                   "the law flies each corner on an arc of this radius tangent to both legs; 0: none")
                .optional());
  }
};

/// Gains of the speed assignment of kPathParameter.
struct SpeedAssignment {
  double distance = 10.0;  ///< L: the reference waits for the vehicle over this path distance [m]
};

template <>
struct ParamSchema<SpeedAssignment> {
  template <class V>
  static void visit(V& v) {
    using namespace param;
    v.field(number("distance", &SpeedAssignment::distance, "m", positive(),
                   "L of s_d_dot = U (1 - tanh((s_d - s) / L))"));
  }
};

/// One guidance law with its gains, as a guidance file names it.
struct PathFollowerConfig {
  std::string name;
  GuidanceLaw law = GuidanceLaw::kAlos;
  LosGains los;                   ///< kAlos, kIlos
  ReferenceFilterGains filter;    ///< kAlos, kIlos
  AutopilotGains autopilot;       ///< kAlos, kIlos, kBackstepping
  CourseGains course;             ///< kBackstepping
  SpeedAssignment speed;          ///< kPathParameter
  BacksteppingConfig controller;  ///< kPathParameter, kTracking: the inner tracking controller
};

/// The blocks a law reads, as a guidance file gives them (simulation/mission_file.h): each
/// block only with the laws that use it, so a block another law would read is an error at its key.
template <>
struct ParamSchema<PathFollowerConfig> {
  static bool uses_los(const PathFollowerConfig& c) { return c.law == GuidanceLaw::kAlos || c.law == GuidanceLaw::kIlos; }
  static bool uses_autopilot(const PathFollowerConfig& c) { return uses_los(c) || c.law == GuidanceLaw::kBackstepping; }
  static bool uses_course(const PathFollowerConfig& c) { return c.law == GuidanceLaw::kBackstepping; }
  static bool uses_speed(const PathFollowerConfig& c) { return c.law == GuidanceLaw::kPathParameter; }

  template <class V>
  static void visit(V& v) {
    using namespace param;
    using C = PathFollowerConfig;
    v.not_a_parameter(not_a_parameter("name", &C::name, "the law's key in its guidance file"));
    v.choice(choice("law", &C::law,
                    {{"alos", GuidanceLaw::kAlos},
                     {"ilos", GuidanceLaw::kIlos},
                     {"backstepping", GuidanceLaw::kBackstepping},
                     {"path_parameter", GuidanceLaw::kPathParameter},
                     {"tracking", GuidanceLaw::kTracking}},
                    "guidance law: alos, ilos, backstepping (the project's), path_parameter (the proposed tracking "
                    "controller on a speed-assigned path point), tracking (the same on a clock)"));
    v.block(block("los", &C::los, "gains of the line-of-sight law").when(uses_los, "law: alos or ilos"));
    v.block(block("filter", &C::filter, "reference filter of the commanded heading and pitch")
                .when(uses_los, "law: alos or ilos"));
    v.block(block("autopilot", &C::autopilot, "inner loops: buoyancy schedule, pitch and heading")
                .when(uses_autopilot, "law: alos, ilos or backstepping"));
    v.block(block("course", &C::course, "gains of the project's backstepping law on the path errors")
                .when(uses_course, "law: backstepping"));
    v.block(block("speed", &C::speed, "speed assignment of the path parameter s_d")
                .when(uses_speed, "law: path_parameter"));
    v.not_a_parameter(not_a_parameter("controller", &C::controller,
                                      "law: path_parameter or tracking: the backstepping preset that the key "
                                      "`preset` names in the file of the key `controllers`"));
  }
};

/// The flight paths the model can hold: no flatter than 1.3 times its shallowest glide (best
/// L/D), no steeper than 65 deg (the bounds of the recommended design's glide-path scheduling).
GlideBounds glide_bounds(const GliderModel& model);

/// The steady glides a mission asks of a vehicle: for each leg (and the loiter, index legs()),
/// descending and climbing. Throws std::invalid_argument naming the leg if a glide does not
/// exist or needs inputs outside the actuator ranges.
class GlideSchedule {
 public:
  GlideSchedule(const GliderModel& model, const MissionPath& path, const ActuatorLimits& limits);
  /// The glide for the errors e: its leg, and the sense of the path there.
  const SteadyGlide& at(const PathErrors& e) const;
  /// The glide of leg `leg` (legs() for the loiter) in sense 0 (descending) or 1 (climbing).
  const SteadyGlide& at(int leg, int sense) const;
  /// The glide at path distance s and profile distance u (MissionPath::profile), by the leg
  /// and the path's sense there.
  const SteadyGlide& at_s(double s, double u) const;
  /// The first leg's glides: the starting angle-of-attack estimates of ALOS.
  const SteadyGlide& descending() const { return glides_.front()[0]; }
  const SteadyGlide& climbing() const { return glides_.front()[1]; }

 private:
  const MissionPath* path_;
  std::vector<std::array<SteadyGlide, 2>> glides_;  // per leg and the loiter; [descending, climbing]
};

/// What the follower did at its last compute(), for logs and tests.
struct FollowerStatus {
  PathErrors errors;          ///< the vehicle's, from the tracker
  AttitudeCommand command;    ///< kAlos, kIlos: after the reference filter; kBackstepping: chi_d as psi, theta_d
  LosCommand los;             ///< kAlos, kIlos: before it
  double estimate_h = 0.0;    ///< beta_hat (kAlos), y_int (kIlos), the crab angle chi - psi (kBackstepping) [rad, m s]
  double estimate_v = 0.0;    ///< alpha_hat or z_int of the present sense, alpha (kBackstepping)
  double s_ref = 0.0;         ///< kPathParameter, kTracking: s_d [m]
  double s_ref_rate = 0.0;    ///< s_d_dot [m/s]
  ReferenceSample reference;  ///< kPathParameter, kTracking: P_d(s_d)
};

class PathFollower {
 public:
  /// Keeps references to model (through its autopilot) and path. Throws std::invalid_argument on bad gains or a mission
  /// the vehicle cannot glide (GlideSchedule).
  PathFollower(const GliderModel& model, const MissionPath& path, const PathFollowerConfig& config,
               const ActuatorLimits& limits);

  /// Starts a run with the vehicle at state x0.
  void reset(const Vector12& x0);
  /// The command at time t [s] for state x; allocates nothing.
  Input compute(const Vector12& x, double t, const ControlContext& ctx);

  const MissionTracker& tracker() const { return tracker_; }
  const FollowerStatus& status() const { return status_; }
  const GlideSchedule& glides() const { return glides_; }
  const PathFollowerConfig& config() const { return config_; }

 private:
  ReferenceSample reference(double s, double u, double s_dot, double s_ddot) const;

  const MissionPath& path_;
  PathFollowerConfig config_;
  ActuatorLimits limits_;
  GlideSchedule glides_;
  MissionTracker tracker_;
  FollowerStatus status_;
  GlideBounds bounds_;
  // kAlos, kIlos
  AdaptiveLos alos_;
  IntegralLos ilos_;
  AngleFilter psi_filter_, theta_filter_;
  std::optional<Autopilot> autopilot_;
  Input course_law(const Vector12& x, const PathErrors& e, const ControlContext& ctx);
  // kBackstepping
  CurrentEstimate current_;
  GlideSenseSwitch sense_;
  // kPathParameter, kTracking
  std::optional<BacksteppingController> tracker_law_;
  double s_ref_ = 0.0;
  bool started_ = false;
};

}  // namespace glidetrack
