// SPDX-License-Identifier: BSD-3-Clause
// Every controller preset returns finite commands within the actuator range for any finite
// state estimate and reference sample, however absurd: huge and tiny values, pitch at the
// Euler-angle limit, a glider at rest. A law's memory (filters, integrators) survives them too.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <ostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "glidetrack/control/controller_config.h"
#include "glidetrack/io/config_reader.h"
#include "glidetrack/model/glider_model.h"
#include "glidetrack/model/vehicle_params.h"
#include "glidetrack/util/constants.h"

namespace glidetrack {
namespace {

// 10^5 states per preset. GLIDETRACK_TEST_PROPERTY_STATES sets another count: the sanitized and
// emulated runs of the test command take 10^4, which still draws every kind of absurd input
// thousands of times, at a tenth of the cost, which the sanitizers raise about thirtyfold and
// qemu about tenfold.
int states_per_preset() {
  const char* s = std::getenv("GLIDETRACK_TEST_PROPERTY_STATES");
  const long n = s ? std::strtol(s, nullptr, 10) : 0;
  return n > 0 && n <= 10000000 ? static_cast<int>(n) : 100000;
}
constexpr double kHalfPi = kPi / 2;

struct PresetCase {
  std::string file;
  std::string name;
};

void PrintTo(const PresetCase& c, std::ostream* os) { *os << c.file << ": " << c.name; }

std::vector<PresetCase> all_presets() {
  std::vector<PresetCase> out;
  for (const char* file : {"config/controllers/simulation.yaml", "config/controllers/experiment.yaml"}) {
    const ConfigNode root = ConfigNode::load_file(std::string(GLIDETRACK_SOURCE_DIR) + "/" + file);
    for (const std::string& name : root.at("controllers").keys()) out.push_back({file, name});
  }
  return out;
}

// One value of a state or reference component: ordinary, huge, tiny, zero or at the edge of
// the double range, chosen at random.
double adversarial(std::mt19937_64& rng, double scale) {
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double sign = u(rng) < 0.0 ? -1.0 : 1.0;
  switch (kind(rng)) {
    case 0: return sign * std::numeric_limits<double>::max();
    case 1: return sign * 1e300 * (1.0 + std::abs(u(rng)));
    case 2: return sign * std::numeric_limits<double>::denorm_min();
    case 3: return sign * 1e-300;
    case 4: return 0.0;
    case 5: return sign * 1e6 * scale * std::abs(u(rng));
    default: return scale * u(rng);
  }
}

State random_state(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> kind(0, 4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s;
  const double scales[12] = {10, 10, 10, 3, 1.5, 3, 0.1, 0.05, 0.05, 0.5, 0.5, 0.5};
  for (int i = 0; i < 12; ++i) s.x[i] = adversarial(rng, scales[i]);
  switch (kind(rng)) {
    case 0: {  // pitch at the Euler-angle limit, from either side
      const double eps[] = {1e-3, 1e-9, 1e-15, 0.0};
      s.x[kTheta] = (u(rng) < 0.0 ? -1.0 : 1.0) * (kHalfPi - eps[std::uniform_int_distribution<int>(0, 3)(rng)]);
      break;
    }
    case 1:  // a glider at rest, or nearly
      for (int i = kV1; i <= kW3; ++i) s.x[i] = 1e-12 * u(rng);
      break;
    case 2:  // an ordinary glide with one absurd component
      for (int i = 0; i < 12; ++i) s.x[i] = scales[i] * u(rng);
      s.x[std::uniform_int_distribution<int>(0, 11)(rng)] = adversarial(rng, 1e3);
      break;
    default:
      break;
  }
  return s;
}

ReferenceSample random_reference(std::mt19937_64& rng) {
  ReferenceSample r;
  const double scales[4] = {10, 10, 10, 0.8};
  for (int i = 0; i < 4; ++i) {
    r.P[i] = adversarial(rng, scales[i]);
    r.P_dot[i] = adversarial(rng, 0.05);
    r.P_ddot[i] = adversarial(rng, 0.001);
  }
  return r;
}

bool within(const ChannelLimits& c, double v) { return std::isfinite(v) && v >= c.min && v <= c.max; }

class HardenedLaws : public ::testing::TestWithParam<PresetCase> {};

TEST_P(HardenedLaws, EveryCommandIsFiniteAndWithinRangeForAnyFiniteInput) {
  const GliderModel model(miniglider_params());
  const ActuatorLimits limits = ActuatorLimits::paper();
  const ConfigNode root = ConfigNode::load_file(std::string(GLIDETRACK_SOURCE_DIR) + "/" + GetParam().file);
  auto controller = make_controller(read_controller_presets(root, {GetParam().name}, limits).front(), model);
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int bad = 0;
  const int states = states_per_preset();
  for (int k = 0; k < states; ++k) {
    // Given any finite estimate, reference sample and achieved inputs
    const State x = random_state(rng);
    const ReferenceSample ref = random_reference(rng);
    ControlContext ctx;
    ctx.achieved = {limits.m0.min + u01(rng) * (limits.m0.max - limits.m0.min),
                    limits.rp1.min + u01(rng) * (limits.rp1.max - limits.rp1.min),
                    limits.delta.min + u01(rng) * (limits.delta.max - limits.delta.min)};
    ctx.period = u01(rng) < 0.5 ? 0.1 : 0.01;
    if (k % 1000 == 0) controller->reset();  // from a fresh law too, not only from one that has seen it all
    // When the law computes (its memory carried from one absurd input to the next)
    const Input c = controller->compute(x, ref, 0.1 * k, ctx);
    // Then every command is finite and within its range
    if (!(within(limits.m0, c.m0) && within(limits.rp1, c.rp1) && within(limits.delta, c.delta))) {
      if (++bad <= 5)
        ADD_FAILURE() << GetParam().name << ": state " << x.x.transpose() << " ref " << ref.P.transpose() << " -> "
                      << c.m0 << ", " << c.rp1 << ", " << c.delta;
    }
  }
  EXPECT_EQ(bad, 0);
  // And after all that, an ordinary glide gets an ordinary, finite command
  State glide;
  glide.x << 0, 0, 1, 0, -0.5, 0, 0.05, 0, 0.01, 0, 0, 0;
  ReferenceSample ref;
  ref.P << 0.5, 0, 1.2, -0.5;
  ref.P_dot << 0.03, 0, 0.02, 0;
  const Input c = controller->compute(glide, ref, 0.0, ControlContext{});
  EXPECT_TRUE(within(limits.m0, c.m0) && within(limits.rp1, c.rp1) && within(limits.delta, c.delta));
}

INSTANTIATE_TEST_SUITE_P(EveryPreset, HardenedLaws, ::testing::ValuesIn(all_presets()),
                         [](const ::testing::TestParamInfo<PresetCase>& p) {
                           std::string n = (p.param.file.find("simulation") != std::string::npos ? "simulation_"
                                                                                                       : "experiment_") +
                                           p.param.name;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace glidetrack
