// SPDX-License-Identifier: BSD-3-Clause
// The columns of a log, by name. Each piece of a loop that produces values -- the plant, the
// actuators, the reference and its errors, the estimator, the sensors, a driver's own
// bookkeeping -- adds its columns to the layout once, before the run, and keeps the indices it
// got back; each row is then filled by those indices. No piece knows where another's columns
// are, and a log's columns follow from the pieces its loop is made of.
//
// The groups every simulation log is made of (docs/scenarios.md, "log.csv"):
//   base      t, the state of Eq. (1) (x .. w3, SI units and rad), the inputs achieved (after
//             range and rate limits: m0 [kg], rp1 [m], then delta [rad] for a vehicle with a
//             tail and gamma [rad] for one with a rolling mass), then commanded (m0_cmd ..)
//   tracking  x_d, y_d, z_d, theta_d, e_rho, e_z, e_theta, xi, e_psi, euler_limit
// Drivers add their own (the experiment study's estimate and measurements, the robot runtime's
// link and timing, the robot server's faults).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "glidetrack/control/tracking_errors.h"
#include "glidetrack/estimation/estimator.h"
#include "glidetrack/estimation/measurements.h"
#include "glidetrack/model/actuator_limits.h"
#include "glidetrack/model/state.h"
#include "glidetrack/references/reference.h"

namespace glidetrack {

class LogLayout {
 public:
  /// Appends a column and returns its index; std::invalid_argument if the name is empty or taken.
  std::size_t add(std::string name);
  /// Index of a column; std::invalid_argument if there is none of that name.
  std::size_t at(std::string_view name) const;
  bool has(std::string_view name) const;
  const std::vector<std::string>& names() const { return names_; }
  std::size_t size() const { return names_.size(); }

 private:
  std::vector<std::string> names_;
};

/// The elements of Eq. (1) under their names (kStateNames), each followed by `suffix`
/// ("x_hat" for suffix "_hat").
struct StateColumns {
  std::array<std::size_t, 12> at{};
  static StateColumns add(LogLayout& layout, const std::string& suffix = "");
  void fill(double* row, const Vector12& x) const;
};

/// The names of the inputs, in the order of Input: "m0", "rp1", "delta", "gamma".
inline constexpr const char* kInputNames[4] = {"m0", "rp1", "delta", "gamma"};

/// One value per input the vehicle has (m0 and rp1 always, delta and gamma where their
/// channel is used), under its name with a suffix ("m0_cmd" for "_cmd", "ctrl_m0" with prefix
/// "ctrl_").
struct InputColumns {
  static constexpr std::size_t kAbsent = static_cast<std::size_t>(-1);
  std::array<std::size_t, 4> at{kAbsent, kAbsent, kAbsent, kAbsent};
  static InputColumns add(LogLayout& layout, const std::string& prefix, const std::string& suffix,
                          const ActuatorLimits& limits = ActuatorLimits::paper());
  void fill(double* row, const Input& u) const;
};

/// t, the state, the inputs achieved and commanded.
struct BaseColumns {
  std::size_t t = 0;
  StateColumns state;
  InputColumns achieved, command;
  static BaseColumns add(LogLayout& layout, const ActuatorLimits& limits = ActuatorLimits::paper());
  void fill(double* row, double t, const Vector12& x, const Input& achieved, const Input& command) const;
};

/// The reference P_d, the tracking errors (tracking_errors.h) and the Euler-limit flag (1 where
/// the state the errors are of had reached kEulerThetaLimit, model/attitude.h, else 0).
struct TrackingColumns {
  std::array<std::size_t, 4> reference{};
  std::size_t e_rho = 0, e_z = 0, e_theta = 0, xi = 0, e_psi = 0, euler_limit = 0;
  static TrackingColumns add(LogLayout& layout);
  void fill(double* row, const ReferenceSample& ref, const TrackingErrors& e, bool euler_limit) const;
};

/// What the simulated sensors delivered for one cycle (measurements.h), NaN where nothing
/// arrived: imu_phi, imu_theta, imu_psi, depth_meas, tag_count, then the first tag fix's
/// tag_x, tag_y, tag_z, tag_psi.
struct MeasurementColumns {
  std::array<std::size_t, 3> imu{};
  std::size_t depth = 0, tag_count = 0;
  std::array<std::size_t, 4> tag{};
  static MeasurementColumns add(LogLayout& layout);
  void fill(double* row, const MeasurementBundle& y) const;
};

/// The estimator's mode (estimator.h): dead_reckoning (1 or 0) and time_since_tag [s].
struct EstimatorHealthColumns {
  std::size_t dead_reckoning = 0, time_since_tag = 0;
  static EstimatorHealthColumns add(LogLayout& layout);
  void fill(double* row, const EstimatorHealth& h) const;
};

/// The water current acting on the plant: current_x, current_y, current_z [m/s, NED].
struct CurrentColumns {
  std::array<std::size_t, 3> at{};
  static CurrentColumns add(LogLayout& layout);
  void fill(double* row, const Eigen::Vector3d& c) const;
};

/// The base columns of every simulation log of a vehicle with these actuators, in order.
std::vector<std::string> base_log_columns(const ActuatorLimits& limits = ActuatorLimits::paper());
/// The base columns, then the tracking columns: the log of a closed-loop tracking run.
std::vector<std::string> tracking_log_columns(const ActuatorLimits& limits = ActuatorLimits::paper());

/// One row of a layout, every value NaN until set. Allocates only when made.
class LogRow {
 public:
  explicit LogRow(const LogLayout& layout);
  double* data() { return values_.data(); }
  const double* data() const { return values_.data(); }
  std::size_t size() const { return values_.size(); }
  double& operator[](std::size_t i) { return values_[i]; }

 private:
  std::vector<double> values_;
};

}  // namespace glidetrack
