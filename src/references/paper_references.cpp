// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/references/paper_references.h"

#include <cmath>
#include <stdexcept>

#include "glidetrack/util/constants.h"

namespace glidetrack {

namespace {

SinusoidAxis constant(double value) { return {value, 0.0, 0.0, 0.0, 0.0, 0.0}; }
SinusoidAxis linear(double offset, double rate) { return {offset, rate, 0.0, 0.0, 0.0, 0.0}; }
SinusoidAxis cosine(double offset, double amplitude, double omega) { return {offset, 0.0, amplitude, 0.0, omega, 0.0}; }
SinusoidAxis sine(double offset, double amplitude, double omega) { return {offset, 0.0, 0.0, amplitude, omega, 0.0}; }
}  // namespace

LinearGlide linear_glide_reference() {
  LinearGlideParams p;
  p.p0 = {3.0, 1.5, 0.0};
  p.velocity = {0.02, 0.02, 0.03};
  p.theta = -kPi / 4.0;
  return LinearGlide(p, "linear_glide");
}

SinusoidalReference sawtooth_reference() {
  const double w = kPi / 90.0;
  return SinusoidalReference({linear(0.0, 0.03), constant(1.0), cosine(2.0, -1.0, w), sine(0.0, -2.0 * kPi / 9.0, w)},
                             "sawtooth");
}

SinusoidalReference eq21_reference() {
  const double w = 2.0 * kPi / 75.0;
  return SinusoidalReference(
      {linear(-1.0, 0.012), linear(-1.0, 0.01), cosine(0.35, -0.2, w), sine(0.0, -7.0 * kPi / 36.0, w)}, "eq21");
}

LissajousReference eq22_reference() {
  const double w = 2.0 * kPi / 75.0;
  LissajousParams p;
  p.centre = {0.0, 0.0};
  p.amplitude = {-1.5, -1.2};
  p.omega = kPi / 270.0;
  p.phase = kPi / 4.0;
  p.z = cosine(0.35, -0.15, w);
  p.theta = sine(0.0, -7.0 * kPi / 36.0, w);
  return LissajousReference(p, "eq22");
}

SinusoidalReference pringle_reference() {
  const double w = kPi / 60.0;
  return SinusoidalReference(
      {sine(0.0, 0.25, w), cosine(0.0, 0.5, w), cosine(0.4, -0.1, 2.0 * w), sine(0.0, -kPi / 9.0, 2.0 * w)},
      "pringle");
}

SinusoidalReference ellipse_reference() {
  const double w = 2.0 * kPi / 270.0;
  const double wz = 2.0 * kPi / 90.0;
  return SinusoidalReference(
      {cosine(0.0, 1.0, w), sine(0.0, 1.0, w), cosine(0.4, -0.1, wz), sine(0.0, -kPi / 9.0, wz)}, "ellipse");
}

const std::vector<std::string>& named_reference_names() {
  static const std::vector<std::string> names = {"linear_glide", "sawtooth", "eq21", "eq22", "pringle", "ellipse"};
  return names;
}

std::unique_ptr<Reference> make_named_reference(const std::string& name) {
  if (name == "linear_glide") return std::make_unique<LinearGlide>(linear_glide_reference());
  if (name == "sawtooth") return std::make_unique<SinusoidalReference>(sawtooth_reference());
  if (name == "eq21") return std::make_unique<SinusoidalReference>(eq21_reference());
  if (name == "eq22") return std::make_unique<LissajousReference>(eq22_reference());
  if (name == "pringle") return std::make_unique<SinusoidalReference>(pringle_reference());
  if (name == "ellipse") return std::make_unique<SinusoidalReference>(ellipse_reference());
  throw std::invalid_argument("unknown reference '" + name +
                              "' (expected linear_glide, sawtooth, eq21, eq22, pringle or ellipse)");
}

}  // namespace glidetrack
