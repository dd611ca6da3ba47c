#include <gtest/gtest.h>

#include "glidetrack/model/glider_model.h"

using namespace glidetrack;

TEST(GliderModel, BodyAtRestWithNeutralInputsStaysAtRest) {
  // Given m0 = 0, the mass centred and the body at rest and level
  const GliderModel model(miniglider_params());
  State s;
  // When the derivative is evaluated
  const Vector12 d = model.derivative(s, Input{});
  // Then nothing accelerates
  EXPECT_EQ(d.norm(), 0.0);
}

TEST(GliderModel, InputAffineSplitReproducesTheDerivative) {
  const GliderModel model(miniglider_params());
  State s;
  s.x << 1.0, -2.0, 0.5, 0.1, -0.4, 0.7, 0.3, 0.02, 0.05, 0.01, -0.02, 0.03;
  const Input u{0.01, -0.02, 0.6};
  const Vector12 d = model.derivative(s, u);
  const InputAffineAccel a = model.input_affine(s.x);
  const Eigen::Vector4d w(u.m0, u.rp1, u.delta, u.delta * u.delta);
  const Eigen::Matrix<double, 6, 1> acc = a.drift + a.B * w;
  EXPECT_LT((acc - d.tail<6>()).norm(), 1e-13 * (1.0 + d.tail<6>().norm()));
}
