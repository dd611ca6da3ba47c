// SPDX-License-Identifier: BSD-3-Clause
// Logged open-loop manoeuvres used for trajectory identification (Sec. 5.2): the log.csv
// that `glidetrack simulate` writes (loop/log_layout.h) or a user's own data in that format,
//   t,x,y,z,phi,theta,psi,v1,v2,v3,w1,w2,w3,m0,rp1,delta,m0_cmd,rp1_cmd,delta_cmd
// t [s]; position in the inertial NED frame [m]; ZYX Euler angles [rad]; body velocity
// [m/s]; body rates [rad/s]; achieved inputs m0 [kg], rp1 [m], and the steering input of the
// vehicle: the tail angle delta [rad], or the roll gamma [rad] of a movable mass that rolls
// (a glider without a tail logs gamma in place of delta).
//
// Column order is free and unused columns may be absent. Always needed: t, phi, theta, psi
// (the attitude sets the direction of gravity), m0, rp1 and the steering inputs the vehicle
// has, delta and/or gamma (the replayed inputs; an input the vehicle lacks is held at 0).
// Needed when their cost weight is non-zero: x, y, z and w1, w2, w3. Optional: v1, v2, v3
// (a robot rarely measures its body velocity; without them the initial body velocity is
// estimated from the positions, see estimate_initial_state()). The *_cmd columns are not used.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "glidetrack/io/csv_log.h"
#include "glidetrack/model/state.h"

namespace glidetrack {

/// Bad input data (a log or a table): the message names the file and, where it applies,
/// the row (line number) and column. The CLI maps it to exit code 2.
class DataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Which optional column groups the caller needs.
struct LogRequirements {
  bool position = true;          ///< x, y, z
  bool angular_velocity = true;  ///< w1, w2, w3
  bool delta = true;             ///< the tail angle: the vehicle has a tail
  bool gamma = false;            ///< the movable mass's roll: the vehicle rolls it to turn
};

/// A validated log. Times are uniformly spaced (to 1 % of the step), strictly increasing and
/// every used value is finite.
struct FlightLog {
  std::string source;            ///< file path (or name) for messages
  std::vector<double> t;         ///< sample times [s]
  std::vector<Vector12> x;       ///< measured state; absent groups are zero
  std::vector<Input> u;          ///< achieved inputs; delta and gamma are 0 where not required
  bool has_position = false;
  bool has_body_velocity = false;
  bool has_angular_velocity = false;
  double sample_period = 0.0;    ///< mean sample spacing [s]
  long first_line = 2;           ///< file line of the first sample, for messages

  std::size_t size() const { return t.size(); }
  double duration() const { return t.back() - t.front(); }
};

/// Relative deviation of one sample spacing from the mean that the reader accepts.
inline constexpr double kSampleJitterTolerance = 0.01;

/// Validates a table read by read_csv. Throws DataError naming `source`, the row (the line
/// number it has in a file without blank lines) and the column for: a missing column (and
/// why it is needed), a non-finite value in a used column (NaN rows), time that does not
/// strictly increase, spacing that is not uniform, or fewer than 3 rows.
FlightLog flight_log_from_table(const CsvTable& table, const std::string& source, const LogRequirements& req);

/// read_csv + flight_log_from_table; read_csv's errors are rethrown as DataError.
FlightLog read_flight_log(const std::string& path, const LogRequirements& req);

/// Where a replay's initial attitude and velocity come from.
enum class InitialStateSource {
  /// From the log (estimate_initial_state): works for any log, but sensor noise in the first
  /// seconds becomes an initial-state error that the fit may try to explain with parameters.
  kMeasured,
  /// The log starts in a steady straight glide (delta = 0): for each candidate vehicle the
  /// replay starts from that vehicle's own equilibrium (model/steady_glide.h) at the logged
  /// m0 and rp1, with position and yaw from estimate_initial_state. No initial transient is
  /// left to explain, and the steady segment itself constrains the parameters.
  kSteadyGlide,
};

/// How the initial state of a replay is taken from a log.
struct InitialStateOptions {
  InitialStateSource source = InitialStateSource::kMeasured;
  /// Length of the window at the start of the log [s] over which a polynomial is fitted by
  /// least squares to each measured channel (position, unwrapped Euler angles, and the
  /// velocities when logged); the fits' values at the first sample form the initial state.
  /// This averages sensor noise out of the initial state. 0 takes the first row as it is.
  double window = 5.0;
  /// Degree of that polynomial, 1 or 2. A straight line suits a log that starts in steady
  /// motion (as a glide after its transient); it estimates the initial velocity far better
  /// than a quadratic from noisy positions, whose slope at the window's end is poorly fixed.
  int degree = 1;
};

/// The initial state for replaying `log`:
/// - position, Euler angles and (if logged) v_B, w_B: value at t0 of the window fit;
/// - v_B when not logged: R_IB(euler0)^T times the slope at t0 of the position fit (with
///   window = 0: the first difference of rows 0 and 1);
/// - w_B when not logged: S_omega(phi0, theta0)^-1 times the slope of the Euler-angle fit;
/// - position when not logged: the origin (the dynamics do not depend on position).
/// At least degree + 2 rows fall in any window > 0: it is widened to that many samples if needed.
Vector12 estimate_initial_state(const FlightLog& log, const InitialStateOptions& opt);

}  // namespace glidetrack
