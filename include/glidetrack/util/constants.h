// SPDX-License-Identifier: BSD-3-Clause
// The circle constant and the degree, spelled once. Angles in code are in radians; degrees
// appear only where a number is shown to a person (reports, plots, messages).
#pragma once

namespace glidetrack {

inline constexpr double kPi = 3.14159265358979323846;
/// Degrees per radian, 180 / pi: `angle * kDegPerRad` is `angle` in degrees.
inline constexpr double kDegPerRad = 180.0 / kPi;
/// Radians per degree, pi / 180: `20.0 * kRadPerDeg` is 20 deg in radians.
inline constexpr double kRadPerDeg = kPi / 180.0;

}  // namespace glidetrack
