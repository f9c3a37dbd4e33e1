// The hold test: its stress part relative to the VE's stress, or to the skeleton floor 1e-4·kn
// once a VE has lost its load-bearing skeleton; its force part against the mean contact force,
// or the floor's contact force 1e-4·kn·⟨a⟩.
#include "MicroTestSupport.hpp"
#include "micro/ContactForces.hpp"
#include "micro/QuasiStaticDriver.hpp"

#include <gtest/gtest.h>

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

TEST(HoldTest, TheUnbalancedForceRatioOfAnIsolatedPairIsOneOrItsShareOfTheFloor) {
  // Two disks pressed together by an overlap of 1e-7 r and nothing else: each grain's
  // resultant is the contact force, so the ratio is 1, however small the force. Against a
  // floor 1000 times that force it is 1e-3.
  const ContactParameters law = table1();
  VolumeElement ve = testing::two_disks(2.0 * testing::kRadius * (1.0 - 0.5e-7));
  ContactForces forces(ve, law, 0.0);
  forces.compute(Eigen::Matrix2d::Zero(), 0.0);
  ASSERT_EQ(forces.contact_count(), 1);
  const double f = law.kn * 1.0e-7 * testing::kRadius;
  EXPECT_NEAR(forces.unbalanced_force_ratio(), 1.0, 1e-12);
  EXPECT_NEAR(forces.unbalanced_force_ratio(1.0e3 * f), 1.0e-3, 1e-9);
  EXPECT_NEAR(forces.unbalanced_force_ratio(1.0e-3 * f), 1.0, 1e-12);  // a floor below: no change
}

}  // namespace
}  // namespace csm::micro
