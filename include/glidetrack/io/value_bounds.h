// SPDX-License-Identifier: BSD-3-Clause
// Documented bounds of the magnitudes a reference, a start or a current may have
// (docs/reliability.md, "Limits"). Each is far beyond any tank or sea trial, and small enough
// that every sample, error and metric of a run stays finite: a squared error of 1e6 m sums
// over 10^9 periods to 1e21, while a start 1e200 m away squares to infinity.
#pragma once

namespace glidetrack {

inline constexpr double kMaxDistance = 1e6;           ///< positions, offsets and amplitudes [m]
inline constexpr double kMaxSpeed = 100.0;            ///< reference velocities and rates [m/s, rad/s]
/// A start's body velocities and rates [m/s, rad/s]: far beyond any glider, still finite when
/// squared over a run; a start at 1000 m/s stays a way to make the integration diverge.
inline constexpr double kMaxBodyRate = 1e4;
inline constexpr double kMaxCurrentSpeed = 10.0;      ///< each component of a water current [m/s]
inline constexpr double kMaxAngularFrequency = 1e3;   ///< sinusoid and Lissajous omega [rad/s]
inline constexpr double kMaxPhase = 1e6;              ///< phases [rad]
inline constexpr double kMaxReferenceTime = 1e9;      ///< waypoint times [s]
inline constexpr double kMinWaypointSpacing = 1e-6;   ///< least time between two waypoints [s]

}  // namespace glidetrack
