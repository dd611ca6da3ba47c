// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/loop/run_loop.h"

namespace glidetrack {

int first_non_finite(const Vector12& x) {
  for (int i = 0; i < 12; ++i)
    if (!std::isfinite(x[i])) return i;
  return -1;
}

std::string non_finite_message(double t, const std::string& what) {
  return "non-finite " + what + " at t = " + std::to_string(t) + " s; run stopped";
}

}  // namespace glidetrack
