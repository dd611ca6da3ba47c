// SPDX-License-Identifier: BSD-3-Clause
// The README's library example: the proposed controller tracks the Sec. 4.2 linear glide.
// It checks what Table 2 and docs/reproduction.md state: the RMS planar error is below the
// paper's 2.09 m and the error at 600 s is under 0.3 m.
#include <cmath>
#include <cstdio>

#include "glidetrack/control/backstepping.h"
#include "glidetrack/references/paper_references.h"
#include "glidetrack/simulation/tracking.h"
#include "glidetrack/util/constants.h"

int main() {
  glidetrack::GliderModel model(glidetrack::miniglider_params());
  glidetrack::BacksteppingConfig cfg;  // full law, turn-rate yaw, Sec. 4.1 gains
  cfg.errors.c = glidetrack::kPi / 9;  // the proposed design; 0 gives the baseline
  glidetrack::BacksteppingController controller(model, cfg);
  glidetrack::TrackingRunSettings run;  // 600 s, RK4 and control at 100 Hz
  run.x0[glidetrack::kV1] = 0.05;
  auto result = glidetrack::run_tracking(model, controller, glidetrack::linear_glide_reference(), run, nullptr);
  std::printf("RMS e_rho %.3f m, final e_rho %.3f m\n", result.metrics.e_rho, result.metrics.final_e_rho);
  const bool ok = result.metrics.e_rho < 2.092 && result.metrics.final_e_rho < 0.3;
  std::printf("%s\n", ok ? "checks passed" : "CHECKS FAILED");
  return ok ? 0 : 1;
}
