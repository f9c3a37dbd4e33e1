// Preparation of a small VE: σ0 within 1 %, Z within 0.1 of its target, deterministic.
#include "MicroTestSupport.hpp"
#include "micro/Preparation.hpp"
#include "micro/QuasiStaticDriver.hpp"

#include <gtest/gtest.h>

namespace csm::micro {
namespace {

TEST(Preparation, SmallVeReachesPressureAndCoordination) {
  PackingSettings packing;
  packing.count = 100;
  packing.mean_radius = testing::kRadius;
  packing.seed = 7;
  PreparationSettings prep;
  prep.pressure = testing::kSigma0;
  prep.target_coordination = 3.3;
  const ContactParameters p = testing::table1();
  DynamicsSettings dyn;
  PreparationReport report;
  VolumeElement ve = prepare_volume_element(packing, prep, p, dyn, &report);
  const VeResponse r = measure(ve, p);
  std::printf("friction %.4f Z %.3f e %.4f compactions %d steps %lld s %.4g %.4g %.4g\n",
              report.compaction_friction, ve.coordination(), ve.void_ratio(), report.compactions,
              static_cast<long long>(report.dem_steps), r.cauchy(0, 0), r.cauchy(1, 1),
              r.cauchy(0, 1));
  EXPECT_NEAR(-r.cauchy(0, 0), prep.pressure, 0.01 * prep.pressure);
  EXPECT_NEAR(-r.cauchy(1, 1), prep.pressure, 0.01 * prep.pressure);
  EXPECT_NEAR(ve.coordination(), prep.target_coordination, prep.coordination_tolerance);
  EXPECT_DOUBLE_EQ(ve.cohesive_coordination(), ve.coordination());
  EXPECT_LT((ve.deformation_gradient() - Eigen::Matrix2d::Identity()).norm(), 1e-14);
}

}  // namespace
}  // namespace csm::micro
