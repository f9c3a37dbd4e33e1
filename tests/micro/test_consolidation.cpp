// Isotropic consolidation of a prepared, bonded VE to another confining pressure.
#include "MicroTestSupport.hpp"
#include "micro/Consolidation.hpp"
#include "micro/QuasiStaticDriver.hpp"

#include <gtest/gtest.h>

namespace csm::micro {
namespace {

double mean_pressure(VolumeElement ve) {
  return -0.5 * measure(ve, testing::table1()).cauchy.trace();
}

// Unloading to 2 MPa and loading to 12 MPa reach the pressure (servo held to 10 times the
// stress tolerance), make the reached cell the reference (F = I for the test that follows),
// and change the volume in the sense of the pressure change; no bond breaks on the way.
TEST(Consolidation, ReachesThePressureAndMakesItTheReference) {
  const VolumeElement& prepared = testing::prepared_ve();
  const DynamicsSettings dynamics = testing::quasi_static();
  for (double pressure : {2.0e6, 12.0e6}) {
    const VolumeElement ve = consolidated(prepared, pressure, testing::table1(), dynamics);
    EXPECT_NEAR(mean_pressure(ve), pressure, 1e-4 * pressure) << pressure;
    EXPECT_TRUE(ve.deformation_gradient().isApprox(Eigen::Matrix2d::Identity(), 1e-14));
    const double volume_change = ve.cell.determinant() / prepared.cell.determinant() - 1.0;
    if (pressure < testing::kSigma0)
      EXPECT_GT(volume_change, 0.0);
    else
      EXPECT_LT(volume_change, 0.0);
    EXPECT_EQ(ve.broken_bonds, prepared.broken_bonds);
  }
}

TEST(Consolidation, RefusesANonPositivePressure) {
  EXPECT_THROW(
      consolidated(testing::prepared_ve(), 0.0, testing::table1(), testing::quasi_static()),
      std::invalid_argument);
}

}  // namespace
}  // namespace csm::micro
