// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/loop/log_layout.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace glidetrack {

std::size_t LogLayout::add(std::string name) {
  if (name.empty()) throw std::invalid_argument("a log column needs a name");
  if (has(name)) throw std::invalid_argument("log column '" + name + "' is there already");
  names_.push_back(std::move(name));
  return names_.size() - 1;
}

std::size_t LogLayout::at(std::string_view name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) throw std::invalid_argument("no log column '" + std::string(name) + "'");
  return static_cast<std::size_t>(it - names_.begin());
}

bool LogLayout::has(std::string_view name) const { return std::find(names_.begin(), names_.end(), name) != names_.end(); }

StateColumns StateColumns::add(LogLayout& layout, const std::string& suffix) {
  StateColumns c;
  for (int i = 0; i < 12; ++i) c.at[static_cast<std::size_t>(i)] = layout.add(kStateNames[i] + suffix);
  return c;
}

void StateColumns::fill(double* row, const Vector12& x) const {
  for (int i = 0; i < 12; ++i) row[at[static_cast<std::size_t>(i)]] = x[i];
}

InputColumns InputColumns::add(LogLayout& layout, const std::string& prefix, const std::string& suffix,
                               const ActuatorLimits& limits) {
  InputColumns c;
  const bool has[4] = {true, true, limits.delta.used, limits.gamma.used};
  for (std::size_t i = 0; i < 4; ++i)
    if (has[i]) c.at[i] = layout.add(prefix + kInputNames[i] + suffix);
  return c;
}

void InputColumns::fill(double* row, const Input& u) const {
  const double v[4] = {u.m0, u.rp1, u.delta, u.gamma};
  for (std::size_t i = 0; i < 4; ++i)
    if (at[i] != kAbsent) row[at[i]] = v[i];
}

BaseColumns BaseColumns::add(LogLayout& layout, const ActuatorLimits& limits) {
  BaseColumns c;
  c.t = layout.add("t");
  c.state = StateColumns::add(layout);
  c.achieved = InputColumns::add(layout, "", "", limits);
  c.command = InputColumns::add(layout, "", "_cmd", limits);
  return c;
}

void BaseColumns::fill(double* row, double t_now, const Vector12& x, const Input& u_achieved,
                       const Input& u_command) const {
  row[t] = t_now;
  state.fill(row, x);
  achieved.fill(row, u_achieved);
  command.fill(row, u_command);
}

TrackingColumns TrackingColumns::add(LogLayout& layout) {
  TrackingColumns c;
  const char* const ref[4] = {"x_d", "y_d", "z_d", "theta_d"};
  for (std::size_t i = 0; i < 4; ++i) c.reference[i] = layout.add(ref[i]);
  c.e_rho = layout.add("e_rho");
  c.e_z = layout.add("e_z");
  c.e_theta = layout.add("e_theta");
  c.xi = layout.add("xi");
  c.e_psi = layout.add("e_psi");
  c.euler_limit = layout.add("euler_limit");
  return c;
}

void TrackingColumns::fill(double* row, const ReferenceSample& ref, const TrackingErrors& e, bool limit) const {
  for (std::size_t i = 0; i < 4; ++i) row[reference[i]] = ref.P[static_cast<Eigen::Index>(i)];
  row[e_rho] = e.e_rho;
  row[e_z] = e.e_z;
  row[e_theta] = e.e_theta;
  row[xi] = e.xi;
  row[e_psi] = e.e_psi;
  row[euler_limit] = limit ? 1.0 : 0.0;
}

MeasurementColumns MeasurementColumns::add(LogLayout& layout) {
  MeasurementColumns c;
  c.imu = {layout.add("imu_phi"), layout.add("imu_theta"), layout.add("imu_psi")};
  c.depth = layout.add("depth_meas");
  c.tag_count = layout.add("tag_count");
  c.tag = {layout.add("tag_x"), layout.add("tag_y"), layout.add("tag_z"), layout.add("tag_psi")};
  return c;
}

void MeasurementColumns::fill(double* row, const MeasurementBundle& y) const {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const bool tag_seen = y.camera.count > 0;
  for (std::size_t i = 0; i < 3; ++i) row[imu[i]] = y.imu.valid ? y.imu.euler[static_cast<Eigen::Index>(i)] : kNaN;
  row[depth] = y.depth.valid ? y.depth.z : kNaN;
  row[tag_count] = static_cast<double>(y.camera.count);
  const TagFix& f = y.camera.fixes[0];
  for (std::size_t i = 0; i < 3; ++i) row[tag[i]] = tag_seen ? f.p_I[static_cast<Eigen::Index>(i)] : kNaN;
  row[tag[3]] = tag_seen ? f.psi : kNaN;
}

EstimatorHealthColumns EstimatorHealthColumns::add(LogLayout& layout) {
  EstimatorHealthColumns c;
  c.dead_reckoning = layout.add("dead_reckoning");
  c.time_since_tag = layout.add("time_since_tag");
  return c;
}

void EstimatorHealthColumns::fill(double* row, const EstimatorHealth& h) const {
  row[dead_reckoning] = h.dead_reckoning ? 1.0 : 0.0;
  row[time_since_tag] = h.time_since_tag;
}

CurrentColumns CurrentColumns::add(LogLayout& layout) {
  CurrentColumns c;
  c.at = {layout.add("current_x"), layout.add("current_y"), layout.add("current_z")};
  return c;
}

void CurrentColumns::fill(double* row, const Eigen::Vector3d& c) const {
  for (std::size_t i = 0; i < 3; ++i) row[at[i]] = c[static_cast<Eigen::Index>(i)];
}

std::vector<std::string> base_log_columns(const ActuatorLimits& limits) {
  LogLayout l;
  BaseColumns::add(l, limits);
  return l.names();
}

std::vector<std::string> tracking_log_columns(const ActuatorLimits& limits) {
  LogLayout l;
  BaseColumns::add(l, limits);
  TrackingColumns::add(l);
  return l.names();
}

LogRow::LogRow(const LogLayout& layout) : values_(layout.size(), std::numeric_limits<double>::quiet_NaN()) {}

}  // namespace glidetrack
