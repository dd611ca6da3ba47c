// SPDX-License-Identifier: BSD-3-Clause
// Tables of static hydrodynamic loads, as a CFD study or a tow tank produces them
// (paper Sec. 5.2): one row per flow condition (V, alpha, beta, delta) with the six
// loads of Eq. (4) in the velocity frame. Body rates are zero in a static test, so the
// damping terms K_q1..3 of Eq. (4) do not appear in such a table.
//
// File format (CSV, header required, column order free, extra columns ignored):
//   V,alpha,beta,delta,D,Fs,L,M1,M2,M3
// V [m/s] > 0; alpha, beta, delta [rad]; D, Fs, L [N]; M1, M2, M3 [N m].
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "glidetrack/model/vehicle_params.h"
#include "glidetrack/util/constants.h"

namespace glidetrack {

/// One flow condition and the loads measured at it.
struct ForceSample {
  double V = 0.0;      ///< flow speed [m/s], > 0
  double alpha = 0.0;  ///< angle of attack [rad]
  double beta = 0.0;   ///< sideslip [rad]
  double delta = 0.0;  ///< tail angle [rad]
  double D = 0.0, Fs = 0.0, L = 0.0;    ///< drag, side force, lift [N]
  double M1 = 0.0, M2 = 0.0, M3 = 0.0;  ///< roll, pitch, yaw moments [N m]
};

/// The column names of a force table, in the order written.
const std::vector<std::string>& force_table_columns();

/// Reads a force table. Throws std::runtime_error naming the file, and where it applies
/// the row (line number) and column, for: a missing column, a value that is not a number
/// or not finite, a speed V <= 0, or a table with no rows.
std::vector<ForceSample> read_force_table(const std::string& path);

/// Writes a force table; values round-trip exactly (io/csv_log.h).
void write_force_table(const std::vector<ForceSample>& rows, const std::string& path);

/// How a synthetic table sweeps the flow conditions.
enum class SweepKind {
  kOneAtATime,  ///< the paper's sweeps: vary one of alpha, beta, delta with the other two at 0
  kGrid,        ///< every combination of the alpha, beta and delta grids (mixed sweeps)
};

/// Limits of a synthetic table: angles up to pi/2 (beyond, Eq. (4)'s fit is meaningless and the
/// loads overflow), speeds up to 100 m/s, at most kMaxForceTableRows rows.
inline constexpr double kMaxSweepAngle = kPi / 2;
inline constexpr double kMaxSweepSpeed = 100.0;
inline constexpr double kMaxForceTableRows = 1e6;

/// Flow conditions of a synthetic table and the measurement noise added to its loads.
struct ForceSweepSpec {
  std::vector<double> speeds = {0.2, 0.4};  ///< flow speeds [m/s], each > 0
  double alpha_max = 0.35;  ///< alpha swept over [-alpha_max, alpha_max] [rad], > 0
  double beta_max = 0.3;    ///< beta swept over [-beta_max, beta_max] [rad], > 0
  double delta_max = 1.0;   ///< delta swept over [-delta_max, delta_max] [rad], > 0
  int points = 15;          ///< grid points per swept angle, >= 3
  SweepKind kind = SweepKind::kOneAtATime;
  double force_noise = 0.0;   ///< standard deviation added to D, Fs, L [N], >= 0
  double moment_noise = 0.0;  ///< standard deviation added to M1, M2, M3 [N m], >= 0
  std::uint64_t seed = 1;     ///< seed of the noise (glidetrack::Rng)
};

/// The rows of the table of `spec`: speeds x points^3 for a grid, speeds x 3 points for the
/// one-at-a-time sweeps. A double, as a spec out of range can ask for more than a long holds.
double force_table_rows(const ForceSweepSpec& spec);

/// Throws std::invalid_argument naming the first field out of range.
void validate(const ForceSweepSpec& spec);

/// Loads of Eq. (4) (with zero body rates) at the flow conditions of `spec`, plus
/// independent Gaussian noise of the given standard deviations. Same spec, same rows.
std::vector<ForceSample> generate_force_table(const VehicleParams& vehicle, const ForceSweepSpec& spec);

}  // namespace glidetrack
