// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/identification/force_table.h"

#include <cmath>
#include <stdexcept>

#include "glidetrack/io/csv_log.h"
#include "glidetrack/model/hydrodynamics.h"
#include "glidetrack/util/random.h"

namespace glidetrack {

const std::vector<std::string>& force_table_columns() {
  static const std::vector<std::string> columns = {"V", "alpha", "beta", "delta", "D",
                                                   "Fs", "L", "M1", "M2", "M3"};
  return columns;
}

std::vector<ForceSample> read_force_table(const std::string& path) {
  const std::vector<std::string>& names = force_table_columns();
  const CsvTable t = read_csv(path, names);
  if (t.rows.empty()) throw CsvError(path, 0, "", "expected rows of loads after the header, got none");
  int index[10];
  for (std::size_t c = 0; c < names.size(); ++c) index[c] = t.column(names[c]);
  std::vector<ForceSample> rows;
  rows.reserve(t.rows.size());
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    double v[10];
    for (std::size_t c = 0; c < names.size(); ++c) {
      v[c] = t.rows[r][static_cast<std::size_t>(index[c])];
      if (!std::isfinite(v[c])) throw CsvError(path, t.line_of(r), names[c], "expected a finite value");
    }
    if (!(v[0] > 0.0))
      throw CsvError(path, t.line_of(r), "V", "expected a flow speed > 0, got " + std::to_string(v[0]));
    rows.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9]});
  }
  return rows;
}

void write_force_table(const std::vector<ForceSample>& rows, const std::string& path) {
  CsvLog log(path, force_table_columns());
  for (const ForceSample& s : rows) {
    const double v[10] = {s.V, s.alpha, s.beta, s.delta, s.D, s.Fs, s.L, s.M1, s.M2, s.M3};
    log.write_row(v, 10);
  }
  log.close();
}

double force_table_rows(const ForceSweepSpec& spec) {
  const double n = static_cast<double>(spec.points);
  return static_cast<double>(spec.speeds.size()) * (spec.kind == SweepKind::kGrid ? n * n * n : 3.0 * n);
}

void validate(const ForceSweepSpec& spec) {
  if (spec.speeds.empty()) throw std::invalid_argument("force sweep: needs at least one speed");
  for (double V : spec.speeds)
    if (!(V > 0.0 && V <= kMaxSweepSpeed)) throw std::invalid_argument("force sweep: every speed must be in (0, 100] m/s");
  auto angle = [](double v, const char* name) {
    if (!(v > 0.0 && v <= kMaxSweepAngle))
      throw std::invalid_argument(std::string("force sweep: ") + name + " must be in (0, pi/2] rad");
  };
  angle(spec.alpha_max, "alpha_max");
  angle(spec.beta_max, "beta_max");
  angle(spec.delta_max, "delta_max");
  if (spec.points < 3) throw std::invalid_argument("force sweep: points must be >= 3");
  const double rows = force_table_rows(spec);
  if (rows > kMaxForceTableRows)
    throw std::invalid_argument("force sweep: " + std::to_string(static_cast<long>(rows)) +
                                " rows (speeds x points^3 for a grid, x 3 points for sweeps), more than the limit of 1000000");
  if (!(std::isfinite(spec.force_noise) && spec.force_noise >= 0.0))
    throw std::invalid_argument("force sweep: force_noise must be >= 0");
  if (!(std::isfinite(spec.moment_noise) && spec.moment_noise >= 0.0))
    throw std::invalid_argument("force sweep: moment_noise must be >= 0");
}

namespace {
std::vector<double> symmetric_grid(double max, int n) {
  std::vector<double> g(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) g[static_cast<std::size_t>(i)] = -max + 2.0 * max * i / (n - 1);
  return g;
}
}  // namespace

std::vector<ForceSample> generate_force_table(const VehicleParams& vehicle, const ForceSweepSpec& spec) {
  validate(spec);
  validate(vehicle);
  const std::vector<double> a = symmetric_grid(spec.alpha_max, spec.points);
  const std::vector<double> b = symmetric_grid(spec.beta_max, spec.points);
  const std::vector<double> d = symmetric_grid(spec.delta_max, spec.points);
  std::vector<ForceSample> rows;
  auto add = [&](double V, double alpha, double beta, double delta) {
    const FlowAngles flow{V, alpha, beta};
    const HydroLoads h = hydro_loads(vehicle.hydro, vehicle.rho, vehicle.S, flow, delta, Eigen::Vector3d::Zero());
    rows.push_back({V, alpha, beta, delta, h.D, h.Fs, h.L, h.M1, h.M2, h.M3});
  };
  for (double V : spec.speeds) {
    if (spec.kind == SweepKind::kOneAtATime) {
      for (double x : a) add(V, x, 0.0, 0.0);
      for (double x : b) add(V, 0.0, x, 0.0);
      for (double x : d) add(V, 0.0, 0.0, x);
    } else {
      for (double xa : a)
        for (double xb : b)
          for (double xd : d) add(V, xa, xb, xd);
    }
  }
  if (spec.force_noise > 0.0 || spec.moment_noise > 0.0) {
    Rng rng(spec.seed);
    for (ForceSample& s : rows) {
      s.D += spec.force_noise * rng.normal();
      s.Fs += spec.force_noise * rng.normal();
      s.L += spec.force_noise * rng.normal();
      s.M1 += spec.moment_noise * rng.normal();
      s.M2 += spec.moment_noise * rng.normal();
      s.M3 += spec.moment_noise * rng.normal();
    }
  }
  return rows;
}

}  // namespace glidetrack
