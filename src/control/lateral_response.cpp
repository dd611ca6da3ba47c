// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/control/lateral_response.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

#include "glidetrack/model/steady_glide.h"
#include "glidetrack/util/constants.h"

namespace glidetrack {

TurnActuator turn_actuator(const ActuatorLimits& limits) {
  if (limits.delta.used) return TurnActuator::kTail;
  if (limits.gamma.used) return TurnActuator::kRollingMass;
  throw std::invalid_argument("the vehicle has neither a tail nor a rolling mass to turn with");
}

RollTurnGains roll_turn_gains(const GliderModel& model) {
  constexpr double kSpeed = 0.3;  // [m/s]
  RollTurnGains out;
  for (const double xi : {-30.0 * kRadPerDeg, 30.0 * kRadPerDeg}) {
    const SteadyGlideResult g = inverse_steady_glide(model, xi, kSpeed);
    if (!g)
      throw std::invalid_argument("no steady glide at " + std::string(xi < 0 ? "-30" : "+30") +
                                  " deg to take the rolling mass's turn from: " + g.reason);
    const double G =
        lateral_response(model, g.glide->state(), g.glide->input(), TurnActuator::kRollingMass).psi_rate_gain / kSpeed;
    if (!(std::abs(G) > 0.0)) throw std::invalid_argument("the rolling mass does not turn the model's steady glide");
    (xi < 0 ? out.descending : out.climbing) = G;
  }
  return out;
}

LateralResponse lateral_response(const GliderModel& model, const Vector12& x, const Input& u, TurnActuator a) {
  LateralResponse r;
  constexpr int kLat[4] = {kV2, kW1, kW3, kPhi};
  Vector12 f0, f1;
  model.derivative(x, u, f0);
  const double V = x.segment<3>(kV1).norm();
  for (int j = 0; j < 4; ++j) {
    const int s = kLat[j];
    const double h = s == kV2 ? 1e-6 * std::max(V, 1e-3) : 1e-7;
    Vector12 xp = x;
    xp[s] += h;
    model.derivative(xp, u, f1);
    for (int i = 0; i < 4; ++i) r.A(i, j) = (f1[kLat[i]] - f0[kLat[i]]) / h;
  }
  if (a == TurnActuator::kTail) {
    const InputAffineAccel acc = model.input_affine(x, u);
    // d/d(delta) of B * [m0, rp1, delta, delta^2]: the delta column plus 2 delta times the delta^2 column.
    const Eigen::Matrix<double, 6, 1> db = acc.B.col(2) + 2.0 * u.delta * acc.B.col(3);
    r.b << db[1], db[3], db[5], 0.0;  // body accelerations are [v_dot (0..2); w_dot (3..5)]
  } else {
    // gamma moves the movable mass's weight and the mass matrix: a central difference.
    constexpr double h = 1e-6;
    Input up = u, um = u;
    up.gamma += h;
    um.gamma -= h;
    Vector12 fp, fm;
    model.derivative(x, up, fp);
    model.derivative(x, um, fm);
    for (int i = 0; i < 4; ++i) r.b[i] = (fp[kLat[i]] - fm[kLat[i]]) / (2.0 * h);
  }

  const Eigen::Vector4cd ev = r.A.eigenvalues();
  r.stable = (ev.real().array() < 0.0).all();
  r.slowest_decay = -ev.real().maxCoeff();
  const Eigen::FullPivLU<Eigen::Matrix4d> lu(r.A);
  if (!r.stable || !lu.isInvertible()) return r;
  r.steady = -lu.solve(r.b);
  // psi_dot = (sin(phi) w2 + cos(phi) w3) / cos(theta), to first order in the steady change.
  const double phi = x[kPhi], ct = std::cos(x[kTheta]);
  const double dpsi = (std::cos(phi) * r.steady[2] + std::cos(phi) * x[kW2] * r.steady[3] -
                       std::sin(phi) * x[kW3] * r.steady[3]) / ct;
  r.psi_rate_gain = std::isfinite(dpsi) ? dpsi : 0.0;
  return r;
}

}  // namespace glidetrack
