// The Verlet list in sheared and stretched periodic cells, and VEs read from packings.
#include "MicroTestSupport.hpp"
#include "micro/ContactForces.hpp"
#include "micro/NeighbourList.hpp"
#include "micro/PeriodicCell.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace csm::micro {
namespace {

using testing::kRadius;

/// Every pair within r_i + r_j + skin by brute force over the nearest image.
std::vector<std::pair<std::int32_t, std::int32_t>> brute_force(const VolumeElement& ve,
                                                               double skin) {
  std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
  const auto& g = ve.grains;
  for (int a = 0; a < static_cast<int>(g.size()); ++a)
    for (int b = a + 1; b < static_cast<int>(g.size()); ++b) {
      double dsx = g.sx[b] - g.sx[a], dsy = g.sy[b] - g.sy[a];
      nearest_image(dsx, dsy);
      if ((ve.cell * Eigen::Vector2d(dsx, dsy)).norm() < g.radius[a] + g.radius[b] + skin)
        pairs.emplace_back(a, b);
    }
  return pairs;
}

// The nearest image's rounding: halves to even, the value of std::nearbyint in the default
// rounding mode over the whole range the cell needs (and far beyond it).
TEST(PeriodicCell, NearestIntegerIsNearbyint) {
  EXPECT_EQ(nearest_integer(0.7), 1.0);
  EXPECT_EQ(nearest_integer(-0.7), -1.0);
  EXPECT_EQ(nearest_integer(0.49999999999999994), 0.0);
  EXPECT_EQ(nearest_integer(2.5), 2.0);
  EXPECT_EQ(nearest_integer(-1.5), -2.0);
  EXPECT_EQ(nearest_integer(1e15 + 0.25), 1e15);
  std::mt19937_64 random(7);
  for (const double range : {3.0, 1e6, 1e15}) {
    std::uniform_real_distribution<double> x(-range, range);
    for (int k = 0; k < 100000; ++k) {
      const double v = x(random);
      ASSERT_EQ(nearest_integer(v), std::nearbyint(v)) << v;
    }
  }
}

class ShearedCell : public ::testing::TestWithParam<double> {};

TEST_P(ShearedCell, BinnedListEqualsBruteForce) {
  VolumeElement ve = testing::prepared_ve();
  Eigen::Matrix2d F;
  F << 1.1, GetParam(), 0.05, 0.9;
  ve.cell = F * ve.cell;
  const double skin = 0.1 * kRadius;
  NeighbourList list(skin);
  list.build(ve.cell, ve.grains);
  EXPECT_EQ(list.pairs(), brute_force(ve, skin));
  EXPECT_GT(list.pairs().size(), ve.grain_count());
  EXPECT_FALSE(list.needs_rebuild(ve.cell, ve.grains));
  // A stretch by ε moves pairs within the cutoff c ≈ 2.5r by up to √2·ε·c: the list survives
  // ε = 1e-3 (0.0035r < skin 0.1r) and not ε = 5e-2 (0.18r).
  ve.cell *= 1.001;
  EXPECT_FALSE(list.needs_rebuild(ve.cell, ve.grains));
  ve.cell *= 1.05;
  EXPECT_TRUE(list.needs_rebuild(ve.cell, ve.grains));
}

INSTANTIATE_TEST_SUITE_P(Shears, ShearedCell, ::testing::Values(0.0, 0.3, -0.6, 1.2));

/// Bitwise equality of the per-grain forces, torques and stress of two force evaluations.
bool same_forces(const ContactForces& a, const ContactForces& b) {
  const auto same = [](const std::vector<double>& x, const std::vector<double>& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0;
  };
  return same(a.fx(), b.fx()) && same(a.fy(), b.fy()) && same(a.torque(), b.torque()) &&
         std::memcmp(a.stress().data(), b.stress().data(), 4 * sizeof(double)) == 0;
}

// A run may start from the list an earlier run ended with: while that list holds it is used
// without a build, once the cell has moved beyond the skin it is rebuilt, a list of another
// skin is replaced; the forces are the bits of a fresh list's every time.
TEST(ContactForces, ACarriedListGivesTheForcesOfAFreshOne) {
  const ContactParameters p = testing::table1();
  VolumeElement start = testing::prepared_ve();
  ContactForces first(start, p, 0.0);
  first.compute(Eigen::Matrix2d::Zero(), 0.0);
  NeighbourList carried = first.release_list();
  ASSERT_EQ(carried.builds(), 1);
  for (const double stretch : {1.001, 1.05}) {
    VolumeElement a = testing::prepared_ve(), b = a;
    a.cell *= stretch;
    b.cell *= stretch;
    ContactForces fresh(a, p, 0.0), reused(b, p, 0.0, std::move(carried));
    fresh.compute(Eigen::Matrix2d::Zero(), 0.0);
    reused.compute(Eigen::Matrix2d::Zero(), 0.0);
    EXPECT_TRUE(same_forces(fresh, reused)) << stretch;
    EXPECT_EQ(reused.list_builds(), stretch < 1.01 ? 1 : 2) << stretch;  // 5 %: beyond the skin
    carried = reused.release_list();
  }
  VolumeElement c = testing::prepared_ve(), d = c;
  ContactForces fresh(c, p, 0.0), other_skin(d, p, 0.0, NeighbourList(0.5 * kRadius));
  fresh.compute(Eigen::Matrix2d::Zero(), 0.0);
  other_skin.compute(Eigen::Matrix2d::Zero(), 0.0);
  EXPECT_TRUE(same_forces(fresh, other_skin));
  EXPECT_EQ(other_skin.list_builds(), 1);
}

TEST(NeighbourList, RefusesACellTooSmallForAUniqueImage) {
  VolumeElement ve =
      testing::disks(3.0 * kRadius * Eigen::Matrix2d::Identity(),
                     {{0.5 * kRadius, kRadius, kRadius}, {2 * kRadius, kRadius, kRadius}});
  NeighbourList list(0.1 * kRadius);
  EXPECT_THROW(list.build(ve.cell, ve.grains), std::invalid_argument);
}

TEST(Packing, TouchingPairsAreBondedAndOverlapsBecomeContacts) {
  const ContactParameters p = testing::table1();
  const Eigen::Matrix2d H = 20.0 * kRadius * Eigen::Matrix2d::Identity();
  const double r = kRadius;
  const std::vector<Eigen::Vector3d> xyr{{5 * r, 5 * r, r},
                                         {7 * r + 0.5e-6 * r, 5 * r, r},  // gap 0.5e-6 r
                                         {9 * r + 3e-6 * r, 5 * r, r},    // gap 2.5e-6 r
                                         {5 * r, 7 * r - 1e-3 * r, r}};   // overlap 1e-3 r
  const VolumeElement bonded = volume_element_from_packing(H, xyr, p, 2650.0, true);
  ASSERT_EQ(bonded.contacts.size(), 2u);
  EXPECT_EQ(bonded.contacts.i[0], 0);
  EXPECT_EQ(bonded.contacts.j[0], 1);
  EXPECT_EQ(bonded.contacts.j[1], 3);
  EXPECT_EQ(bonded.bonded_count(), 2);
  const VolumeElement loose = volume_element_from_packing(H, xyr, p, 2650.0, false);
  ASSERT_EQ(loose.contacts.size(), 1u);  // only the overlapping pair touches
  EXPECT_EQ(loose.bonded_count(), 0);
  EXPECT_EQ(loose.reference_cell, H);
  EXPECT_THROW(volume_element_from_packing(H, {{0, 0, r}, {1, 1, -r}}, p, 2650.0, true),
               std::invalid_argument);
  Eigen::Matrix2d mirrored = H;
  mirrored.col(0) *= -1.0;  // det < 0
  EXPECT_THROW(volume_element_from_packing(mirrored, xyr, p, 2650.0, true), std::invalid_argument);
}

TEST(Packing, RandomGasIsDeterministicAndWithinTheRadiusRange) {
  PackingSettings packing;
  packing.count = 50;
  packing.mean_radius = kRadius;
  packing.seed = 42;
  const VolumeElement a = random_gas(packing, 0.3), b = random_gas(packing, 0.3);
  EXPECT_EQ(a.grains.sx, b.grains.sx);
  EXPECT_EQ(a.grains.radius, b.grains.radius);
  for (double r : a.grains.radius) {
    EXPECT_GE(r, 0.8 * kRadius);
    EXPECT_LT(r, 1.2 * kRadius);
  }
  EXPECT_NEAR(a.solid_area() / a.area(), 0.3, 1e-12);
  EXPECT_TRUE(brute_force(a, 0.0).empty());
  packing.seed = 43;
  EXPECT_NE(random_gas(packing, 0.3).grains.sx, a.grains.sx);
}

}  // namespace
}  // namespace csm::micro
