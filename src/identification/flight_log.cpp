// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/identification/flight_log.h"

#include <Eigen/Dense>
#include <cmath>

#include "glidetrack/io/value_bounds.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/util/format.h"

namespace glidetrack {

namespace {

// Value and slope at tau = 0 of the least-squares polynomial of the given degree through (tau_i, y_i).
void polynomial_at_start(const std::vector<double>& tau, const std::vector<double>& y, int degree, double& value,
                         double& slope) {
  const std::size_t n = tau.size();
  const double T = tau.back() > 0.0 ? tau.back() : 1.0;  // scale for conditioning
  Eigen::MatrixXd A(static_cast<Eigen::Index>(n), degree + 1);
  Eigen::VectorXd b(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const double s = tau[i] / T;
    double power = 1.0;
    for (int k = 0; k <= degree; ++k, power *= s) A(static_cast<Eigen::Index>(i), k) = power;
    b[static_cast<Eigen::Index>(i)] = y[i];
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
  value = c[0];
  slope = c[1] / T;
}

}  // namespace

FlightLog flight_log_from_table(const CsvTable& table, const std::string& source, const LogRequirements& req) {
  auto col = [&](const char* name, const char* why) -> int {
    const int c = table.column(name);
    if (c < 0 && why)
      throw DataError(source + ": missing column '" + name + "' (" + why + ")");
    return c;
  };
  const char* always = "needed to replay the log";
  const int ct = col("t", always);
  int cx[12];
  for (int i = 0; i < 12; ++i) cx[i] = col(kStateNames[i], nullptr);
  for (int i : {kPhi, kTheta, kPsi}) col(kStateNames[i], "the attitude sets the direction of gravity");
  if (req.position)
    for (int i : {kX, kY, kZ}) col(kStateNames[i], "the cost weights position; give it weight 0 to do without");
  if (req.angular_velocity)
    for (int i : {kW1, kW2, kW3})
      col(kStateNames[i], "the cost weights angular velocity; give it weight 0 to do without");
  const int cu[4] = {col("m0", always), col("rp1", always),
                     req.delta ? col("delta", "the vehicle's tail angle, needed to replay the log") : -1,
                     req.gamma ? col("gamma", "the roll of the vehicle's movable mass, needed to replay the log") : -1};

  FlightLog log;
  log.source = source;
  log.first_line = table.line_of(0);
  log.has_position = cx[kX] >= 0 && cx[kY] >= 0 && cx[kZ] >= 0;
  log.has_body_velocity = cx[kV1] >= 0 && cx[kV2] >= 0 && cx[kV3] >= 0;
  log.has_angular_velocity = cx[kW1] >= 0 && cx[kW2] >= 0 && cx[kW3] >= 0;
  const bool use[12] = {log.has_position,      log.has_position,      log.has_position,      true, true, true,
                        log.has_body_velocity, log.has_body_velocity, log.has_body_velocity,
                        log.has_angular_velocity, log.has_angular_velocity, log.has_angular_velocity};

  const std::size_t n = table.rows.size();
  if (n < 3) throw DataError(source + ": " + std::to_string(n) + " data rows; a log needs at least 3");
  log.t.resize(n);
  log.x.resize(n);
  log.u.resize(n);
  auto finite = [&](std::size_t r, int c) {
    const double v = table.rows[r][static_cast<std::size_t>(c)];
    if (!std::isfinite(v))
      throw DataError(csv_location(source, table.line_of(r), table.header[static_cast<std::size_t>(c)]) +
                      ": value is not finite (" + significant(v, 9, kInMessage) +
                      "); remove or fill rows with missing data");
    // A finite value can still overflow the cost when squared (x = 1e300): every value is
    // bounded, as a reference or a start is (io/value_bounds.h).
    const double limit = c == ct ? kMaxReferenceTime : kMaxDistance;
    if (!(std::abs(v) <= limit))
      throw DataError(csv_location(source, table.line_of(r), table.header[static_cast<std::size_t>(c)]) +
                      ": expected a value of magnitude at most " + shortest_decimal(limit) + ", got " +
                      significant(v, 9, kInMessage));
    return v;
  };
  for (std::size_t r = 0; r < n; ++r) {
    log.t[r] = finite(r, ct);
    Vector12 x = Vector12::Zero();
    for (int i = 0; i < 12; ++i)
      if (use[i]) x[i] = finite(r, cx[i]);
    log.x[r] = x;
    log.u[r] = {finite(r, cu[0]), finite(r, cu[1]), cu[2] >= 0 ? finite(r, cu[2]) : 0.0,
                cu[3] >= 0 ? finite(r, cu[3]) : 0.0};
    if (r > 0 && !(log.t[r] > log.t[r - 1]))
      throw DataError(csv_location(source, table.line_of(r), "t") + ": time " + significant(log.t[r], 9, kInMessage) +
                      " s does not increase past the previous row's " + significant(log.t[r - 1], 9, kInMessage) +
                      " s");
  }
  log.sample_period = (log.t.back() - log.t.front()) / static_cast<double>(n - 1);
  for (std::size_t r = 1; r < n; ++r) {
    const double step = log.t[r] - log.t[r - 1];
    if (std::abs(step - log.sample_period) > kSampleJitterTolerance * log.sample_period)
      throw DataError(csv_location(source, table.line_of(r), "t") + ": step " + significant(step, 9, kInMessage) +
                      " s differs from the mean step " + significant(log.sample_period, 9, kInMessage) +
                      " s by more than 1 %; resample the log to a uniform rate");
  }
  return log;
}

FlightLog read_flight_log(const std::string& path, const LogRequirements& req) {
  // Only the columns a log may use are read; any other column (a note, a trial name) is ignored.
  std::vector<std::string> columns = {"t", "m0", "rp1"};
  if (req.delta) columns.emplace_back("delta");
  if (req.gamma) columns.emplace_back("gamma");
  for (const char* name : kStateNames) columns.emplace_back(name);
  CsvTable table;
  try {
    table = read_csv(path, {}, columns);
  } catch (const CsvError& e) {
    throw DataError(e.what());
  }
  return flight_log_from_table(table, path, req);
}

Vector12 estimate_initial_state(const FlightLog& log, const InitialStateOptions& opt) {
  Vector12 x0 = log.x.front();
  if (!log.has_position) x0.head<3>().setZero();
  Eigen::Vector3d p_dot = Eigen::Vector3d::Zero(), euler_dot = Eigen::Vector3d::Zero();
  if (opt.window > 0.0) {
    std::size_t m = 0;
    while (m < log.size() && log.t[m] - log.t[0] <= opt.window * (1.0 + 1e-12)) ++m;
    if (opt.degree != 1 && opt.degree != 2) throw std::invalid_argument("initial-state fit degree must be 1 or 2");
    m = std::min(log.size(), std::max<std::size_t>(m, static_cast<std::size_t>(opt.degree) + 2));
    std::vector<double> tau(m), y(m);
    for (std::size_t i = 0; i < m; ++i) tau[i] = log.t[i] - log.t[0];
    for (int c = 0; c < 12; ++c) {
      const bool logged = c < 3 ? log.has_position
                                : c < 6 ? true : c < 9 ? log.has_body_velocity : log.has_angular_velocity;
      if (!logged) continue;
      for (std::size_t i = 0; i < m; ++i) {
        const double v = log.x[i][c];
        // Angles are unwrapped against the previous sample, so a yaw crossing +-pi fits smoothly.
        y[i] = (c >= 3 && c < 6 && i > 0) ? y[i - 1] + wrap_angle(v - y[i - 1]) : v;
      }
      double value = 0.0, slope = 0.0;
      polynomial_at_start(tau, y, opt.degree, value, slope);
      x0[c] = c >= 3 && c < 6 ? wrap_angle(value) : value;
      if (c < 3) p_dot[c] = slope;
      if (c >= 3 && c < 6) euler_dot[c - 3] = slope;
    }
  } else {
    const double h = log.t[1] - log.t[0];
    for (int c = 0; c < 3; ++c) p_dot[c] = (log.x[1][c] - log.x[0][c]) / h;
    for (int c = 3; c < 6; ++c) euler_dot[c - 3] = wrap_angle(log.x[1][c] - log.x[0][c]) / h;
  }
  if (!log.has_body_velocity) {
    const Eigen::Matrix3d R = rotation_ib(x0[kPhi], x0[kTheta], x0[kPsi]);
    x0.segment<3>(6) = log.has_position ? Eigen::Vector3d(R.transpose() * p_dot) : Eigen::Vector3d::Zero();
  }
  if (!log.has_angular_velocity)
    x0.segment<3>(9) = euler_rate_matrix(x0[kPhi], x0[kTheta]).inverse() * euler_dot;
  return x0;
}

}  // namespace glidetrack
