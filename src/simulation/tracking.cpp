// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/simulation/tracking.h"

#include <cmath>
#include <limits>
#include <optional>

#include "glidetrack/loop/control_cycle.h"
#include "glidetrack/loop/log_layout.h"
#include "glidetrack/util/format.h"

namespace glidetrack {

void TrackingMetricsAccumulator::add(const TrackingErrors& e) {
  s_ez_ += e.e_z * e.e_z;
  s_erho_ += e.e_rho * e.e_rho;
  s_eth_ += e.e_theta * e.e_theta;
  s_xi_ += e.xi * e.xi;
  m_.final_e_rho = e.e_rho;
  m_.max_e_rho = std::max(m_.max_e_rho, e.e_rho);
  ++m_.samples;
}

TrackingMetrics TrackingMetricsAccumulator::result() const {
  TrackingMetrics m = m_;
  if (m.samples == 0) {
    // A run that stopped before its first sample has no errors to report, not zero errors.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    m.e_z = m.e_rho = m.e_theta = m.xi = m.final_e_rho = m.max_e_rho = nan;
  } else {
    const double n = static_cast<double>(m.samples);
    m.e_z = std::sqrt(s_ez_ / n);
    m.e_rho = std::sqrt(s_erho_ / n);
    m.e_theta = std::sqrt(s_eth_ / n);
    m.xi = std::sqrt(s_xi_ / n);
  }
  return m;
}

namespace {

// The columns of a tracking log, made only for a run that logs: a run without a log allocates nothing.
struct TrackingLog {
  explicit TrackingLog(const ActuatorLimits& limits) : base(BaseColumns::add(layout, limits)) {}
  LogLayout layout;
  BaseColumns base;
  TrackingColumns tracking = TrackingColumns::add(layout);
  LogRow row{layout};
};

// The closed loop of both run_tracking() overloads: the plant and a control cycle fed the true
// state. `write_row(row)` receives every log row, or nothing when `logging` is false.
template <typename WriteRow>
TrackingResult track(const GliderModel& plant_model, Controller& controller, const Reference& reference,
                     const TrackingRunSettings& settings, bool logging, WriteRow&& write_row) {
  std::optional<TrackingLog> log;
  if (logging) log.emplace(settings.sim.limits);
  TrackingMetricsAccumulator metrics;
  ActuatorUseAccumulator use(settings.sim.limits);
  ControlCycle cycle(controller, reference, settings.sim.limits, settings.sim.control_period);
  PlantSimulator plant(plant_model, PlantSettings::of(settings.sim),
                       WaterCurrent(CurrentModel::steady(settings.sim.current_I), Rng(), settings.sim.dt));
  State truth;
  truth.x = settings.x0;
  cycle.reset(truth, settings.u0);
  plant.reset(settings.x0, settings.u0);

  auto policy = [&](double t, const Vector12& x, const Input& achieved) {
    truth.x = x;
    cycle.observe(0.0, achieved, &truth);
    return cycle.act(t, achieved).command;
  };
  auto sink = [&](double t, const Vector12& x, const Input& achieved, const Input& cmd, bool euler_limit) {
    const ReferenceSample& ref = cycle.result().reference;
    const TrackingErrors e = tracking_errors(x[kX], x[kY], x[kZ], x[kTheta], x[kPsi], ref.P[0], ref.P[1], ref.P[2],
                                             ref.P[3], settings.metric_errors);
    metrics.add(e);
    use.add(t, achieved);
    if (log) {
      log->base.fill(log->row.data(), t, x, achieved, cmd);
      log->tracking.fill(log->row.data(), ref, e, euler_limit);
      write_row(log->row);
    }
  };
  TrackingResult out;
  out.run = run_loop(plant, settings.sim, policy, sink, [](double) {});
  out.metrics = metrics.result();
  out.actuators = use.result();
  // A finite state can still square to infinity (a start 1e200 m off the reference): a run
  // whose metrics are not finite has failed, and is never reported as completed.
  const TrackingMetrics& m = out.metrics;
  const char* bad = !std::isfinite(m.e_z)       ? "e_z"
                    : !std::isfinite(m.e_rho)   ? "e_rho"
                    : !std::isfinite(m.e_theta) ? "e_theta"
                    : !std::isfinite(m.xi)      ? "xi"
                    : !std::isfinite(m.max_e_rho) ? "max_e_rho"
                                                  : nullptr;
  if (bad && out.run.reason == StopReason::kCompleted) {
    out.run.reason = StopReason::kNonFinite;
    out.run.message = std::string("non-finite tracking metric ") + bad + " at the end of the run (t = " +
                      shortest_decimal(out.run.t_end) + " s); run failed";
  }
  return out;
}

}  // namespace

TrackingResult run_tracking(const GliderModel& plant, Controller& controller, const Reference& reference,
                            const TrackingRunSettings& settings, CsvLog* log) {
  TrackingResult out = track(plant, controller, reference, settings, log != nullptr,
                             [&](const LogRow& row) { log->write_row(row.data(), row.size()); });
  if (log) log->flush();
  return out;
}

TrackingResult run_tracking(const GliderModel& plant, Controller& controller, const Reference& reference,
                            const TrackingRunSettings& settings, std::vector<double>& rows,
                            const std::function<void(long rows)>& on_row) {
  const std::size_t columns = tracking_log_columns(settings.sim.limits).size();
  rows.clear();
  rows.reserve(static_cast<std::size_t>(control_periods(settings.sim) + 1) * columns);
  return track(plant, controller, reference, settings, true, [&](const LogRow& row) {
    rows.insert(rows.end(), row.data(), row.data() + row.size());
    if (on_row) on_row(static_cast<long>(rows.size() / columns));
  });
}

}  // namespace glidetrack
