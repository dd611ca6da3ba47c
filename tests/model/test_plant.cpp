// SPDX-License-Identifier: BSD-3-Clause
// The plant: Eq. (2) with the attitude as a unit quaternion (model/attitude.h,
// model/plant_state.h, integration/plant_step.h).
//   - Away from theta = +-pi/2 it flies the paths of the Euler-angle form of Eq. (2) as the
//     paper writes it (RK4 of GliderModel's Vector12 derivative): every shipped scenario and
//     every run of the paper's simulation study, positions, rotation and Euler angles to 1e-9.
//   - Over the vertical it agrees with an independent integration of the rotation matrix,
//     where the Euler-angle form drifts.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "glidetrack/integration/plant_step.h"
#include "glidetrack/integration/rk4.h"
#include "glidetrack/io/scenario_file.h"
#include "glidetrack/model/attitude.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/model/plant_state.h"
#include "glidetrack/loop/run_loop.h"
#include "glidetrack/simulation/study.h"
#include "glidetrack/util/constants.h"
#include "glidetrack/util/random.h"

using namespace glidetrack;

namespace {

std::string source_path(const std::string& rel) { return std::string(GLIDETRACK_SOURCE_DIR) + "/" + rel; }

Eigen::Matrix3d rotation_of(const Vector12& x) { return rotation_ib(x[kPhi], x[kTheta], x[kPsi]); }

// The Euler-angle plant: the loop of run_simulation() with RK4 of the Vector12 derivative,
// i.e. Eq. (2) integrated in the paper's own coordinates.
template <typename Policy, typename Sink>
void run_euler_plant(const GliderModel& model, const SimulationSettings& s, Vector12 x, Input achieved,
                     Policy&& policy, Sink&& sink) {
  const int substeps = substeps_per_control(s);
  const long n_control = std::lround(s.duration / s.control_period);
  for (long k = 0; k <= n_control; ++k) {
    const double t = static_cast<double>(k) * s.control_period;
    const Input command = policy(t, static_cast<const Vector12&>(x), static_cast<const Input&>(achieved));
    sink(t, static_cast<const Vector12&>(x));
    if (k == n_control) break;
    for (int i = 0; i < substeps; ++i) {
      achieved = actuator_step(s.limits, achieved, command, s.dt);
      const Input held = achieved;
      rk4_step([&](const Vector12& xs, Vector12& d, double) { model.derivative(xs, held, d); }, x, 0.0, s.dt);
    }
  }
}

struct Gap {
  double position = 0.0, rotation = 0.0, euler = 0.0, velocity = 0.0;
  double max_abs_theta = 0.0;
  long samples = 0;
};

// Largest differences between two sampled runs of the same length.
Gap compare(const std::vector<Vector12>& a, const std::vector<Vector12>& b) {
  Gap g;
  EXPECT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    g.position = std::max(g.position, (a[k].head<3>() - b[k].head<3>()).cwiseAbs().maxCoeff());
    g.rotation = std::max(g.rotation, (rotation_of(a[k]) - rotation_of(b[k])).cwiseAbs().maxCoeff());
    g.euler = std::max(g.euler, (a[k].segment<3>(kPhi) - b[k].segment<3>(kPhi)).cwiseAbs().maxCoeff());
    g.velocity = std::max(g.velocity, (a[k].tail<6>() - b[k].tail<6>()).cwiseAbs().maxCoeff());
    g.max_abs_theta = std::max(g.max_abs_theta, std::abs(b[k][kTheta]));
    ++g.samples;
  }
  return g;
}

Vector12 random_state(Rng& rng, double max_abs_theta) {
  Vector12 x;
  x << rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(0, 5), rng.uniform(-3.1, 3.1),
      rng.uniform(-max_abs_theta, max_abs_theta), rng.uniform(-3.1, 3.1), rng.uniform(-0.3, 0.5), rng.uniform(-0.1, 0.1),
      rng.uniform(-0.1, 0.1), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5);
  return x;
}

}  // namespace

TEST(Attitude, TheQuaternionOfEulerAnglesIsTheirRotationAndBack) {
  Rng rng(3);
  for (int i = 0; i < 10000; ++i) {
    const double phi = rng.uniform(-kPi, kPi), theta = rng.uniform(-1.55, 1.55), psi = rng.uniform(-kPi, kPi);
    const Eigen::Vector4d q = quaternion_from_euler(phi, theta, psi);
    ASSERT_NEAR(q.norm(), 1.0, 1e-15);
    ASSERT_GE(q[0], 0.0);
    // The rotation of the quaternion is R_IB of Eq. (2)
    ASSERT_LT((rotation_from_quaternion(q) - rotation_ib(phi, theta, psi)).cwiseAbs().maxCoeff(), 1e-15);
    // and the Euler angles come back
    const Eigen::Vector3d e = euler_from_rotation(rotation_from_quaternion(q));
    ASSERT_NEAR(e[0], phi, 1e-12);
    ASSERT_NEAR(e[1], theta, 1e-13);
    ASSERT_NEAR(e[2], psi, 1e-12);
    // A non-unit quaternion stands for the rotation of its direction
    ASSERT_LT((rotation_from_quaternion(2.5 * q) - rotation_ib(phi, theta, psi)).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(Attitude, EulerAnglesNearAPreviousValueCountWholeTurns) {
  // Given an attitude yawed 3 turns and a quarter, and a previous value just short of it
  const double psi = 6.0 * kPi + 0.5 * kPi, phi = -2.0 * kPi + 0.1;
  const Eigen::Vector4d q = quaternion_from_euler(phi, 0.3, psi);
  const Eigen::Vector3d e = euler_near(q, Eigen::Vector3d(phi - 0.2, 0.0, psi - 0.2));
  // Then phi and psi are those angles, not their principal values
  EXPECT_NEAR(e[0], phi, 1e-12);
  EXPECT_NEAR(e[1], 0.3, 1e-13);
  EXPECT_NEAR(e[2], psi, 1e-12);
}

TEST(Attitude, TheEulerAngleDomainEndsAt85Degrees) {
  EXPECT_FALSE(euler_domain_left(0.0));
  EXPECT_FALSE(euler_domain_left(1.48));
  EXPECT_TRUE(euler_domain_left(1.49));
  EXPECT_TRUE(euler_domain_left(-1.49));
  EXPECT_TRUE(euler_domain_left(7.8));
  EXPECT_TRUE(euler_domain_left(std::nan("")));
}

TEST(PlantDerivative, MatchesTheEulerAngleFormAwayFromTheVertical) {
  // Given random states with |theta| < 1.5 and random inputs
  const GliderModel model(miniglider_params());
  Rng rng(11);
  for (int i = 0; i < 2000; ++i) {
    const Vector12 x = random_state(rng, 1.5);
    const Input u{rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03), rng.uniform(-1.5, 1.5)};
    const Eigen::Vector3d c(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), 0.0);
    Vector12 d;
    Vector13 dq;
    model.derivative(x, u, c, d);
    model.derivative(plant_state(x), u, c, dq);
    // Then position rates and body accelerations are those of Eq. (2)
    ASSERT_LT((dq.segment<3>(kPlantP) - d.segment<3>(kX)).norm(), 1e-14);
    ASSERT_LT((dq.segment<6>(kPlantV) - d.segment<6>(kV1)).norm(), 1e-13 * (1.0 + d.tail<6>().norm()));
    // and the quaternion rate is that of the Euler-angle rates S_omega w: d/dt q(Psi(t))
    const double h = 1e-6;
    const Vector12 xp = x + h * d, xm = x - h * d;
    Eigen::Vector4d qp = quaternion_from_euler(xp[kPhi], xp[kTheta], xp[kPsi]);
    Eigen::Vector4d qm = quaternion_from_euler(xm[kPhi], xm[kTheta], xm[kPsi]);
    const Eigen::Vector4d q0 = quaternion_from_euler(x[kPhi], x[kTheta], x[kPsi]);
    if (qp.dot(q0) < 0.0) qp = -qp;
    if (qm.dot(q0) < 0.0) qm = -qm;
    ASSERT_LT(((qp - qm) / (2.0 * h) - dq.segment<4>(kPlantQ)).norm(), 1e-7);
    // and it keeps |q| constant
    ASSERT_NEAR(q0.dot(dq.segment<4>(kPlantQ)), 0.0, 1e-15);
  }
}

TEST(PlantDerivative, IsFiniteAndRegularAtTheVertical) {
  // Given the nose pointing straight up (theta = pi/2), turning about every axis
  const GliderModel model(miniglider_params());
  Vector12 x = Vector12::Zero();
  x[kTheta] = kPi / 2;
  x[kV1] = 0.3;
  x.tail<3>() << 0.2, 0.5, -0.3;
  Vector13 dq;
  model.derivative(plant_state(x), Input{0.02, 0.01, 0.4}, dq);
  // Then every rate is finite and the motion follows the body axis, now pointing up (z is down)
  for (int i = 0; i < 13; ++i) ASSERT_TRUE(std::isfinite(dq[i])) << i;
  EXPECT_NEAR(dq[kPlantP + 2], -0.3, 1e-12);
  // while the Euler-angle form divides by cos(theta)
  Vector12 d;
  model.derivative(x, Input{0.02, 0.01, 0.4}, d);
  EXPECT_GT(std::abs(d[kPsi]), 1e10);
}

TEST(Plant, FliesEveryShippedScenarioAsTheEulerAngleFormDoes) {
  for (const char* name : {"straight_glide", "tail_spiral"}) {
    // Given a shipped scenario (600 s at 0.01 s steps, open loop)
    const Scenario sc = load_scenario_file(source_path(std::string("config/scenarios/") + name + ".yaml"));
    const GliderModel model(sc.vehicle);
    const InputSchedule schedule(sc.inputs);
    InputSchedule::Cursor ca = schedule.cursor(), cb = schedule.cursor();
    std::vector<Vector12> plant, euler;
    // When the plant and the Euler-angle form fly it
    const SimulationResult r = run_simulation(
        model, sc.settings, sc.initial.x, sc.initial.achieved,
        [&](double t, const Vector12&, const Input&) { return ca.at(t); },
        [&](double, const Vector12& x, const Input&, const Input&) { plant.push_back(x); });
    run_euler_plant(
        model, sc.settings, sc.initial.x, sc.initial.achieved,
        [&](double t, const Vector12&, const Input&) { return cb.at(t); },
        [&](double, const Vector12& x) { euler.push_back(x); });
    ASSERT_EQ(r.reason, StopReason::kCompleted) << r.message;
    EXPECT_EQ(r.euler_limit_samples, 0);
    // Then positions, rotations and Euler angles agree to 1e-9 at every sample
    const Gap g = compare(plant, euler);
    EXPECT_GT(g.samples, 6000);
    EXPECT_LT(g.position, 1e-9) << name;
    EXPECT_LT(g.rotation, 1e-9) << name;
    EXPECT_LT(g.euler, 1e-9) << name;
    EXPECT_LT(g.velocity, 1e-9) << name;
    std::printf("%s: max gap position %.2e m, rotation %.2e, Euler angles %.2e rad, velocities %.2e\n", name,
                g.position, g.rotation, g.euler, g.velocity);
  }
}

TEST(Plant, FliesEveryRunOfThePaperStudyAsTheEulerAngleFormDoes) {
  // Given the Sec. 4 study: two references, the controllers of Table 2 and their sideslip-channel
  // variants, 600 s at 100 Hz,
  // closed loop. (The study also flies the paper's literal yaw law, `*_faithful`, which
  // docs/control.md shows to fail: it amplifies round-off, so that its path depends on the last
  // bits of the state in any integrator -- on linear, moving x0 by 1e-13 m moves
  // proposed_faithful by 4e-5 m -- and a comparison to 1e-9 says nothing about the plant.)
  const SimulationStudy study =
      read_simulation_study(ConfigNode::load_file(source_path("config/studies/paper_simulation.yaml")));
  const GliderModel model(study.vehicle), plant_model(study.plant);
  const SimulationSettings& s = study.run.sim;
  int compared = 0;
  for (const auto& trajectory : study.trajectories) {
    const std::string& traj = trajectory.first;
    const Reference& reference = *trajectory.second;
    for (const ControllerSpec& spec : study.controllers) {
      if (spec.name.find("faithful") != std::string::npos) continue;
      std::unique_ptr<Controller> ca = make_controller(spec, model), cb = make_controller(spec, model);
      auto policy = [&](Controller& c) {
        return [&, cp = &c](double t, const Vector12& x, const Input& achieved) {
          State st;
          st.x = x;
          return cp->compute(st, reference.sample(t), t, ControlContext{achieved, s.control_period});
        };
      };
      std::vector<Vector12> plant, euler;
      // When the plant and the Euler-angle form fly it with the same controller
      ca->reset();
      const SimulationResult r = run_simulation(plant_model, s, study.run.x0, study.run.u0, policy(*ca),
                                                [&](double, const Vector12& x, const Input&, const Input&) { plant.push_back(x); });
      cb->reset();
      run_euler_plant(plant_model, s, study.run.x0, study.run.u0, policy(*cb),
                      [&](double, const Vector12& x) { euler.push_back(x); });
      ASSERT_EQ(r.reason, StopReason::kCompleted) << r.message;
      // Then the closed loops fly the same path to 1e-9
      const Gap g = compare(plant, euler);
      EXPECT_EQ(r.euler_limit_samples, 0) << traj << "/" << spec.name;
      EXPECT_LT(g.max_abs_theta, kEulerThetaLimit);
      EXPECT_LT(g.position, 1e-9) << traj << "/" << spec.name;
      EXPECT_LT(g.rotation, 1e-9) << traj << "/" << spec.name;
      EXPECT_LT(g.euler, 1e-9) << traj << "/" << spec.name;
      std::printf("%s/%s: max gap position %.2e m, rotation %.2e, Euler angles %.2e rad\n", traj.c_str(),
                  spec.name.c_str(), g.position, g.rotation, g.euler);
      ++compared;
    }
  }
  // every reference with every controller but the two faithful ones
  EXPECT_EQ(compared, static_cast<int>(study.trajectories.size() * (study.controllers.size() - 2)));
}

namespace {

// An independent integration of Eq. (2) over the vertical: the attitude as a rotation matrix,
// R_dot = R [w_B]x, re-orthonormalised (polar factor, by SVD) after each step; p_dot = R v_B;
// the body accelerations from the Euler-angle derivative at any Euler angles of R (they depend
// on the attitude only through R^T e_z).
struct RotationMatrixPlant {
  using Vec = Eigen::Matrix<double, 18, 1>;  // p, R (row-major), v, w
  const GliderModel& model;
  Input u;

  static Eigen::Matrix3d R_of(const Vec& s) {
    Eigen::Matrix3d R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = s[3 + 3 * i + j];
    return R;
  }
  void operator()(const Vec& s, Vec& d, double) const {
    const Eigen::Matrix3d R = R_of(s);
    const Eigen::Vector3d v = s.segment<3>(12), w = s.segment<3>(15);
    Vector12 x;
    x.head<3>() = s.head<3>();
    x[kTheta] = std::atan2(-R(2, 0), std::sqrt(R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0)));
    x[kPhi] = std::atan2(R(2, 1), R(2, 2));
    x[kPsi] = std::atan2(R(1, 0), R(0, 0));
    x.segment<3>(kV1) = v;
    x.segment<3>(kW1) = w;
    Vector12 dx;
    model.derivative(x, u, dx);
    Eigen::Matrix3d W;
    W << 0.0, -w[2], w[1], w[2], 0.0, -w[0], -w[1], w[0], 0.0;
    const Eigen::Matrix3d Rdot = R * W;
    d.head<3>() = R * v;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) d[3 + 3 * i + j] = Rdot(i, j);
    d.segment<6>(12) = dx.segment<6>(kV1);
  }
  static void orthonormalise(Vec& s) {
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R_of(s), Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) s[3 + 3 * i + j] = R(i, j);
  }
};

// Pitched up at 1.45 rad and pitching on at 3 rad/s, rolling and yawing a little, tail over.
Vector12 over_the_top_start() {
  Vector12 x = Vector12::Zero();
  x[kZ] = 1.0;
  x[kPhi] = 0.1;
  x[kTheta] = 1.45;
  x[kV1] = 0.1;
  x[kV3] = 0.02;
  x[kW1] = 0.05;
  x[kW2] = 3.0;
  x[kW3] = 0.1;
  return x;
}

}  // namespace

TEST(Plant, OverTheVerticalAgreesWithARotationMatrixIntegration) {
  // Given an open-loop run that pitches over the vertical, 60 s at the 0.01 s plant step
  const GliderModel model(miniglider_params());
  const Input u{0.02, 0.02, 0.3};
  SimulationSettings s;
  s.duration = 60.0;
  s.dt = 0.01;
  s.control_period = 0.1;
  const Vector12 x0 = over_the_top_start();
  std::vector<Vector12> plant, euler;
  std::vector<Eigen::Matrix3d> plant_R;
  const SimulationResult r = run_simulation(
      model, s, x0, u, [&](double, const Vector12&, const Input&) { return u; },
      [&](double, const Vector12& x, const Input&, const Input&) { plant.push_back(x); });
  run_euler_plant(model, s, x0, u, [&](double, const Vector12&, const Input&) { return u; },
                  [&](double, const Vector12& x) { euler.push_back(x); });
  ASSERT_EQ(r.reason, StopReason::kCompleted) << r.message;
  // And the rotation-matrix integration of the same run, RK4 at the same step
  RotationMatrixPlant rm{model, u};
  RotationMatrixPlant::Vec y;
  y.head<3>() = x0.head<3>();
  const Eigen::Matrix3d R0 = rotation_of(x0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) y[3 + 3 * i + j] = R0(i, j);
  y.segment<6>(12) = x0.tail<6>();
  std::vector<RotationMatrixPlant::Vec> matrix;
  matrix.push_back(y);
  double max_sin_theta = 0.0, min_heading_dot = 1.0;
  const Eigen::Vector2d heading0 = R0.col(0).head<2>().normalized();
  for (std::size_t k = 1; k < plant.size(); ++k) {
    for (int i = 0; i < 10; ++i) {
      rk4_step(rm, y, 0.0, 0.01);
      RotationMatrixPlant::orthonormalise(y);
      const Eigen::Matrix3d R = RotationMatrixPlant::R_of(y);
      max_sin_theta = std::max(max_sin_theta, -R(2, 0));
      if (k < 10) min_heading_dot = std::min(min_heading_dot, heading0.dot(R.col(0).head<2>().normalized()));
    }
    matrix.push_back(y);
  }
  // Then, within its first second, the nose passes within 2 degrees of straight up and its
  // heading reverses: the glider went over the top
  EXPECT_GT(max_sin_theta, std::sin(88.0 * kPi / 180.0));
  EXPECT_LT(min_heading_dot, -0.8);
  double gap_p = 0.0, gap_R = 0.0, euler_gap_p = 0.0, euler_gap_R = 0.0;
  for (std::size_t k = 0; k < plant.size(); ++k) {
    const Eigen::Matrix3d Rm = RotationMatrixPlant::R_of(matrix[k]);
    gap_p = std::max(gap_p, (plant[k].head<3>() - matrix[k].head<3>()).cwiseAbs().maxCoeff());
    gap_R = std::max(gap_R, (rotation_of(plant[k]) - Rm).cwiseAbs().maxCoeff());
    euler_gap_p = std::max(euler_gap_p, (euler[k].head<3>() - matrix[k].head<3>()).cwiseAbs().maxCoeff());
    euler_gap_R = std::max(euler_gap_R, (rotation_of(euler[k]) - Rm).cwiseAbs().maxCoeff());
  }
  // and the plant agrees with the rotation-matrix integration to 1e-6 over 60 s,
  EXPECT_LT(gap_p, 1e-6);
  EXPECT_LT(gap_R, 1e-6);
  // while the Euler-angle form, singular on the way, does not
  EXPECT_GT(std::max(euler_gap_p, euler_gap_R), 100.0 * std::max(gap_p, gap_R));
  std::printf("over the vertical, 60 s: plant gap position %.2e m, rotation %.2e; Euler-angle form %.2e m, %.2e\n",
              gap_p, gap_R, euler_gap_p, euler_gap_R);
  // And the samples at which the Euler angles had left their domain are counted: the first
  // control instant after the pass, although no sample shows |theta| beyond 85 deg
  double max_sampled_theta = 0.0;
  for (const Vector12& x : plant) max_sampled_theta = std::max(max_sampled_theta, std::abs(x[kTheta]));
  std::printf("largest sampled |theta| %.3f rad; %ld samples flagged, the first at t = %.1f s\n", max_sampled_theta,
              r.euler_limit_samples, r.t_euler_limit);
  EXPECT_GT(r.euler_limit_samples, 0);
  EXPECT_GT(r.t_euler_limit, 0.0);
  EXPECT_LT(r.t_euler_limit, 1.0);
}
