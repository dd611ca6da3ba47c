// SPDX-License-Identifier: BSD-3-Clause
// Robot runtime costs (docs/robot.md, "Performance"): one full control cycle without the
// socket -- parse the five reply lines of a cycle, update the estimator, run the controller and
// the failsafe checks, format the actuator command -- and the parsing part alone. The replies
// are what sim-robot sends for a glide in the tank (sensor models, 9 significant digits).
#include <benchmark/benchmark.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "glidetrack/control/controller_config.h"
#include "glidetrack/estimation/paper_estimator.h"
#include "glidetrack/estimation/sensor_suite.h"
#include "glidetrack/references/paper_references.h"
#include "glidetrack/robot/robot_cycle.h"
#include "glidetrack/robot/text_protocol.h"

using namespace glidetrack;

namespace {

std::string source(const std::string& rel) { return std::string(GLIDETRACK_SOURCE_DIR) + "/" + rel; }

constexpr int kCycles = 64;

// The reply lines of kCycles consecutive cycles of a glide past the x_max wall's tags.
std::vector<std::array<std::string, kNumSensorChannels>> reply_lines() {
  SensorSuite suite(load_sensor_config(source("config/sensors/default.yaml")),
                    load_tank(source("config/tanks/paper_tank.yaml")), 1);
  Vector12 x;
  x << -1.0, 0.05, 0.6, 0.02, -0.05, 0.02, 0.045, -0.001, 0.008, 0.001, 0.0, -0.03;
  std::vector<std::array<std::string, kNumSensorChannels>> out;
  char buf[2048];
  for (int k = 0; k < kCycles; ++k) {
    const double t = 0.1 * k;
    x[kX] = -1.0 + 0.045 * t;
    const MeasurementBundle& y = suite.sample(t, x);
    std::array<std::string, kNumSensorChannels> lines;
    const double d = y.depth.z;
    lines[0] = std::string(buf, format_numbers(&d, 1, 9, buf, sizeof(buf)) - 1);
    lines[1] = std::string(buf, format_numbers(y.imu.euler.data(), 3, 9, buf, sizeof(buf)) - 1);
    lines[2] = std::string(buf, format_numbers(y.imu.w_B.data(), 3, 9, buf, sizeof(buf)) - 1);
    std::vector<double> tags{static_cast<double>(y.camera.valid ? y.camera.count : 0)};
    for (int i = 0; y.camera.valid && i < y.camera.count; ++i) {
      const TagFix& f = y.camera.fixes[static_cast<std::size_t>(i)];
      tags.insert(tags.end(), {static_cast<double>(f.tag_id), f.range, f.p_I[0], f.p_I[1], f.p_I[2], f.psi});
    }
    lines[3] = std::string(buf, format_numbers(tags.data(), static_cast<int>(tags.size()), 9, buf, sizeof(buf)) - 1);
    lines[4] = "44.5,44.6,0";
    out.push_back(lines);
  }
  return out;
}

struct Pipeline {
  GliderModel model{miniglider_params()};
  ActuatorWiring wiring;
  PaperEstimator estimator{model, load_estimator_params(source("config/sensors/estimator.yaml"))};
  std::unique_ptr<Controller> controller;
  std::unique_ptr<Reference> reference = make_named_reference("eq21");
  FailsafeMonitor failsafe{FailsafeSettings{}};
  std::unique_ptr<RobotCycle> cycle;
  TextProtocol protocol;

  Pipeline() {
    wiring.map = model.params().actuator_map;
    const ConfigNode presets = ConfigNode::load_file(source("config/controllers/experiment.yaml"));
    controller = make_controller(read_controller_presets(presets, {"proposed"}, wiring.limits).front(), model);
    cycle = std::make_unique<RobotCycle>(estimator, *controller, *reference, wiring, failsafe, ErrorSettings{}, 0.1);
    State x0;
    x0.x << -1.0, 0.05, 0.6, 0.02, -0.05, 0.02, 0.045, -0.001, 0.008, 0.001, 0.0, -0.03;
    cycle->reset(x0, Input{});
  }
};

void parse(const TextProtocol& p, const std::array<std::string, kNumSensorChannels>& lines, SensorFrame& f) {
  f.reset_status();
  for (int c = 0; c < kNumSensorChannels; ++c)
    f.status[static_cast<std::size_t>(c)] = p.parse_reply(static_cast<SensorChannel>(c), lines[static_cast<std::size_t>(c)], f);
}

void BM_RobotFullCycle(benchmark::State& state) {
  const auto lines = reply_lines();
  Pipeline p;
  SensorFrame frame;
  char cmd[128];
  long k = 0, triggers = 0;
  std::string why;
  for (auto _ : state) {
    parse(p.protocol, lines[static_cast<std::size_t>(k % kCycles)], frame);
    // The failsafe clock follows the cycle's time; restart it before the reference leaves the tank.
    const double t = 0.1 * static_cast<double>(k % 1000);
    if (k % 1000 == 0) p.failsafe.start(0.0);
    const RobotCycleResult& r = p.cycle->step(t, k % 1000 == 0 ? 0.0 : 0.1, frame, true);
    benchmark::DoNotOptimize(p.protocol.format_command(r.actuators, cmd, sizeof(cmd)));
    if (r.triggered != FailsafeReason::kNone && triggers++ == 0) why = p.failsafe.message();
    ++k;
  }
  // A failsafe would skip the controller and measure less than a full cycle.
  if (triggers > 0) state.SkipWithError(("failsafe during the benchmark: " + why).c_str());
}
BENCHMARK(BM_RobotFullCycle);

void BM_RobotParseReplies(benchmark::State& state) {
  const auto lines = reply_lines();
  const TextProtocol protocol;
  SensorFrame frame;
  long k = 0;
  for (auto _ : state) {
    parse(protocol, lines[static_cast<std::size_t>(k++ % kCycles)], frame);
    benchmark::DoNotOptimize(frame);
  }
}
BENCHMARK(BM_RobotParseReplies);

void BM_RobotFormatCommand(benchmark::State& state) {
  const TextProtocol protocol;
  char cmd[128];
  RobotActuators a{44.5, 44.6, 0.0};
  for (auto _ : state) {
    a.servo_deg = a.servo_deg > 100.0 ? -100.0 : a.servo_deg + 0.37;
    benchmark::DoNotOptimize(protocol.format_command(a, cmd, sizeof(cmd)));
  }
}
BENCHMARK(BM_RobotFormatCommand);

}  // namespace
