// SPDX-License-Identifier: BSD-3-Clause
// Is a reference flyable in steady straight glide within the actuator limits?
// At each sample time the reference asks for an inertial velocity P_dot_d[0:3]; a steady
// glide flying it has speed V = |P_dot_d[0:3]| and glide angle
//   gamma = theta - alpha = atan2(-z_dot_d, sqrt(x_dot_d^2 + y_dot_d^2))   (< 0 descending),
// and needs the inputs (m0, rp1) = inverse_steady_glide(model, gamma, V) (model/steady_glide.h).
// The check reports the time intervals where no steady glide exists, where the needed m0 or
// rp1 leave the ActuatorLimits range or exceed its rate limit, where |theta_d| comes within
// a margin of pi/2, and where theta_d differs from the pitch of that steady glide by more
// than a tolerance (a reference that asks for a pose the glider cannot hold while flying the
// path). This is a quasi-steady check: it ignores transients, turning and the tail.
#pragma once

#include <string>
#include <vector>

#include "glidetrack/actuators/actuators.h"
#include "glidetrack/model/glider_model.h"
#include "glidetrack/model/steady_glide.h"
#include "glidetrack/references/reference.h"

namespace glidetrack {

/// Most samples of one feasibility check (duration / step, about 200 bytes each).
inline constexpr double kMaxFeasibilitySamples = 1e6;

struct FeasibilitySettings {
  double t_begin = 0.0;         ///< first sample time [s]
  double t_end = 600.0;         ///< last sample time [s], > t_begin
  double dt = 0.5;              ///< sample spacing [s], > 0
  double theta_margin = 0.1745; ///< flag |theta_d| > pi/2 - theta_margin [rad] (default 10 deg)
  double pitch_tolerance = 0.0873; ///< flag |theta_d - theta_steady| > this [rad] (default 5 deg)
  double min_speed = 1e-6;      ///< below this speed [m/s] no glide is attempted
  SteadyGlideBounds bounds;     ///< passed to inverse_steady_glide
};

enum class FeasibilityIssue {
  kNoSteadyGlide,      ///< inverse_steady_glide found no equilibrium (or the reference is at rest)
  kM0Range,            ///< needed m0 outside [limits.m0.min, limits.m0.max]
  kRp1Range,           ///< needed rp1 outside [limits.rp1.min, limits.rp1.max]
  kM0Rate,             ///< |d m0/dt| of the needed m0 above limits.m0.rate
  kRp1Rate,            ///< |d rp1/dt| of the needed rp1 above limits.rp1.rate
  kPitchNearVertical,  ///< |theta_d| > pi/2 - theta_margin
  kPitchMismatch,      ///< |theta_d - theta_steady| > pitch_tolerance
};

const char* to_string(FeasibilityIssue issue);

/// One sample of the check.
struct FeasibilitySample {
  double t = 0.0;             ///< [s]
  double V = 0.0;             ///< reference speed [m/s]
  double glide_angle = 0.0;   ///< gamma [rad]
  double theta_d = 0.0;       ///< reference pitch [rad]
  bool has_glide = false;     ///< a steady glide was found
  double m0 = 0.0;            ///< needed net buoyancy [kg] (has_glide only)
  double rp1 = 0.0;           ///< needed movable-mass position [m] (has_glide only)
  double theta_steady = 0.0;  ///< pitch of the steady glide [rad] (has_glide only)
  double m0_rate = 0.0;       ///< central-difference d m0/dt [kg/s] (0 where undefined)
  double rp1_rate = 0.0;      ///< central-difference d rp1/dt [m/s] (0 where undefined)
};

/// A maximal run of consecutive samples sharing one issue.
struct FeasibilityInterval {
  FeasibilityIssue issue = FeasibilityIssue::kNoSteadyGlide;
  double t_begin = 0.0;  ///< first flagged sample [s]
  double t_end = 0.0;    ///< last flagged sample [s]
  double worst = 0.0;    ///< most extreme value in the run (SI; NaN for kNoSteadyGlide)
  std::string detail;    ///< the limit that was exceeded, or the requested glide angles and speeds
  std::string reason;    ///< kNoSteadyGlide: the solver's reason at t_begin (one kind per interval)
};

struct FeasibilityReport {
  std::string reference;                       ///< Reference::name()
  FeasibilitySettings settings;
  std::vector<FeasibilitySample> samples;
  std::vector<FeasibilityInterval> intervals;  ///< ordered by issue, then time
  /// Ranges of the needed inputs over the samples with a glide (NaN if none).
  double m0_min = 0.0, m0_max = 0.0, rp1_min = 0.0, rp1_max = 0.0;
  double max_pitch_mismatch = 0.0;             ///< max |theta_d - theta_steady| [rad]
  double flagged_time = 0.0;                   ///< total time of the flagged samples [s]

  /// No interval of any issue.
  bool feasible() const { return intervals.empty(); }
  /// Duration [s] covered by the intervals of one issue.
  double time_with(FeasibilityIssue issue) const;
  /// Human-readable summary: a verdict line, the needed input ranges, and the intervals of
  /// each issue (the first few of each), in g, mm and deg.
  std::string summary;
};

/// Throws std::invalid_argument on bad settings or limits. The model must be built from
/// parameters the steady-glide solver accepts.
FeasibilityReport check_feasibility(const GliderModel& model, const ActuatorLimits& limits,
                                    const Reference& reference, const FeasibilitySettings& settings = {});

}  // namespace glidetrack
