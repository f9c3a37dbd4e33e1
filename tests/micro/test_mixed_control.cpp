// The mixed-control driver on a prepared VE: a drained biaxial path holds σ11 at −σ0.
#include "MicroTestSupport.hpp"
#include "micro/MixedControl.hpp"

#include <gtest/gtest.h>

namespace csm::micro {
namespace {

TEST(MixedControl, DrainedBiaxialHoldsTheLateralStress) {
  VolumeElement ve = testing::prepared_ve();
  DynamicsSettings dyn;
  dyn.stress_tolerance = 1e-4;
  dyn.force_tolerance = 1e-3;
  dyn.max_steps = 200000;
  std::vector<PathRow> rows;
  for (int k = 1; k <= 6; ++k) {
    PathRow row;
    row.stress_controlled = {true, false, false, false};
    row.value = {-testing::kSigma0, 0.0, 0.0, 1.0 - 5e-4 * k};
    rows.push_back(row);
  }
  const auto out = drive_path(ve, rows, testing::table1(), dyn);
  ASSERT_EQ(out.size(), rows.size());
  double last_q = 0.0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const VeResponse& r = out[k];
    ASSERT_TRUE(r.converged) << k << ": " << r.failure;
    EXPECT_NEAR(r.cauchy(0, 0), -testing::kSigma0, 1e-3 * r.cauchy.norm()) << k;
    EXPECT_NEAR(r.deformation_gradient(1, 1), rows[k].value[3], 1e-14);
    EXPECT_NEAR(r.deformation_gradient(0, 1), 0.0, 1e-14);
    const double q = r.cauchy(0, 0) - r.cauchy(1, 1);  // σ1 − σ3, compression positive
    EXPECT_GT(q, last_q) << k;  // hardening in the first 0.3 % of axial strain
    last_q = q;
  }
  EXPECT_NE(ve.deformation_gradient()(0, 0), 1.0);  // the servo moved F11
}

}  // namespace
}  // namespace csm::micro
