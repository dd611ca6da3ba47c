// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/control/error_dynamics.h"

#include "glidetrack/model/kinematics.h"
#include "glidetrack/util/jet.h"

namespace glidetrack {

namespace {

using D1 = Dual<double>;
using D2 = Dual<D1>;
using J5 = Jet<5>;

// Channels of the design: e_a = (e_z, e_psi, xi).
template <typename T>
void channels(const TrackingErrorsT<T>& e, T out[3]) {
  out[0] = e.e_z;
  out[1] = e.e_psi;
  out[2] = e.xi;
}

}  // namespace

ErrorDynamics error_dynamics(const GliderModel& model, const Vector12& x_in, const ReferenceSample& ref,
                             const ErrorSettings& settings, const ErrorDynamicsOptions& options, const Input& at) {
  Vector12 x = x_in;
  if (options.assume_level) x[kPhi] = 0.0;
  const double phi = x[kPhi], theta = x[kTheta], psi = x[kPsi];
  const Eigen::Vector3d v = x.segment<3>(6);
  const Eigen::Vector3d w = x.segment<3>(9);
  const Eigen::Matrix3d R = rotation_ib(phi, theta, psi);
  const Eigen::Matrix3d S = euler_rate_matrix(phi, theta);

  // Pose q = (x, y, z, phi, theta, psi) and its rate along the kinematics of Eq. (2).
  Eigen::Matrix<double, 6, 1> q = x.head<6>();
  Eigen::Matrix<double, 6, 1> q_dot;
  q_dot.head<3>() = R * v;
  q_dot.tail<3>() = S * w;

  // Second derivative of the errors along (q_dot, 1) with q held to first order:
  // the eps1*eps2 part of e(q + (eps1 + eps2) q_dot, t + eps1 + eps2).
  D2 qd[6];
  for (int i = 0; i < 6; ++i) qd[i] = D2(D1(q[i], q_dot[i]), D1(q_dot[i], 0.0));
  D2 Pd[4];
  for (int i = 0; i < 4; ++i) Pd[i] = D2(D1(ref.P[i], ref.P_dot[i]), D1(ref.P_dot[i], ref.P_ddot[i]));
  const auto e2 = tracking_errors<D2>(qd[0], qd[1], qd[2], qd[4], qd[5], Pd[0], Pd[1], Pd[2], Pd[3], settings);
  D2 c2[3];
  channels(e2, c2);

  // Pose accelerations q_ddot = q_ddot_0 + sum_j w_j q_ddot_j, from the input-affine
  // accelerations of Eq. (5): b_ddot = R (w x v + v_dot), Psi_ddot = S_dot w + S w_dot.
  const InputAffineAccel acc = model.input_affine(x, at);
  const Eigen::Matrix<D1, 3, 3> S_d = euler_rate_matrix(D1(phi, q_dot[3]), D1(theta, q_dot[4]));
  Eigen::Vector3d S_dot_w;
  for (int r = 0; r < 3; ++r) S_dot_w[r] = S_d(r, 0).b * w[0] + S_d(r, 1).b * w[1] + S_d(r, 2).b * w[2];
  Eigen::Matrix<double, 6, 5> q_ddot;
  q_ddot.block<3, 1>(0, 0) = R * (w.cross(v) + acc.drift.head<3>());
  q_ddot.block<3, 1>(3, 0) = S_dot_w + S * acc.drift.tail<3>();
  q_ddot.block<3, 4>(0, 1) = R * acc.B.topRows<3>();
  q_ddot.block<3, 4>(3, 1) = S * acc.B.bottomRows<3>();

  // Gradient of the errors along the five acceleration directions.
  J5 qj[6];
  for (int i = 0; i < 6; ++i) qj[i] = J5(q[i], q_ddot.row(i).transpose());
  const J5 Pj[4] = {J5(ref.P[0]), J5(ref.P[1]), J5(ref.P[2]), J5(ref.P[3])};
  const auto ej = tracking_errors<J5>(qj[0], qj[1], qj[2], qj[4], qj[5], Pj[0], Pj[1], Pj[2], Pj[3], settings);
  J5 cj[3];
  channels(ej, cj);

  ErrorDynamics out;
  out.accel = acc;
  out.errors = {e2.e_x.a.a, e2.e_y.a.a, e2.e_z.a.a, e2.e_theta.a.a, e2.e_rho.a.a,
                e2.eta.a.a, e2.e_psi.a.a, e2.xi.a.a};
  for (int i = 0; i < 3; ++i) {
    out.e_a[i] = c2[i].a.a;
    out.zeta[i] = c2[i].a.b;
    out.f5[i] = c2[i].b.b + cj[i].v[0];
    out.F.row(i) = cj[i].v.tail<4>().transpose();
  }
  if (options.drop_eta_ddot) {
    // d(zeta_2)/dt = eta_ddot - psi_ddot with eta_ddot = 0.
    out.f5[1] = -q_ddot(5, 0);
    out.F.row(1) = -q_ddot.block<1, 4>(5, 1);
  }
  return out;
}

}  // namespace glidetrack
