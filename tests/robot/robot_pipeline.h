// SPDX-License-Identifier: BSD-3-Clause
// The robot's control pipeline for the tests, built from the shipped configs: model,
// estimator, controller preset, reference, wiring -- the same objects run-robot builds.
#pragma once

#include <memory>

#include "glidetrack/control/controller_config.h"
#include "glidetrack/estimation/paper_estimator.h"
#include "glidetrack/references/paper_references.h"
#include "glidetrack/robot/robot_cycle.h"
#include "robot_test_util.h"

namespace glidetrack::test {

struct Pipeline {
  GliderModel model{miniglider_params()};
  ActuatorWiring wiring = wiring_for(model);
  PaperEstimator estimator{model, load_estimator_params(source_path("config/sensors/estimator.yaml"))};
  std::unique_ptr<Controller> controller;
  std::unique_ptr<Reference> reference = make_named_reference("eq21");
  FailsafeMonitor failsafe;
  RobotCycle cycle;

  explicit Pipeline(const FailsafeSettings& fs = {}, const std::string& preset = "proposed")
      : controller(make(preset, model)),
        failsafe(fs),
        cycle(estimator, *controller, *reference, wiring, failsafe, ErrorSettings{}, 0.1) {}

  static ActuatorWiring wiring_for(const GliderModel& m) {
    ActuatorWiring w;
    w.map = m.params().actuator_map;
    return w;
  }
  static std::unique_ptr<Controller> make(const std::string& preset, const GliderModel& model) {
    const ConfigNode root = ConfigNode::load_file(source_path("config/controllers/experiment.yaml"));
    return make_controller(read_controller_presets(root, {preset}, ActuatorLimits::paper()).front(), model);
  }
};

/// The launch state of config/robot/*.yaml: the start of Eq. (21), heading along it.
inline Vector12 eq21_launch() {
  Vector12 x = Vector12::Zero();
  x[kX] = -1.0;
  x[kY] = -1.0;
  x[kZ] = 0.15;
  x[kPsi] = 0.6947382761967033;
  x[kV1] = 0.05;
  return x;
}

}  // namespace glidetrack::test
