// SPDX-License-Identifier: BSD-3-Clause
// The benchmark's case generator (docs/benchmark.md, "The case generator"): a reference of one
// of the families in any heading and sense of turn, an initial offset and heading error, a
// perturbed plant and optionally a water current, all drawn for one case from its own random
// stream Rng::stream(split seed, case index).
#pragma once

#include <memory>
#include <string>

#include "glidetrack/model/vehicle_params.h"
#include "glidetrack/references/reference.h"
#include "glidetrack/simulation/benchmark_spec.h"
#include "glidetrack/simulation/plant.h"
#include "glidetrack/simulation/tracking.h"
#include "glidetrack/util/random.h"

namespace glidetrack {

/// One generated case: everything a run needs.
struct BenchmarkCase {
  long index = 0;
  std::string id;  ///< "<split>-<index, 6 digits>"
  ReferenceFamily family = ReferenceFamily::kStraight;
  std::string description;  ///< the drawn shape, e.g. "helix R 6.2 m, sink 0.021 m/s, left"
  std::shared_ptr<const Reference> reference;
  PlantPerturbation perturbation;
  VehicleParams plant;
  TrackingRunSettings run;  ///< duration of the family, current, start state, metric errors
  double offset = 0.0;         ///< horizontal start offset [m]
  double depth_offset = 0.0;   ///< [m]
  double heading_error = 0.0;  ///< [rad]
  double current_speed = 0.0;  ///< [m/s]
};

/// The plant of a case: every identifiable parameter of the vehicle scaled by a factor drawn
/// uniformly in [1 - r, 1 + r] from `rng`, r the spread of its group in `draws`.
PlantPerturbation draw_perturbation(const VehicleParams& vehicle, const CaseDraws& draws, Rng& rng);

/// Case `index` of a split; the same for given spec, split and index, whatever else runs.
BenchmarkCase generate_case(const BenchmarkSpec& spec, Split split, long index);

}  // namespace glidetrack
