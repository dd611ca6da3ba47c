// SPDX-License-Identifier: BSD-3-Clause
// Why the faithful yaw law u3 = Gamma_2 / f23 of Eq. (19) relays, and what the tail can
// really do (docs/control.md). At the steady glide of the Sec. 4.2 linear reference it
// prints: the direct tail authority f23 = d(psi_ddot)/d(delta), the authority through the
// sideslip path (quasi-steady sway), the lateral (sway-yaw) mode, and, from 600 s closed-loop
// runs, how long the tail spends saturated under the faithful and the sideslip yaw channels.
// It ends by checking the facts docs/control.md states.
#include <Eigen/Eigenvalues>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "glidetrack/control/backstepping.h"
#include "glidetrack/model/steady_glide.h"
#include "glidetrack/references/paper_references.h"
#include "glidetrack/simulation/tracking.h"
#include "glidetrack/util/constants.h"

using namespace glidetrack;

namespace {

struct TailStats {
  double saturated_fraction = 0.0;  // of control steps with |delta| at its limit
  double mean_half_period = 0.0;    // mean time between sign changes of delta after 100 s [s]
  double e_rho_rms = 0.0;
};

TailStats fly(const GliderModel& model, YawChannel yaw, BacksteppingLaw law) {
  BacksteppingConfig c;
  c.errors.c = kPi / 9.0;
  c.yaw = yaw;
  c.law = law;
  BacksteppingController ctl(model, c);
  const LinearGlide ref = linear_glide_reference();
  TrackingRunSettings s;
  s.sim.duration = 600.0;
  s.sim.dt = 0.01;
  s.sim.control_period = 0.01;
  s.x0[kV1] = 0.05;
  long n = 0, sat = 0, crossings = 0;
  double last_sign = 0.0, first_cross = -1.0, last_cross = -1.0;
  TailStats st;
  auto policy = [&](double t, const Vector12& x, const Input& achieved) {
    State xs;
    xs.x = x;
    return ctl.compute(xs, ref.sample(t), t, ControlContext{achieved, s.sim.control_period});
  };
  double se = 0.0;
  auto sink = [&](double t, const Vector12& x, const Input& achieved, const Input&) {
    ++n;
    if (std::abs(achieved.delta) >= c.limits.delta.max - 1e-9) ++sat;
    const double sg = achieved.delta > 0 ? 1.0 : (achieved.delta < 0 ? -1.0 : 0.0);
    if (t > 100.0 && sg != 0.0 && last_sign != 0.0 && sg != last_sign) {
      ++crossings;
      if (first_cross < 0) first_cross = t;
      last_cross = t;
    }
    if (sg != 0.0) last_sign = sg;
    const ReferenceSample r = ref.sample(t);
    se += (r.P[0] - x[kX]) * (r.P[0] - x[kX]) + (r.P[1] - x[kY]) * (r.P[1] - x[kY]);
  };
  run_simulation(model, s.sim, s.x0, Input{}, policy, sink);
  st.saturated_fraction = static_cast<double>(sat) / static_cast<double>(n);
  st.mean_half_period = crossings > 1 ? (last_cross - first_cross) / static_cast<double>(crossings - 1) : 0.0;
  st.e_rho_rms = std::sqrt(se / static_cast<double>(n));
  return st;
}

}  // namespace

int main() {
  const GliderModel model(miniglider_params());
  // The linear glide asks for ż = 0.03 m/s and 0.02*sqrt(2) m/s horizontally.
  const double horizontal = 0.02 * std::sqrt(2.0), vertical = 0.03;
  const SteadyGlideResult g = inverse_steady_glide(model, -std::atan2(vertical, horizontal), std::hypot(horizontal, vertical));
  if (!g) {
    std::printf("no steady glide: %s\n", g.reason.c_str());
    return 1;
  }
  const Vector12 x = g.glide->state();
  const double cth = std::cos(x[kTheta]);
  const InputAffineAccel acc = model.input_affine(x);
  const Input u{g.glide->m0, g.glide->rp1, 0.0};

  // Direct authority: psi_ddot = w3_dot / cos(theta) at phi = 0.
  const double f23 = acc.B(5, 2) / cth;
  // Lateral Jacobian of (v2, w3) by central differences of the model.
  auto J = [&](int row, int col) {
    const double h = 1e-7;
    Vector12 xp = x, xm = x, dp, dm;
    xp[col] += h;
    xm[col] -= h;
    model.derivative(xp, u, dp);
    model.derivative(xm, u, dm);
    return (dp[row] - dm[row]) / (2.0 * h);
  };
  Eigen::Matrix2d A;
  A << J(kV2, kV2), J(kV2, kW3), J(kW3, kV2), J(kW3, kW3);
  const Eigen::Vector2d Bd(acc.B(1, 2), acc.B(5, 2));
  // Quasi-steady sway and yaw rate for a held tail angle: 0 = A [v2; w3] + Bd delta.
  const Eigen::Vector2d ss = -A.inverse() * Bd;
  const Eigen::EigenSolver<Eigen::Matrix2d> es(A);
  const std::complex<double> lam = es.eigenvalues()[0];
  const double wn = std::abs(lam), zeta = -lam.real() / wn;
  // Authority through sideslip: yaw acceleration from the sway v2 one sway time constant on.
  const double f23_sideslip = J(kW3, kV2) * Bd[0] / std::max(std::abs(A(0, 0)), 1e-12) / cth;

  std::printf("steady glide of the linear reference: V = %.4f m/s, theta = %.4f rad, m0 = %.5f kg, rp1 = %.5f m\n",
              g.glide->V, x[kTheta], g.glide->m0, g.glide->rp1);
  std::printf("direct tail authority        f23 = d(psi_ddot)/d(delta) = %.3e rad/s^2 per rad\n", f23);
  std::printf("authority via sideslip       d(w3_dot)/d(v2) * d(v2_dot)/d(delta) / |d(v2_dot)/d(v2)| / cos(theta) = %.3e\n",
              f23_sideslip);
  std::printf("ratio                        %.1f\n", f23_sideslip / f23);
  std::printf("lateral mode (v2, w3)        eigenvalues %.4f %+.4fi  (wn = %.3f rad/s, damping %.3f)\n", lam.real(),
              lam.imag(), wn, zeta);
  std::printf("steady yaw rate per tail rad %.4e rad/s  (sway %.3e m/s)\n", ss[1], ss[0]);
  std::printf("faithful law, e_psi = 0.46 rad, k_psi = 1: delta = Gamma_2 / f23 ~ %.0f rad\n", -0.46 / f23);

  const TailStats faithful = fly(model, YawChannel::kFaithful, BacksteppingLaw::kSimplified);
  const TailStats sideslip = fly(model, YawChannel::kSideslip, BacksteppingLaw::kFull);
  std::printf("faithful yaw (Eq. 19):  tail saturated %.0f %% of the run, sign change every %.1f s, e_rho RMS %.3f m\n",
              100.0 * faithful.saturated_fraction, faithful.mean_half_period, faithful.e_rho_rms);
  std::printf("sideslip yaw:           tail saturated %.1f %% of the run, e_rho RMS %.3f m\n",
              100.0 * sideslip.saturated_fraction, sideslip.e_rho_rms);

  // The facts docs/control.md relies on.
  bool ok = true;
  ok &= std::abs(f23_sideslip) > 10.0 * std::abs(f23);  // the sideslip path dominates
  ok &= f23 * ss[1] > 0.0;                               // both paths turn the same way
  ok &= zeta < 0.5;                                      // a lightly damped lateral mode
  ok &= faithful.saturated_fraction > 0.3;               // the faithful law relays
  ok &= sideslip.saturated_fraction < 0.05;
  ok &= sideslip.e_rho_rms < 0.5 * faithful.e_rho_rms;
  std::printf("%s\n", ok ? "checks passed" : "CHECKS FAILED");
  return ok ? 0 : 1;
}
