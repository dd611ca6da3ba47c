// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "glidetrack/identification/synthetic_log.h"
#include "glidetrack/identification/trajectory_cost.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;

namespace {

Scenario scenario(const std::string& name) {
  return load_scenario_file(std::string(GLIDETRACK_SOURCE_DIR) + "/config/identification/" + name + ".yaml");
}

FlightLog make_log(const std::string& name, double noise_scale, std::uint64_t seed) {
  SyntheticLogOptions opt;
  opt.noise.position *= noise_scale;
  opt.noise.orientation *= noise_scale;
  opt.noise.angular_rate *= noise_scale;
  opt.seed = seed;
  return flight_log_from_table(synthetic_log(scenario(name), opt), name, {});
}

ReplaySettings steady_replay() {
  ReplaySettings r;
  r.initial.source = InitialStateSource::kSteadyGlide;
  return r;
}

}  // namespace

TEST(TrajectoryCost, ReplayOfANoiseFreeLogUnderTheTrueVehicleReproducesIt) {
  // Given noise-free logs of a glide and a spiral made by the simulate pipeline (rate-limited
  // actuators, RK4 at 0.01 s) and replayed at one RK4 step per 0.1 s sample
  const VehicleParams truth = miniglider_params();
  for (const char* name : {"glide_sawtooth", "spiral_tail_steps"}) {
    for (InitialStateSource source : {InitialStateSource::kMeasured, InitialStateSource::kSteadyGlide}) {
      ReplaySettings rs;
      rs.initial.source = source;
      const TrajectoryCost cost({make_log(name, 0.0, 1)}, CostWeights{}, rs);
      const ReplayErrors e = cost.errors(truth, 0);
      // Then the replay follows the log to well under a millimetre and a hundredth of a degree
      EXPECT_FALSE(e.diverged);
      EXPECT_LT(e.position, 1e-3) << name;
      EXPECT_LT(e.orientation, 1e-2 * kPi / 180.0) << name;
      EXPECT_LT(e.angular_velocity, 1e-4) << name;
    }
  }
}

TEST(TrajectoryCost, AtTheTrueVehicleTheCostIsTheChiSquareOfTheNoise) {
  // Given the four identification logs with the documented sensor noise and weights 1/sigma^2
  std::vector<FlightLog> logs;
  std::uint64_t seed = 1;
  for (const char* name : {"glide_sawtooth", "glide_pitch_steps", "spiral_tail_hold", "spiral_tail_steps"})
    logs.push_back(make_log(name, 1.0, seed++));
  const TrajectoryCost cost(logs, CostWeights{}, steady_replay());
  // Then J at the truth is the mean chi-square per sample of nine unit-variance channels:
  // 9, with a standard deviation of sqrt(2 * 9 / 2404) = 0.09
  EXPECT_NEAR(cost(miniglider_params()), 9.0, 0.4);
}

TEST(TrajectoryCost, ShiftingAndTurningTheWholeLogLeavesTheCostUnchanged) {
  // Given a noisy spiral log, and the same log moved by (1, -2, 0.5) m and turned 30 deg about the vertical
  const FlightLog log = make_log("spiral_tail_hold", 1.0, 5);
  FlightLog moved = log;
  const double a = 30.0 * kPi / 180.0;
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (Vector12& x : moved.x) {
    x.head<3>() = Rz * x.head<3>() + Eigen::Vector3d(1.0, -2.0, 0.5);
    x[kPsi] += a;
  }
  // Then the dynamics, which do not depend on position or heading, give the same cost
  const VehicleParams truth = miniglider_params();
  for (InitialStateSource source : {InitialStateSource::kMeasured, InitialStateSource::kSteadyGlide}) {
    ReplaySettings rs;
    rs.initial.source = source;
    const double c0 = TrajectoryCost({log}, CostWeights{}, rs)(truth);
    const double c1 = TrajectoryCost({moved}, CostWeights{}, rs)(truth);
    EXPECT_NEAR(c1, c0, 1e-9 * c0);
  }
}

TEST(TrajectoryCost, EstimatingTheInitialPoseNeverRaisesTheCost) {
  // Given a noisy log and a vehicle 10 % off in lift slope
  const FlightLog log = make_log("glide_sawtooth", 1.0, 9);
  VehicleParams p = miniglider_params();
  p.hydro.C_L_alpha *= 1.1;
  ReplaySettings fixed = steady_replay();
  fixed.estimate_initial_pose = false;
  // Then the cost minimised over the initial shift and yaw is at most the cost without it
  const double with_pose = TrajectoryCost({log}, CostWeights{}, steady_replay())(p);
  const double without = TrajectoryCost({log}, CostWeights{}, fixed)(p);
  EXPECT_LE(with_pose, without);
  EXPECT_GT(with_pose, 0.0);
}

TEST(TrajectoryCost, ResidualsReproduceTheCost) {
  const FlightLog a = make_log("glide_pitch_steps", 1.0, 2), b = make_log("spiral_tail_steps", 1.0, 3);
  const TrajectoryCost cost({a, b}, CostWeights{}, steady_replay());
  VehicleParams p = miniglider_params();
  p.hydro.K_q3 *= 0.8;
  Eigen::VectorXd r;
  cost.residuals(p, r);
  ASSERT_EQ(r.size(), cost.residual_size());
  EXPECT_NEAR(r.squaredNorm() / static_cast<double>(cost.samples()), cost(p), 1e-9 * cost(p));
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  EXPECT_NEAR(cost.log_cost(p, 0) * na + cost.log_cost(p, 1) * nb, cost(p) * (na + nb), 1e-9 * cost(p) * (na + nb));
}

TEST(TrajectoryCost, AZeroWeightRemovesItsGroup) {
  // Given position and orientation weighted, rates not
  const FlightLog log = make_log("spiral_tail_hold", 1.0, 4);
  CostWeights w;
  w.angular_velocity = 0.0;
  const TrajectoryCost cost({log}, w, steady_replay());
  // Then at the truth J is the chi-square of six channels
  EXPECT_NEAR(cost(miniglider_params()), 6.0, 0.6);
}

TEST(TrajectoryCost, ADivergingCandidateGetsAFiniteLargeCost) {
  // Given a pitch inertia 1e4 times too small: the pitch mode is then far too stiff for RK4 at 0.1 s
  const FlightLog log = make_log("glide_sawtooth", 1.0, 1);
  VehicleParams p = miniglider_params();
  p.J2 *= 1e-4;
  const TrajectoryCost cost({log}, CostWeights{}, ReplaySettings{});
  const ReplayErrors e = cost.errors(p, 0);
  // Then the replay stops early and every sample it did not reach costs kDivergedSampleCost
  EXPECT_TRUE(e.diverged);
  const double J = cost(p);
  EXPECT_TRUE(std::isfinite(J));
  const double missing = static_cast<double>(log.size() - static_cast<std::size_t>(e.samples));
  EXPECT_GE(J, kDivergedSampleCost * missing / static_cast<double>(log.size()));
}

TEST(TrajectoryCost, SteadyGlideStartNeedsAStraightGlide) {
  // Given a log whose first row has the tail deflected
  CsvTable t = synthetic_log(scenario("spiral_tail_hold"), SyntheticLogOptions{});
  const int d = t.column("delta");
  for (auto& row : t.rows) row[static_cast<std::size_t>(d)] = 0.5;
  const FlightLog log = flight_log_from_table(t, "turning.csv", {});
  // Then a steady-glide initial state is refused, naming the file and the column
  try {
    TrajectoryCost({log}, CostWeights{}, steady_replay());
    FAIL() << "expected a DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("turning.csv:2: column delta"), std::string::npos) << e.what();
  }
  // and the measured initial state accepts it
  EXPECT_NO_THROW(TrajectoryCost({log}, CostWeights{}, ReplaySettings{}));
}

TEST(TrajectoryCost, ARolledMassIsReplayedAsLogged) {
  // Given a noise-free log of Seawing's spiral: its movable mass rolled 45 deg at 20 s and held
  const Scenario sc = scenario("seawing_spiral_roll_hold");
  SyntheticLogOptions opt;
  opt.noise = {0.0, 0.0, 0.0};
  LogRequirements req;
  req.delta = false;
  req.gamma = true;
  const FlightLog log = flight_log_from_table(synthetic_log(sc, opt), "seawing_spiral", req);
  ReplaySettings rs = steady_replay();
  rs.max_step = 0.05;
  const TrajectoryCost cost({log}, CostWeights{}, rs);
  // Then Seawing's replay turns with the log, to a few tenths of a millimetre
  const ReplayErrors e = cost.errors(sc.vehicle, 0);
  EXPECT_FALSE(e.diverged);
  EXPECT_LT(e.position, 1e-3);
  EXPECT_LT(e.orientation, 0.02 * kPi / 180.0);
  // while the same vehicle without its rolling mass glides straight on, far from the log
  VehicleParams unrolled = sc.vehicle;
  unrolled.actuators.gamma.used = false;
  EXPECT_GT(cost.errors(unrolled, 0).position, 100.0 * e.position);
}

TEST(TrajectoryCost, SteadyGlideStartNeedsTheMassUnrolled) {
  // Given a Seawing log whose first row has the movable mass rolled
  SyntheticLogOptions opt;
  opt.noise = {0.0, 0.0, 0.0};
  CsvTable t = synthetic_log(scenario("seawing_spiral_roll_hold"), opt);
  const int g = t.column("gamma");
  for (auto& row : t.rows) row[static_cast<std::size_t>(g)] = 0.5;
  LogRequirements req;
  req.delta = false;
  req.gamma = true;
  const FlightLog log = flight_log_from_table(t, "rolled.csv", req);
  // Then a steady-glide initial state is refused, naming the file and the column
  try {
    TrajectoryCost({log}, CostWeights{}, steady_replay());
    FAIL() << "expected a DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("rolled.csv:2: column gamma"), std::string::npos) << e.what();
  }
}
