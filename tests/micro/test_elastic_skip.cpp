// The elastic skip of VolumePoint: which steps count as elastic unloadings, and the linearised
// answers that replace the DEM after one, against the hexagonal lattice's closed-form moduli.
#include <gtest/gtest.h>

#include <cmath>

#include "MicroTestSupport.hpp"
#include "micro/ElasticUnloading.hpp"
#include "micro/VolumePoint.hpp"

namespace csm::micro {
namespace {

using testing::kRadius;

ContactParameters lattice_contacts() {
  return ContactParameters::from_dimensionless(750.0, 2.0, 0.5, 6.0, 6.0, 0.1, 2.0,
                                               testing::kSigma0, kRadius);
}

/// A symmetric (pure) shear of amount γ: F = I + γ/2 (e1⊗e2 + e2⊗e1).
Eigen::Matrix2d pure_shear(double gamma) {
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  F(0, 1) = F(1, 0) = 0.5 * gamma;
  return F;
}

/// σ12 of the hexagonal lattice under pure shear γ: 2μ·γ/2 with μ = (√3/4)(kn + kt).
double lattice_shear_stress(const ContactParameters& p, double gamma) {
  return std::sqrt(3.0) / 4.0 * (p.kn + p.kt) * gamma;
}

VolumePoint skipping_lattice(double reach) {
  const ContactParameters p = lattice_contacts();
  VolumeElement ve = testing::hexagonal_lattice(4, 2);
  testing::bond_touching(ve, p);
  DynamicsSettings dynamics = testing::quasi_static();
  dynamics.elastic_skip_strain = reach;
  TangentSettings tangent;
  tangent.scheme = DifferenceScheme::central;
  tangent.perturbation = 1e-7;
  return VolumePoint(std::move(ve), p, dynamics, tangent);
}

/// Evaluates at F, expects a converged answer, commits it.
VeResponse step_to(VolumePoint& point, const Eigen::Matrix2d& F) {
  const VeResponse r = point.evaluate(F, false);
  EXPECT_TRUE(r.converged) << r.failure;
  point.commit();
  return r;
}

TEST(ElasticUnloading, LoadingIsNotUnloadingIsAndABreakIsNot) {
  const ContactParameters p = lattice_contacts();
  VolumePoint point = skipping_lattice(0.0);
  const VolumeElement rest = point.committed();
  step_to(point, pure_shear(4e-6));
  const VolumeElement loaded = point.committed();
  EXPECT_FALSE(elastic_unloading(rest, loaded, p)) << "the bonds came closer to rupture";
  step_to(point, pure_shear(2e-6));
  EXPECT_TRUE(elastic_unloading(loaded, point.committed(), p));
  VolumeElement broken = point.committed();
  broken.broken_bonds += 1;
  EXPECT_FALSE(elastic_unloading(loaded, broken, p)) << "a bond broke";
}

TEST(ElasticUnloading, AContactAtItsCoulombCapIsSlipping) {
  const ContactParameters p = testing::table1();
  VolumeElement ve = testing::two_disks(1.99 * kRadius);
  const double fn = p.kn * 0.01 * kRadius;
  ve.contacts.push_back(0, 1, false, 0.5 * p.mu * fn, 0.0);
  EXPECT_EQ(contact_reserve(ve, p).at_cap, 0);
  ve.contacts.ft[0] = 2.0 * p.mu * fn;  // beyond the cap: the law clamps it onto the cap
  EXPECT_EQ(contact_reserve(ve, p).at_cap, 1);
  EXPECT_EQ(contact_reserve(ve, p).max_rupture_index, -std::numeric_limits<double>::infinity());
}

TEST(ElasticSkip, AfterAnElasticUnloadingTheLinearisationAnswersWithinReach) {
  const ContactParameters p = lattice_contacts();
  VolumePoint point = skipping_lattice(1e-5);
  EXPECT_GT(step_to(point, pure_shear(4e-6)).dem_steps, 0);
  EXPECT_GT(step_to(point, pure_shear(2e-6)).dem_steps, 0) << "loading before: no skip";
  const std::int64_t committed_steps = point.committed().steps;

  const VeResponse first = point.evaluate(pure_shear(1e-6), false);
  ASSERT_TRUE(first.converged && first.has_tangent) << first.failure;
  EXPECT_GT(first.dem_steps, 0) << "the committed state's tangent is computed once";
  EXPECT_NEAR(first.cauchy(0, 1), lattice_shear_stress(p, 1e-6),
              1e-4 * lattice_shear_stress(p, 1e-6));
  const VeResponse second = point.evaluate(pure_shear(-1e-6), true);
  ASSERT_TRUE(second.converged) << second.failure;
  EXPECT_EQ(second.dem_steps, 0) << "within reach, no DEM at all";
  EXPECT_EQ(second.tangent, first.tangent);
  EXPECT_NEAR(second.cauchy(0, 1), lattice_shear_stress(p, -1e-6),
              1e-4 * lattice_shear_stress(p, 1e-6));
  point.commit();
  EXPECT_EQ(point.committed().steps, committed_steps) << "the committed VE did not move";

  const VeResponse beyond = step_to(point, pure_shear(-2e-5));
  EXPECT_GT(beyond.dem_steps, 0) << "beyond the reach the DEM runs";
  EXPECT_NEAR(beyond.cauchy(0, 1), lattice_shear_stress(p, -2e-5),
              1e-4 * lattice_shear_stress(p, 2e-5));
}

TEST(ElasticSkip, ReachZeroNeverSkipsAndAStepThatRanTheDemKeepsRunningIt) {
  VolumePoint off = skipping_lattice(0.0);
  step_to(off, pure_shear(4e-6));
  step_to(off, pure_shear(2e-6));
  EXPECT_GT(off.evaluate(pure_shear(1e-6), false).dem_steps, 0);

  VolumePoint on = skipping_lattice(1e-5);
  step_to(on, pure_shear(4e-6));
  step_to(on, pure_shear(2e-6));
  ASSERT_GT(on.evaluate(pure_shear(3e-5), false).dem_steps, 0);
  EXPECT_GT(on.evaluate(pure_shear(1e-6), false).dem_steps, 0)
      << "back within reach, but this step has a DEM trial";
}

TEST(ElasticSkip, TheElasticFlagSurvivesFlattenAndTheTangentIsRecomputedBitForBit) {
  VolumePoint original = skipping_lattice(1e-5);
  step_to(original, pure_shear(4e-6));
  step_to(original, pure_shear(2e-6));
  VolumePoint restored = VolumePoint::unflatten(original.flatten());
  EXPECT_EQ(restored.dynamics().elastic_skip_strain, 1e-5);
  const VeResponse a = original.evaluate(pure_shear(1e-6), true);
  const VeResponse b = restored.evaluate(pure_shear(1e-6), true);
  ASSERT_TRUE(a.converged && b.converged);
  EXPECT_GT(b.dem_steps, 0) << "restored: skipping, with its own tangent";
  EXPECT_EQ(a.dem_steps, b.dem_steps);
  EXPECT_EQ(a.tangent, b.tangent);
  EXPECT_EQ(a.piola, b.piola);
}

}  // namespace
}  // namespace csm::micro
