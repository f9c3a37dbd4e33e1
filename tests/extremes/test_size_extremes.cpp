// Size and strain extremes: VEs of 20 grains and fewer (down to the smallest periodic cell that
// fits the neighbour search), and a VE driven drained to 15 % axial strain, far into softening.
#include "ExtremeVolumes.hpp"
#include "micro/QuasiStaticDriver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace csm::micro::extremes {
namespace {

std::string preparation_error(int grains) {
  try {
    prepared(grains, Material{});
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

class TinyVolume : public ::testing::TestWithParam<int> {};

TEST_P(TinyVolume, PreparedAtSigma0AndDrainedTwoPercent) {
  const Material m;
  VolumeElement ve = prepared(GetParam(), m);
  EXPECT_NEAR(pressure(measure(ve, m.contact()).cauchy), m.sigma0, 0.01 * m.sigma0);
  EXPECT_NEAR(ve.coordination(), 3.05, 0.1);
  const auto path = drive_path(ve, drained_compression(m.sigma0, 2e-3, 10), m.contact(), {});
  EXPECT_TRUE(all_converged_and_finite(path));
}

INSTANTIATE_TEST_SUITE_P(Extremes, TinyVolume, ::testing::Values(10, 20),
                         [](const auto& info) { return std::to_string(info.param) + "_grains"; });

TEST(TinyVolume, TooFewGrainsAreRefusedWithTheReason) {
  // 8 grains: Z moves in steps of 0.25 and no compaction friction lands within 0.1 of 3.05.
  EXPECT_NE(preparation_error(8).find("no compaction friction in [0, 2.000000] reaches Z"),
            std::string::npos)
      << preparation_error(8);
  // 7 grains: the compacted cell is narrower than the neighbour search needs, 2·(2 r_max + skin).
  EXPECT_NE(preparation_error(7).find("is too small for grains of radius"), std::string::npos)
      << preparation_error(7);
}

TEST(TinyVolume, NineGrainsStopWithAClearErrorOnceTheCellIsTooNarrow) {
  // A 9-grain cell is 5.8 ⟨a⟩ wide; compressed it falls below 2·(2 r_max + skin) = 4.8 ⟨a⟩ at
  // 12.8 % axial strain. Under the lateral servo the end cell is not known before the run, so
  // the neighbour search throws there (csm ve exits 1, naming it; a prescribed F is refused
  // before the run instead, VolumePoint.ACellTooNarrow…) after every earlier row converged.
  const Material m;
  VolumeElement ve = prepared(9, m);
  int rows = 0;
  try {
    for (const PathRow& row : drained_compression(m.sigma0, 2e-3, 75)) {
      const auto r = drive_path(ve, {row}, m.contact(), {});
      ASSERT_TRUE(all_converged_and_finite(r)) << "row " << rows + 1;
      ++rows;
    }
    ADD_FAILURE() << "the 9-grain cell reached 15 % axial strain";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is too small for grains of radius"), std::string::npos)
        << e.what();
  }
  std::printf("9 grains: %d rows (%.1f %% axial strain) converged before the cell was too narrow\n",
              rows, 0.2 * rows);
  EXPECT_GT(rows, 50);
}

/// Drained to 15 %: the bonded peak comes within the first 2 %, then bonds break and the axial
/// deviator falls below half of it by 6 %. A 30-grain periodic cell cannot localise: later it
/// jams and slips again (q_a between −0.05 and 2.3 σ0, measured), every row in equilibrium.
TEST(FarSoftening, DrainedToFifteenPercentAxialStrain) {
  const Material m;
  VolumeElement ve = prepared(30, m);
  const std::int64_t bonds = ve.bonded_count();
  const auto path = drive_path(ve, drained_compression(m.sigma0, 2e-3, 75), m.contact(), {});
  ASSERT_EQ(path.size(), 75u);
  ASSERT_TRUE(all_converged_and_finite(path));
  EXPECT_DOUBLE_EQ(path.back().deformation_gradient(1, 1), 0.85);
  std::int64_t broken = 0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    EXPECT_GE(path[k].broken_bonds, broken) << k;  // bonds never heal
    broken = path[k].broken_bonds;
    EXPECT_NEAR(path[k].cauchy(0, 0), -m.sigma0, 1e-3 * path[k].cauchy.norm()) << k;
    EXPECT_GT(path[k].deformation_gradient.determinant(), 0.0) << k;
  }
  const auto q_at = [&](std::size_t k) { return axial_deviator(path[k].cauchy); };
  double peak = 0.0, after = 1e300;
  for (std::size_t k = 0; k < 10; ++k) peak = std::max(peak, q_at(k));     // first 2 %
  for (std::size_t k = 10; k < 30; ++k) after = std::min(after, q_at(k));  // 2–6 %
  std::printf(
      "15 %%: peak q_a/sigma0 %.3f in the first 2 %%, lowest %.3f in 2-6 %%, %.3f at 15 %%, "
      "%lld bonds broken of %lld\n",
      peak / m.sigma0, after / m.sigma0, q_at(74) / m.sigma0, static_cast<long long>(broken),
      static_cast<long long>(bonds));
  EXPECT_GT(broken, 0);
  EXPECT_LT(after, 0.5 * peak);  // measured 1.138 → 0.065
}

}  // namespace
}  // namespace csm::micro::extremes
