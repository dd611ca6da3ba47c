// SPDX-License-Identifier: BSD-3-Clause
// The water the plant moves in: still, a steady current, or a first-order Gauss-Markov process
// per axis (inertial NED, m/s),
//   c_dot = -(c - mean)/tau + sqrt(2/tau) sigma w,
// sampled exactly over each integration step h:
//   c <- mean + a (c - mean) + sqrt(1 - a^2) sigma n,   a = exp(-h/tau),   n ~ N(0, 1).
// The process starts from its stationary distribution, c(0) = mean + sigma n.
// A steady current may vary with depth, linearly: c(z) = mean + shear z (the profile of a
// sheared current; z the depth of the vehicle at the start of each integration step).
#pragma once

#include <Eigen/Core>

#include "glidetrack/util/random.h"

namespace glidetrack {

/// What a study file's `current` describes.
struct CurrentModel {
  enum class Kind { kNone, kConstant, kGaussMarkov };
  Kind kind = Kind::kNone;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();   ///< [m/s]
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero();  ///< stationary standard deviation [m/s], >= 0
  double tau = 60.0;                                ///< correlation time [s], > 0
  /// Change of the current per metre of depth [1/s] (kConstant only): c(z) = mean + shear z.
  Eigen::Vector3d shear = Eigen::Vector3d::Zero();

  /// A steady current c [m/s] (kNone if c is zero).
  static CurrentModel steady(const Eigen::Vector3d& c);
  /// A steady current c0 at the surface that changes by `shear` per metre of depth.
  static CurrentModel sheared(const Eigen::Vector3d& c0, const Eigen::Vector3d& shear);
  /// The steady current at depth z [m/s] (kNone and kConstant).
  Eigen::Vector3d at_depth(double z) const { return shear.isZero(0.0) ? mean : Eigen::Vector3d(mean + shear * z); }
};

/// Throws std::invalid_argument on a non-finite mean or shear, a shear with a Gauss-Markov
/// current, a negative or non-finite sigma, or tau <= 0.
void validate(const CurrentModel& m);

/// One realisation of a CurrentModel. Allocates nothing.
class WaterCurrent {
 public:
  /// Still water.
  WaterCurrent() = default;
  /// A realisation drawn from `rng` (the Gauss-Markov process draws its start here, one normal
  /// per axis, and one per axis and step after it). `dt` [s] is the step the process is
  /// sampled at most often; other steps work too.
  WaterCurrent(const CurrentModel& model, Rng rng, double dt);

  /// Advances the process over h [s] (nothing for still water or a steady current); a sheared
  /// current takes its value at depth z [m].
  void step(double h, double z = 0.0);

  /// The current now [m/s, inertial NED].
  const Eigen::Vector3d& velocity() const { return c_; }
  /// True for still water: the plant is integrated without a current term.
  bool still() const { return model_.kind == CurrentModel::Kind::kNone; }
  const CurrentModel& model() const { return model_; }

 private:
  CurrentModel model_;
  Rng rng_;
  Eigen::Vector3d c_ = Eigen::Vector3d::Zero();
  double dt_ = 0.0;  // the step a_ and b_ belong to
  double a_ = 1.0, b_ = 0.0;
};

}  // namespace glidetrack
