// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/loop/simulation_settings.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace glidetrack {

const char* integrator_name(IntegratorKind kind) { return kind == IntegratorKind::kRk4 ? "rk4" : "dopri5"; }

int substeps_per_control(const SimulationSettings& s) {
  const double ratio = s.control_period / s.dt;
  // validate() bounds the ratio by kMaxSubstepsPerControl; the guard keeps the cast defined.
  if (!(ratio >= 0.5 && ratio <= kMaxSubstepsPerControl + 0.5))
    throw std::invalid_argument("control period must hold 1 to 1000000 integration steps");
  return static_cast<int>(std::lround(ratio));
}

long control_periods(const SimulationSettings& s) {
  const double periods = s.duration / s.control_period;
  if (!(periods >= 0.0 && periods <= kMaxControlPeriods + 0.5))
    throw std::invalid_argument("duration must be at most 1000000000 control periods");
  return std::lround(periods);
}

void validate(const SimulationSettings& s) {
  if (!(std::isfinite(s.duration) && s.duration > 0.0)) throw std::invalid_argument("duration must be > 0");
  if (!(std::isfinite(s.dt) && s.dt > 0.0)) throw std::invalid_argument("integration step dt must be > 0");
  if (!(std::isfinite(s.control_period) && s.control_period > 0.0))
    throw std::invalid_argument("control period must be > 0");
  // Ratios are compared as doubles before any conversion: a ratio too large for an int, or
  // infinite (a subnormal step), must fail here rather than wrap or turn into NaN.
  const double ratio = s.control_period / s.dt;
  if (!(ratio >= 0.5 && ratio <= kMaxSubstepsPerControl + 0.5))
    throw std::invalid_argument("control period must hold 1 to 1000000 integration steps, got " +
                                std::to_string(ratio));
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio)
    throw std::invalid_argument("control period must be a whole multiple of the integration step");
  if (!(s.duration / s.control_period <= kMaxControlPeriods + 0.5))
    throw std::invalid_argument("duration must be at most 1000000000 control periods");
  validate(s.limits);
  if (!s.current_I.allFinite()) throw std::invalid_argument("the water current must be finite");
  if (s.integrator == IntegratorKind::kDopri5 && !s.current_I.isZero(0.0))
    throw std::invalid_argument("a water current needs the rk4 integrator");
  if (s.integrator == IntegratorKind::kDopri5 &&
      !(s.tolerances.abs >= kMinDopri5Tolerance && s.tolerances.abs <= 1.0 &&
        s.tolerances.rel >= kMinDopri5Tolerance && s.tolerances.rel <= 1.0))
    throw std::invalid_argument("Dormand-Prince tolerances must be in [1e-14, 1]");
}

}  // namespace glidetrack
