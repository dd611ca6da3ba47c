// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/identification/synthetic_log.h"

#include <cmath>
#include <stdexcept>

#include "glidetrack/loop/log_layout.h"
#include "glidetrack/loop/input_schedule.h"
#include "glidetrack/loop/run_loop.h"
#include "glidetrack/util/random.h"

namespace glidetrack {

CsvTable synthetic_log(const Scenario& scenario, const SyntheticLogOptions& options) {
  const SensorNoise& n = options.noise;
  for (double s : {n.position, n.orientation, n.angular_rate})
    if (!(std::isfinite(s) && s >= 0.0)) throw std::invalid_argument("sensor noise must be finite and >= 0");
  const GliderModel model(scenario.vehicle);
  const InputSchedule schedule(scenario.inputs);
  InputSchedule::Cursor cursor = schedule.cursor();

  LogLayout layout;
  const BaseColumns base = BaseColumns::add(layout, scenario.settings.limits);
  LogRow row(layout);
  CsvTable table;
  std::vector<std::size_t> keep;  // the columns of the base row the log holds
  for (std::size_t c = 0; c < layout.size(); ++c) {
    const bool velocity = c == base.state.at[kV1] || c == base.state.at[kV2] || c == base.state.at[kV3];
    if (velocity && !options.body_velocity) continue;
    keep.push_back(c);
    table.header.push_back(layout.names()[c]);
  }
  Rng rng(options.seed);
  auto add_noise = [&](int first, double sigma) {
    for (int i = 0; i < 3; ++i) row[base.state.at[static_cast<std::size_t>(first + i)]] += sigma * rng.normal();
  };
  const SimulationResult result = run_simulation(
      model, scenario.settings, scenario.initial.x, scenario.initial.achieved,
      [&](double t, const Vector12&, const Input&) { return cursor.at(t); },
      [&](double t, const Vector12& x, const Input& achieved, const Input& cmd) {
        base.fill(row.data(), t, x, achieved, cmd);
        add_noise(kX, n.position);
        add_noise(kPhi, n.orientation);
        add_noise(kW1, n.angular_rate);
        std::vector<double> out;
        out.reserve(keep.size());
        for (std::size_t c : keep) out.push_back(row[c]);
        table.rows.push_back(std::move(out));
      });
  if (result.reason != StopReason::kCompleted)
    throw std::runtime_error(scenario.file + ": " + result.message);
  return table;
}

void write_csv_table(const CsvTable& table, const std::string& path) {
  CsvLog log(path, table.header);
  for (const std::vector<double>& r : table.rows) log.write_row(r.data(), r.size());
  log.close();
}

}  // namespace glidetrack
