// SPDX-License-Identifier: BSD-3-Clause
// Synthetic identification data: an open-loop scenario (io/scenario_file.h) simulated exactly
// as `glidetrack simulate` does, with Gaussian sensor noise added to the channels a robot
// measures (Sec. 5.3: position from the AprilTag/depth filter, attitude and body rates from
// the IMU). Used to check, before going to the tank, which parameters a set of manoeuvres can
// identify, and by the tests of the identification itself.
#pragma once

#include <cstdint>
#include <string>

#include "glidetrack/io/csv_log.h"
#include "glidetrack/io/scenario_file.h"
#include "glidetrack/util/constants.h"

namespace glidetrack {

/// Standard deviations of white measurement noise, each >= 0.
struct SensorNoise {
  double position = 0.05;                       ///< x, y, z [m]
  double orientation = kRadPerDeg;              ///< phi, theta, psi [rad] (1 deg)
  double angular_rate = 0.01;                   ///< w1, w2, w3 [rad/s]
};

struct SyntheticLogOptions {
  SensorNoise noise;
  std::uint64_t seed = 1;      ///< noise seed (glidetrack::Rng)
  bool body_velocity = false;  ///< also write v1, v2, v3 (noise-free); a robot rarely measures them
};

/// Simulates `scenario` and returns its log in the log.csv format (loop/log_layout.h), without
/// v1..v3 unless asked, with noise on x, y, z, phi, theta, psi, w1, w2, w3. The inputs and
/// commands are written exactly. Throws std::runtime_error if the simulation turns non-finite.
CsvTable synthetic_log(const Scenario& scenario, const SyntheticLogOptions& options);

/// Writes a table as CSV; values round-trip exactly (io/csv_log.h).
void write_csv_table(const CsvTable& table, const std::string& path);

}  // namespace glidetrack
