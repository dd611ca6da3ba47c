#include "glidetrack/simulation/simulation.h"

#include <stdexcept>

namespace glidetrack {

int first_non_finite(const Vector12& x) {
  for (int i = 0; i < 12; ++i)
    if (!std::isfinite(x[i])) return i;
  return -1;
}

int substeps_per_control(const SimulationSettings& s) {
  return static_cast<int>(std::lround(s.control_period / s.dt));
}

void validate(const SimulationSettings& s) {
  if (!(std::isfinite(s.duration) && s.duration > 0.0)) throw std::invalid_argument("duration must be > 0");
  if (!(std::isfinite(s.dt) && s.dt > 0.0)) throw std::invalid_argument("integration step dt must be > 0");
  if (!(std::isfinite(s.control_period) && s.control_period > 0.0))
    throw std::invalid_argument("control period must be > 0");
  const double ratio = s.control_period / s.dt;
  if (std::lround(ratio) < 1 || std::abs(ratio - static_cast<double>(std::lround(ratio))) > 1e-9 * ratio)
    throw std::invalid_argument("control period must be a whole multiple of the integration step");
  validate(s.limits);
  if (s.integrator == IntegratorKind::kDopri5 && !(s.tolerances.abs > 0.0 && s.tolerances.rel > 0.0))
    throw std::invalid_argument("Dormand-Prince tolerances must be > 0");
}

}  // namespace glidetrack
