// SPDX-License-Identifier: BSD-3-Clause
// Forward-mode dual numbers for exact derivatives of the tracking errors along the
// model's dynamics. Dual<T> carries a value and one directional derivative;
// nesting Dual<Dual<double>> gives second derivatives, and Jet<N> carries N
// directional derivatives at once. Only the operations the error functions need
// are defined.
#pragma once

#include <cmath>

#include "glidetrack/util/constants.h"

namespace glidetrack {

/// a + b*eps with eps^2 = 0.
template <typename T>
struct Dual {
  T a{};  ///< value
  T b{};  ///< derivative
  Dual() = default;
  Dual(double v) : a(v), b(0.0) {}  // NOLINT: implicit from constants, as for double
  Dual(T v, T d) : a(v), b(d) {}
};

template <typename T> struct is_dual { static constexpr bool value = false; };
template <typename T> struct is_dual<Dual<T>> { static constexpr bool value = true; };

/// The plain double value at the bottom of a (possibly nested) number.
inline double value_of(double x) { return x; }
template <typename T> double value_of(const Dual<T>& x) { return value_of(x.a); }

template <typename T> Dual<T> operator+(const Dual<T>& x, const Dual<T>& y) { return {x.a + y.a, x.b + y.b}; }
template <typename T> Dual<T> operator-(const Dual<T>& x, const Dual<T>& y) { return {x.a - y.a, x.b - y.b}; }
template <typename T> Dual<T> operator-(const Dual<T>& x) { return {-x.a, -x.b}; }
template <typename T> Dual<T> operator*(const Dual<T>& x, const Dual<T>& y) { return {x.a * y.a, x.a * y.b + x.b * y.a}; }
template <typename T> Dual<T> operator/(const Dual<T>& x, const Dual<T>& y) {
  const T inv = T(1.0) / y.a;
  return {x.a * inv, (x.b - x.a * inv * y.b) * inv};
}
template <typename T> Dual<T> operator+(const Dual<T>& x, double y) { return {x.a + y, x.b}; }
template <typename T> Dual<T> operator+(double y, const Dual<T>& x) { return {x.a + y, x.b}; }
template <typename T> Dual<T> operator-(const Dual<T>& x, double y) { return {x.a - y, x.b}; }
template <typename T> Dual<T> operator-(double y, const Dual<T>& x) { return {y - x.a, -x.b}; }
template <typename T> Dual<T> operator*(const Dual<T>& x, double y) { return {x.a * y, x.b * y}; }
template <typename T> Dual<T> operator*(double y, const Dual<T>& x) { return {x.a * y, x.b * y}; }
template <typename T> Dual<T> operator/(const Dual<T>& x, double y) { return {x.a / y, x.b / y}; }
template <typename T> Dual<T> operator/(double y, const Dual<T>& x) { return Dual<T>(y) / x; }
template <typename T> Dual<T>& operator+=(Dual<T>& x, const Dual<T>& y) { return x = x + y; }
template <typename T> Dual<T>& operator-=(Dual<T>& x, const Dual<T>& y) { return x = x - y; }
template <typename T> Dual<T>& operator*=(Dual<T>& x, const Dual<T>& y) { return x = x * y; }

// Comparisons act on the value: branches of the error functions pick the same
// branch for every derivative order.
template <typename T> bool operator<(const Dual<T>& x, double y) { return value_of(x) < y; }
template <typename T> bool operator>(const Dual<T>& x, double y) { return value_of(x) > y; }

using std::atan2;
using std::cos;
using std::sin;
using std::sqrt;
using std::tan;
using std::tanh;

template <typename T> Dual<T> sin(const Dual<T>& x) { return {sin(x.a), cos(x.a) * x.b}; }
template <typename T> Dual<T> cos(const Dual<T>& x) { return {cos(x.a), -sin(x.a) * x.b}; }
template <typename T> Dual<T> tan(const Dual<T>& x) {
  const T t = tan(x.a);
  return {t, (T(1.0) + t * t) * x.b};
}
template <typename T> Dual<T> tanh(const Dual<T>& x) {
  const T t = tanh(x.a);
  return {t, (T(1.0) - t * t) * x.b};
}
template <typename T> Dual<T> sqrt(const Dual<T>& x) {
  const T s = sqrt(x.a);
  return {s, x.b / (2.0 * s)};
}
template <typename T> Dual<T> atan2(const Dual<T>& y, const Dual<T>& x) {
  const T r2 = x.a * x.a + y.a * y.a;
  return {atan2(y.a, x.a), (x.a * y.b - y.a * x.b) / r2};
}

/// Shifts only the value by a constant (used to wrap angles without touching derivatives).
inline double shift_value(double x, double s) { return x + s; }
template <typename T> Dual<T> shift_value(const Dual<T>& x, double s) { return {shift_value(x.a, s), x.b}; }

/// Wraps an angle of any number type to (-pi, pi] by shifting its value.
template <typename T> T wrap_angle_t(const T& a) {
  const double v = value_of(a);
  double w = std::remainder(v, 2.0 * kPi);
  if (w <= -kPi) w += 2.0 * kPi;
  return shift_value(a, w - v);
}

}  // namespace glidetrack
