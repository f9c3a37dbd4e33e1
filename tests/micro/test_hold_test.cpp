// The stress part of the hold test: relative to the VE's stress, and to the skeleton floor
// 1e-4·kn once a VE has lost its load-bearing skeleton.
#include <gtest/gtest.h>

#include "MicroTestSupport.hpp"
#include "micro/QuasiStaticDriver.hpp"

namespace csm::micro {
namespace {

using testing::table1;

Eigen::Matrix2d diagonal(double a, double b) { return Eigen::Vector2d(a, b).asDiagonal(); }

TEST(HoldTest, TheSkeletonFloorIsTheStressOfA1e4Overlap) {
  // κ = 750 at σ0 = 7 MPa: kn = 5.25 GPa, the floor 0.525 MPa (7.5 % of σ0).
  EXPECT_DOUBLE_EQ(skeleton_stress_floor(table1().kn), 1.0e-4 * 750.0 * 7.0e6);
}

TEST(HoldTest, AboveTheFloorTheStressChangeIsRelative) {
  const double floor = skeleton_stress_floor(table1().kn);
  const Eigen::Matrix2d sigma = diagonal(-7.0e6, -8.0e6);
  const double scale = sigma.norm();
  EXPECT_TRUE(stress_settled(sigma, sigma + diagonal(0.0, 1.0e-4 * scale), 1.0e-3, floor));
  EXPECT_FALSE(stress_settled(sigma, sigma + diagonal(0.0, 2.0e-3 * scale), 1.0e-3, floor));
}

TEST(HoldTest, AVeWithoutSkeletonIsMeasuredAgainstTheFloor) {
  // A band VE at Z ≈ 1 (the FBS02 run at 2.2 %): 4 kPa left of 7 MPa, rattlers moving it.
  const double floor = skeleton_stress_floor(table1().kn);
  const Eigen::Matrix2d sigma = diagonal(-2.6e3, -4.0e3);
  const Eigen::Matrix2d small_change = diagonal(0.0, 100.0);  // 2 % of σ, 2e-4 of the floor
  const Eigen::Matrix2d large_change = diagonal(0.0, 1.0e3);  // 2e-3 of the floor
  ASSERT_GT(small_change.norm() / (sigma + small_change).norm(), 1.0e-3);  // relative: never
  EXPECT_TRUE(stress_settled(sigma, sigma + small_change, 1.0e-3, floor));
  EXPECT_FALSE(stress_settled(sigma, sigma + large_change, 1.0e-3, floor));
}

TEST(HoldTest, AnEmptyVeIsSettled) {
  EXPECT_TRUE(stress_settled(Eigen::Matrix2d::Zero(), Eigen::Matrix2d::Zero(), 1.0e-3,
                             skeleton_stress_floor(table1().kn)));
}

}  // namespace
}  // namespace csm::micro
