// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/identification/trajectory_cost.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "glidetrack/model/glider_model.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/model/steady_glide.h"

namespace glidetrack {

void validate(const CostWeights& w) {
  for (double v : {w.position, w.orientation, w.angular_velocity})
    if (!(std::isfinite(v) && v >= 0.0)) throw std::invalid_argument("cost weights must be finite and >= 0");
  if (w.position == 0.0 && w.orientation == 0.0 && w.angular_velocity == 0.0)
    throw std::invalid_argument("at least one cost weight must be > 0");
}

namespace {

// Actuators that reach any command within one step: the replay applies the logged values. Only
// the channels the vehicle has move; the others stay at 0, as in the run that made the log.
ActuatorLimits unlimited_actuators(const ActuatorLimits& vehicle) {
  ActuatorLimits l;
  l.m0 = {-1e6, 1e6, 1e12};
  l.rp1 = {-1e6, 1e6, 1e12};
  l.delta = {-1e6, 1e6, 1e12, 0.0, vehicle.delta.used};
  l.gamma = {-1e6, 1e6, 1e12, 0.0, vehicle.gamma.used};
  return l;
}

std::vector<ScheduleRow> input_rows(const FlightLog& log, InputHold hold) {
  // Rows on the nominal grid k * h, so run_simulation's control instants land on them exactly.
  std::vector<ScheduleRow> rows(log.size());
  for (std::size_t k = 0; k < log.size(); ++k) {
    rows[k].t = static_cast<double>(k) * log.sample_period;
    const Input& a = log.u[k];
    if (hold == InputHold::kMidpoint && k + 1 < log.size()) {
      const Input& b = log.u[k + 1];
      rows[k].u = {0.5 * (a.m0 + b.m0), 0.5 * (a.rp1 + b.rp1), 0.5 * (a.delta + b.delta), 0.5 * (a.gamma + b.gamma)};
    } else {
      rows[k].u = a;
    }
  }
  return rows;
}

// Horizontal rotation direction of a point q relative to p0: d(Rz(eps) q)/d(eps) at eps = 0.
Eigen::Vector3d yaw_direction(const Eigen::Vector3d& q) { return {-q[1], q[0], 0.0}; }

// Weighted squared error of one replay as a quadratic in u = (shift, eps):
//   f(u) = s0 + 2 b.u + u^T A u.
struct PoseQuadratic {
  double s0 = 0.0;
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();

  void add(const CostWeights& w, const Eigen::Vector3d& p0, const Vector12& x, const Vector12& m) {
    const Eigen::Vector3d ep = x.head<3>() - m.head<3>();
    const Eigen::Vector3d eo(wrap_angle(x[kPhi] - m[kPhi]), wrap_angle(x[kTheta] - m[kTheta]),
                             wrap_angle(x[kPsi] - m[kPsi]));
    const Eigen::Vector3d ew = x.segment<3>(9) - m.segment<3>(9);
    const Eigen::Vector3d j = yaw_direction(x.head<3>() - p0);
    s0 += w.position * ep.squaredNorm() + w.orientation * eo.squaredNorm() + w.angular_velocity * ew.squaredNorm();
    A.topLeftCorner<3, 3>().diagonal().array() += w.position;
    A.topRightCorner<3, 1>() += w.position * j;
    A(3, 3) += w.position * j.squaredNorm() + w.orientation;
    b.head<3>() += w.position * ep;
    b[3] += w.position * j.dot(ep) + w.orientation * eo[2];
  }

  // The minimising u (zero if not asked for or not determined).
  PoseCorrection solve(const CostWeights& w, bool estimate) const {
    PoseCorrection pc;
    if (!estimate) return pc;
    Eigen::Matrix4d Af = A;
    Af.bottomLeftCorner<1, 3>() = A.topRightCorner<3, 1>().transpose();
    if (w.position == 0.0) {
      if (Af(3, 3) > 0.0) pc.yaw = -b[3] / Af(3, 3);
      return pc;
    }
    const Eigen::Vector4d u = -Af.fullPivHouseholderQr().solve(b);
    if (!u.allFinite()) return pc;
    pc.shift = u.head<3>();
    pc.yaw = u[3];
    return pc;
  }

  double value(const PoseCorrection& pc) const {
    const Eigen::Vector4d u(pc.shift[0], pc.shift[1], pc.shift[2], pc.yaw);
    Eigen::Matrix4d Af = A;
    Af.bottomLeftCorner<1, 3>() = A.topRightCorner<3, 1>().transpose();
    return s0 + 2.0 * b.dot(u) + u.dot(Af * u);
  }
};

void apply_pose(const PoseCorrection& pc, const Eigen::Vector3d& p0, Vector12& x) {
  x.head<3>() += pc.shift + pc.yaw * yaw_direction(x.head<3>() - p0);
  x[kPsi] += pc.yaw;
}

}  // namespace

TrajectoryCost::TrajectoryCost(std::vector<FlightLog> logs, const CostWeights& weights,
                               const ReplaySettings& settings)
    : weights_(weights), initial_source_(settings.initial.source), estimate_pose_(settings.estimate_initial_pose) {
  validate(weights);
  if (!(std::isfinite(settings.max_step) && settings.max_step > 0.0))
    throw std::invalid_argument("replay max_step must be > 0");
  if (!(std::isfinite(settings.initial.window) && settings.initial.window >= 0.0))
    throw std::invalid_argument("initial-state window must be >= 0");
  if (logs.empty()) throw std::invalid_argument("trajectory cost: needs at least one log");
  for (FlightLog& log : logs) {
    if (weights.position > 0.0 && !log.has_position)
      throw DataError(log.source + ": missing columns x, y, z, needed because the position weight is > 0");
    if (weights.angular_velocity > 0.0 && !log.has_angular_velocity)
      throw DataError(log.source + ": missing columns w1, w2, w3, needed because the angular-velocity weight is > 0");
    if (initial_source_ == InitialStateSource::kSteadyGlide && std::abs(log.u.front().delta) > kStraightGlideDelta)
      throw DataError(csv_location(log.source, log.first_line, "delta") + ": the log starts with delta = " +
                      std::to_string(log.u.front().delta) +
                      " rad; a steady-glide initial state needs a straight glide (|delta| <= 0.01 rad)");
    if (initial_source_ == InitialStateSource::kSteadyGlide && std::abs(log.u.front().gamma) > kStraightGlideGamma)
      throw DataError(csv_location(log.source, log.first_line, "gamma") + ": the log starts with gamma = " +
                      std::to_string(log.u.front().gamma) +
                      " rad; a steady-glide initial state needs a straight glide (|gamma| <= 0.01 rad)");
    SimulationSettings s;
    const double h = log.sample_period;
    const int substeps = static_cast<int>(std::ceil(h / settings.max_step - 1e-9));
    s.control_period = h;
    s.dt = h / static_cast<double>(std::max(1, substeps));
    s.duration = static_cast<double>(log.size() - 1) * h;
    s.integrator = IntegratorKind::kRk4;
    s.limits = unlimited_actuators(ActuatorLimits::paper());  // each replay sets the vehicle's channels
    validate(s);
    const Vector12 x0 = estimate_initial_state(log, settings.initial);
    InputSchedule schedule(input_rows(log, settings.hold));
    samples_ += log.size();
    prepared_.push_back({std::move(log), x0, std::move(schedule), s});
  }
}

template <typename OnSample>
std::size_t TrajectoryCost::replay(const VehicleParams& p, std::size_t i, OnSample&& on_sample) const {
  const Prepared& L = prepared_[i];
  const GliderModel model(p);
  Vector12 x0 = L.x0;
  if (initial_source_ == InitialStateSource::kSteadyGlide) {
    const Input& u0 = L.log.u.front();
    const SteadyGlideResult glide = solve_steady_glide(model, u0.m0, u0.rp1);
    if (!glide) return 0;  // this vehicle cannot glide steadily with the logged inputs
    x0 = glide.glide->state(L.x0.head<3>(), L.x0[kPsi]);
  }
  SimulationSettings settings = L.settings;
  settings.limits = unlimited_actuators(p.actuators);
  InputSchedule::Cursor cursor = L.schedule.cursor();
  std::size_t k = 0;
  run_simulation(
      model, settings, x0, L.schedule.rows().front().u,
      [&](double t, const Vector12&, const Input&) { return cursor.at(t); },
      [&](double, const Vector12& x, const Input&, const Input&) {
        if (k < L.log.size()) on_sample(k, x);
        ++k;
      });
  return std::min(k, L.log.size());
}

double TrajectoryCost::log_sum(const VehicleParams& p, std::size_t i, PoseCorrection* pose) const {
  const Prepared& L = prepared_[i];
  const Eigen::Vector3d p0 = L.x0.head<3>();
  PoseQuadratic q;
  const std::size_t reached = replay(p, i, [&](std::size_t k, const Vector12& x) { q.add(weights_, p0, x, L.log.x[k]); });
  const PoseCorrection pc = q.solve(weights_, estimate_pose_);
  if (pose) *pose = pc;
  return q.value(pc) + kDivergedSampleCost * static_cast<double>(L.log.size() - reached);
}

double TrajectoryCost::operator()(const VehicleParams& p) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < prepared_.size(); ++i) sum += log_sum(p, i, nullptr);
  return sum / static_cast<double>(samples_);
}

double TrajectoryCost::log_cost(const VehicleParams& p, std::size_t i) const {
  return log_sum(p, i, nullptr) / static_cast<double>(prepared_[i].log.size());
}

std::vector<Vector12> TrajectoryCost::simulate(const VehicleParams& p, std::size_t i, PoseCorrection* pose) const {
  const Prepared& L = prepared_[i];
  const Eigen::Vector3d p0 = L.x0.head<3>();
  std::vector<Vector12> out(L.log.size(), Vector12::Constant(std::numeric_limits<double>::quiet_NaN()));
  PoseQuadratic q;
  const std::size_t reached = replay(p, i, [&](std::size_t k, const Vector12& x) {
    out[k] = x;
    q.add(weights_, p0, x, L.log.x[k]);
  });
  const PoseCorrection pc = q.solve(weights_, estimate_pose_);
  for (std::size_t k = 0; k < reached; ++k) apply_pose(pc, p0, out[k]);
  if (pose) *pose = pc;
  return out;
}

void TrajectoryCost::residuals(const VehicleParams& p, Eigen::VectorXd& r) const {
  r.resize(residual_size());
  const double sw[3] = {std::sqrt(weights_.position), std::sqrt(weights_.orientation),
                        std::sqrt(weights_.angular_velocity)};
  // Samples a diverged replay did not reach: the penalty spread over their nine entries.
  const double fill = std::sqrt(kDivergedSampleCost / 9.0);
  Eigen::Index o = 0;
  for (std::size_t i = 0; i < prepared_.size(); ++i) {
    const FlightLog& log = prepared_[i].log;
    const std::vector<Vector12> sim = simulate(p, i);
    for (std::size_t k = 0; k < log.size(); ++k, o += 9) {
      const Vector12& x = sim[k];
      const Vector12& m = log.x[k];
      if (!x.allFinite()) {
        r.segment<9>(o).setConstant(fill);
        continue;
      }
      for (int j = 0; j < 3; ++j) {
        r[o + j] = sw[0] * (x[j] - m[j]);
        r[o + 3 + j] = sw[1] * wrap_angle(x[3 + j] - m[3 + j]);
        r[o + 6 + j] = sw[2] * (x[9 + j] - m[9 + j]);
      }
    }
  }
}

ReplayErrors TrajectoryCost::errors(const VehicleParams& p, std::size_t i) const {
  const FlightLog& log = prepared_[i].log;
  const std::vector<Vector12> sim = simulate(p, i);
  double sp = 0.0, so = 0.0, sw = 0.0;
  std::size_t reached = 0;
  for (std::size_t k = 0; k < log.size(); ++k) {
    const Vector12& x = sim[k];
    if (!x.allFinite()) break;
    const Vector12& m = log.x[k];
    sp += (x.head<3>() - m.head<3>()).squaredNorm();
    for (int j = 3; j < 6; ++j) so += std::pow(wrap_angle(x[j] - m[j]), 2);
    sw += (x.segment<3>(9) - m.segment<3>(9)).squaredNorm();
    ++reached;
  }
  ReplayErrors e;
  e.samples = static_cast<long>(reached);
  e.diverged = reached < log.size();
  const double n = 3.0 * static_cast<double>(std::max<std::size_t>(reached, 1));
  e.position = log.has_position ? std::sqrt(sp / n) : std::numeric_limits<double>::quiet_NaN();
  e.orientation = std::sqrt(so / n);
  e.angular_velocity = log.has_angular_velocity ? std::sqrt(sw / n) : std::numeric_limits<double>::quiet_NaN();
  return e;
}

}  // namespace glidetrack
