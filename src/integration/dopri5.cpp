#include "glidetrack/integration/dopri5.h"

#include <array>
#include <boost/numeric/odeint.hpp>

namespace glidetrack {

int integrate_dopri5(const GliderModel& model, const Input& u, Vector12& x, double t0, double t1,
                     const Dopri5Tolerances& tol) {
  using Array = std::array<double, 12>;
  namespace odeint = boost::numeric::odeint;
  Array a;
  for (int i = 0; i < 12; ++i) a[static_cast<std::size_t>(i)] = x[i];
  auto sys = [&](const Array& xa, Array& da, double /*t*/) {
    Vector12 xv, dv;
    for (int i = 0; i < 12; ++i) xv[i] = xa[static_cast<std::size_t>(i)];
    model.derivative(xv, u, dv);
    for (int i = 0; i < 12; ++i) da[static_cast<std::size_t>(i)] = dv[i];
  };
  auto stepper = odeint::make_dense_output(tol.abs, tol.rel, odeint::runge_kutta_dopri5<Array>());
  const double dt0 = std::min(1e-3, t1 - t0);
  const std::size_t steps = odeint::integrate_adaptive(stepper, sys, a, t0, t1, dt0);
  for (int i = 0; i < 12; ++i) x[i] = a[static_cast<std::size_t>(i)];
  return static_cast<int>(steps);
}

}  // namespace glidetrack
