// SPDX-License-Identifier: BSD-3-Clause
// The steady water current of the simulation loop (SimulationSettings::current_I): the
// hydrodynamics act on the velocity relative to the water, so a uniform current carries the
// glider with it and changes nothing else. The experiment pipeline has its own current model
// and refuses a second one.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <vector>

#include "glidetrack/model/vehicle_params.h"
#include "glidetrack/simulation/experiment.h"
#include "glidetrack/loop/run_loop.h"

using namespace glidetrack;

namespace {

struct Sample {
  double t;
  Vector12 x;
};

// An open-loop glide (ballast and mass forward, tail over) from level flight, sampled every
// control step.
std::vector<Sample> glide(const Eigen::Vector3d& current) {
  const GliderModel model(miniglider_params());
  SimulationSettings s;
  s.duration = 120.0;
  s.dt = 0.01;
  s.control_period = 0.1;
  s.current_I = current;
  Vector12 x0 = Vector12::Zero();
  x0[kZ] = 1.0;
  x0[6] = 0.05;
  const Input u{0.02, 0.01, 0.2};
  std::vector<Sample> out;
  const SimulationResult r = run_simulation(
      model, s, x0, Input{}, [&](double, const Vector12&, const Input&) { return u; },
      [&](double t, const Vector12& x, const Input&, const Input&) { out.push_back({t, x}); });
  EXPECT_EQ(r.reason, StopReason::kCompleted) << r.message;
  return out;
}

}  // namespace

TEST(WaterCurrent, ASteadyCurrentCarriesTheGliderWithTheWaterAndChangesNothingElse) {
  const Eigen::Vector3d c(0.01, -0.005, 0.002);
  const std::vector<Sample> still = glide(Eigen::Vector3d::Zero());
  const std::vector<Sample> moving = glide(c);
  ASSERT_EQ(still.size(), moving.size());
  ASSERT_GT(still.size(), 1000u);
  // The glider moves: the check below is not about a body at rest.
  EXPECT_GT((still.back().x.head<3>() - still.front().x.head<3>()).norm(), 1.0);
  for (std::size_t k = 0; k < still.size(); ++k) {
    const double t = still[k].t;
    // position: the still-water path displaced by c t
    const Eigen::Vector3d drift = moving[k].x.head<3>() - still[k].x.head<3>();
    EXPECT_LT((drift - c * t).norm(), 1e-9) << "t = " << t;
    // attitude, body velocity and rates: those of still water
    EXPECT_LT((moving[k].x.tail<9>() - still[k].x.tail<9>()).cwiseAbs().maxCoeff(), 1e-12) << "t = " << t;
  }
}

TEST(WaterCurrent, ACurrentNeedsAFiniteValueAndTheRk4Integrator) {
  SimulationSettings s;
  s.current_I = Eigen::Vector3d(0.01, 0.0, 0.0);
  EXPECT_NO_THROW(validate(s));
  s.current_I[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(validate(s), std::invalid_argument);
  s.current_I = Eigen::Vector3d(0.01, 0.0, 0.0);
  s.integrator = IntegratorKind::kDopri5;
  EXPECT_THROW(validate(s), std::invalid_argument);
}

TEST(WaterCurrent, AnExperimentTrialTakesItsCurrentFromItsOwnModelOnly) {
  ExperimentStudy study = read_experiment_study(
      ConfigNode::load_file(std::string(GLIDETRACK_SOURCE_DIR) + "/config/studies/paper_experiment.yaml"));
  study.settings.sim.duration = 1.0;
  study.settings.sim.current_I = Eigen::Vector3d(0.01, 0.0, 0.0);
  const GliderModel model(study.settings.model);
  auto controller = make_controller(study.controllers[0], model);
  try {
    run_trial(study.settings, *controller, *study.trajectories[0].second, 1, nullptr);
    ADD_FAILURE() << "a trial ran with a current it would have ignored";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ExperimentSettings::current"), std::string::npos) << e.what();
  }
}
