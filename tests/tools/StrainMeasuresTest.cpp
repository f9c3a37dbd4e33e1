// Strain measures of the output: Green-Lagrange strain and the plane-strain von Mises strain.
#include "comm/output/StrainMeasures.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace csm::output {
namespace {

TEST(StrainMeasures, GreenLagrangeOfSimpleShear) {
  const double g = 0.3;
  const Eigen::Matrix2d F = (Eigen::Matrix2d() << 1.0, g, 0.0, 1.0).finished();
  const Eigen::Matrix2d E = green_lagrange(F);
  EXPECT_DOUBLE_EQ(E(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(E(0, 1), g / 2);
  EXPECT_DOUBLE_EQ(E(1, 0), g / 2);
  EXPECT_NEAR(E(1, 1), g * g / 2, 1e-16);
}

TEST(StrainMeasures, GreenLagrangeIsBlindToRotation) {
  const double a = 0.7;
  const Eigen::Matrix2d R =
      (Eigen::Matrix2d() << std::cos(a), -std::sin(a), std::sin(a), std::cos(a)).finished();
  EXPECT_LT(green_lagrange(R).norm(), 1e-15);
}

TEST(StrainMeasures, VonMisesOfUniaxialPlaneStrainIsTwoThirds) {
  // E = diag(x, 0, 0): deviator x·(2/3, -1/3, -1/3), e':e' = 2x²/3, so sqrt(2/3 e':e') = 2|x|/3.
  const Eigen::Matrix2d E = (Eigen::Matrix2d() << -0.03, 0.0, 0.0, 0.0).finished();
  EXPECT_NEAR(von_mises_strain(E), 0.02, 1e-15);
}

TEST(StrainMeasures, VonMisesOfPureShearAndOfIsotropicStrain) {
  // Pure shear E12 = γ/2: e':e' = γ²/2, equivalent strain γ/√3.
  const double gamma = 0.04;
  const Eigen::Matrix2d shear = (Eigen::Matrix2d() << 0.0, gamma / 2, gamma / 2, 0.0).finished();
  EXPECT_NEAR(von_mises_strain(shear), gamma / std::sqrt(3.0), 1e-15);
  // In-plane isotropic E = x·I with E33 = 0 is not isotropic in 3D: deviator x·(1/3, 1/3, -2/3).
  const double x = 0.01;
  EXPECT_NEAR(von_mises_strain(x * Eigen::Matrix2d::Identity()), 2.0 * x / 3.0, 1e-15);
}

}  // namespace
}  // namespace csm::output
