// SPDX-License-Identifier: BSD-3-Clause
// Checks the f_ij and f_i5 of Eq. (11) against nested central finite differences of
// the errors along the model's own dynamics.
#include <gtest/gtest.h>

#include <cmath>

#include "glidetrack/control/error_dynamics.h"
#include "glidetrack/model/kinematics.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;

namespace {

// A smooth reference exercising every component: P_d = p0 + v t + a sin(w t).
ReferenceSample sample_at(double t) {
  ReferenceSample r;
  const Eigen::Vector4d p0(0.5, -0.3, 1.0, -0.4), vel(0.02, 0.015, 0.01, 0.0), amp(0.2, 0.1, 0.3, 0.25);
  const double w = 2.0 * kPi / 75.0;
  r.P = p0 + vel * t + amp * std::sin(w * t);
  r.P_dot = vel + amp * w * std::cos(w * t);
  r.P_ddot = -amp * w * w * std::sin(w * t);
  return r;
}

Vector12 plus(const Vector12& x, const Vector12& d, double s) { return x + s * d; }

Eigen::Vector3d channels(const TrackingErrors& e) { return {e.e_z, e.e_psi, e.xi}; }

Eigen::Vector3d errors_at(const Vector12& x, double t, const ErrorSettings& s) {
  const ReferenceSample r = sample_at(t);
  return channels(tracking_errors(x[kX], x[kY], x[kZ], x[kTheta], x[kPsi], r.P[0], r.P[1], r.P[2], r.P[3], s));
}

// zeta by a central difference of the errors along the pose kinematics.
Eigen::Vector3d zeta_fd(const Vector12& x, double t, const ErrorSettings& s) {
  Vector12 qdot = Vector12::Zero();
  qdot.head<3>() = rotation_ib(x[kPhi], x[kTheta], x[kPsi]) * x.segment<3>(6);
  qdot.segment<3>(3) = euler_rate_matrix(x[kPhi], x[kTheta]) * x.segment<3>(9);
  const double h = 1e-5;
  return (errors_at(plus(x, qdot, h), t + h, s) - errors_at(plus(x, qdot, -h), t - h, s)) / (2.0 * h);
}

// dzeta/dt by a central difference of the exact zeta along the full dynamics.
Eigen::Vector3d zeta_dot_fd(const GliderModel& m, const Vector12& x, double t, const Input& u,
                            const ErrorSettings& s) {
  Vector12 f;
  m.derivative(x, u, f);
  const double h = 1e-5;
  const Eigen::Vector3d zp = error_dynamics(m, plus(x, f, h), sample_at(t + h), s).zeta;
  const Eigen::Vector3d zm = error_dynamics(m, plus(x, f, -h), sample_at(t - h), s).zeta;
  return (zp - zm) / (2.0 * h);
}

// Relative comparison; entries that vanish structurally (|want| < 1e-12) are compared
// absolutely at 1e-12.
void expect_rel(const Eigen::Vector3d& got, const Eigen::Vector3d& want, double rel, const char* what) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(got[i], want[i], std::max(rel * std::abs(want[i]), 1e-12)) << what << " row " << i + 1;
  }
}

struct Case {
  const char* name;
  Vector12 x;
  double t;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  Vector12 a;
  a << 0.1, 0.2, 0.8, 0.05, -0.5, 0.3, 0.06, 0.004, 0.02, 0.01, -0.02, 0.015;
  c.push_back({"gliding, far from the target", a, 20.0});
  Vector12 b = a;
  b[kPsi] = 3.1;  // yaw near +pi, planar error pointing near -pi
  b[kX] = 2.0;
  b[kY] = 0.05;
  c.push_back({"yaw across +-pi", b, 30.0});
  Vector12 d = a;
  const ReferenceSample r = sample_at(40.0);
  d[kX] = r.P[0] - 0.02;
  d[kY] = r.P[1] + 0.01;
  c.push_back({"regularised, e_rho < eps0", d, 40.0});
  return c;
}

}  // namespace

TEST(ErrorDynamics, ZetaMatchesFiniteDifferencesOfTheErrors) {
  const GliderModel model(miniglider_params());
  const ErrorSettings s;
  for (const auto& c : cases()) {
    const ErrorDynamics ed = error_dynamics(model, c.x, sample_at(c.t), s);
    expect_rel(ed.zeta, zeta_fd(c.x, c.t, s), 1e-6, c.name);
  }
}

TEST(ErrorDynamics, EveryFijAndFi5MatchesNestedFiniteDifferences) {
  // Given the exact split dzeta/dt = F [m0, rp1, delta, delta^2] + f5
  const GliderModel model(miniglider_params());
  for (const double c_xi : {0.0, kPi / 9.0}) {
    ErrorSettings s;
    s.c = c_xi;
    for (const auto& c : cases()) {
      const ErrorDynamics ed = error_dynamics(model, c.x, sample_at(c.t), s);
      // When dzeta/dt is differenced along the model for inputs that isolate each column
      const Eigen::Vector3d z0 = zeta_dot_fd(model, c.x, c.t, {0, 0, 0}, s);
      const Eigen::Vector3d m0p = zeta_dot_fd(model, c.x, c.t, {1, 0, 0}, s);
      const Eigen::Vector3d rp = zeta_dot_fd(model, c.x, c.t, {0, 1, 0}, s);
      const Eigen::Vector3d dp = zeta_dot_fd(model, c.x, c.t, {0, 0, 1}, s);
      const Eigen::Vector3d dm = zeta_dot_fd(model, c.x, c.t, {0, 0, -1}, s);
      // Then each f_ij (and f_i5) agrees to a relative 1e-6
      expect_rel(ed.f5, z0, 1e-6, c.name);
      expect_rel(ed.F.col(0), m0p - z0, 1e-6, c.name);
      expect_rel(ed.F.col(1), rp - z0, 1e-6, c.name);
      expect_rel(ed.F.col(2), 0.5 * (dp - dm), 1e-6, c.name);
      expect_rel(ed.F.col(3), 0.5 * (dp + dm) - z0, 1e-6, c.name);
      // and the structural zero of Eq. (11): rp1 does not enter the depth channel
      EXPECT_EQ(ed.F(0, 1), 0.0) << c.name;
    }
  }
}
