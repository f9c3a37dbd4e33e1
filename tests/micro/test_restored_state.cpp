// The checks of a VE state read back from a file (micro/RestoredState.hpp): each absurd value is
// refused with its name, the states csm writes pass.
#include "MicroTestSupport.hpp"
#include "micro/RestoredState.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace csm::micro {
namespace {

using testing::kRadius;
using testing::two_disks;

std::string refusal(const VolumeElement& ve) {
  return testing::invalid_argument_message([&] { check_restored_state(ve); });
}

TEST(RestoredState, PreparedStateAndTouchingDisksPass) {
  EXPECT_EQ(refusal(testing::prepared_ve()), "");
  EXPECT_EQ(refusal(two_disks(2.0 * kRadius)), "");
  // Overlapping by half a radius (centre distance 1.5 r): deep, but the law's business.
  EXPECT_EQ(refusal(two_disks(1.5 * kRadius)), "");
}

TEST(RestoredState, CentreInsideAnotherGrainIsRefused) {
  // Centre distance 0.9 r < r: grain 1's centre lies inside grain 0.
  const std::string why = refusal(two_disks(0.9 * kRadius));
  EXPECT_NE(why.find("grains 0 and 1 overlap"), std::string::npos) << why;
  VolumeElement same = two_disks(2.0 * kRadius);
  same.grains.sx[1] = same.grains.sx[0];
  EXPECT_NE(refusal(same).find("overlap"), std::string::npos);
}

TEST(RestoredState, NonFiniteValuesAreRefusedByName) {
  VolumeElement ve = two_disks(2.0 * kRadius);
  ve.grains.vy[1] = std::numeric_limits<double>::infinity();
  EXPECT_NE(refusal(ve).find("grain 1's vy is inf"), std::string::npos) << refusal(ve);
  ve = two_disks(2.0 * kRadius);
  ve.cell(1, 0) = std::nan("");
  EXPECT_NE(refusal(ve).find("the cell matrix H21 is nan"), std::string::npos) << refusal(ve);
  ve = two_disks(2.0 * kRadius);
  ve.density = 0.0;
  EXPECT_NE(refusal(ve).find("density must be > 0"), std::string::npos);
  ve = two_disks(2.0 * kRadius);
  ve.grains.radius[0] = -kRadius;
  EXPECT_NE(refusal(ve).find("grain 0's radius must be > 0"), std::string::npos);
}

TEST(RestoredState, GrainsFarOutsideTheCellAreRefused) {
  VolumeElement ve = two_disks(2.0 * kRadius);
  ve.grains.sx[0] += 5.0;  // a periodic image five cells away: the same packing
  EXPECT_EQ(refusal(ve), "");
  ve.grains.sx[0] = kMaxReducedPosition + 1.0;
  EXPECT_NE(refusal(ve).find("grain 0 lies more than 10000 cells from its cell"), std::string::npos)
      << refusal(ve);
}

TEST(RestoredState, DegenerateReferenceCellAndSingleGrainAreRefused) {
  VolumeElement ve = two_disks(2.0 * kRadius);
  ve.reference_cell(0, 0) = 0.0;
  EXPECT_NE(refusal(ve).find("reference cell must have a positive determinant"), std::string::npos);
  ve = two_disks(2.0 * kRadius);
  ve.grains.resize(1);
  ve.grains.radius[0] = kRadius;
  EXPECT_NE(refusal(ve).find("at least two grains, got 1"), std::string::npos);
}

}  // namespace
}  // namespace csm::micro
