// The implicit increment's contact status and left-out grains: caps that keep their direction,
// rattlers moved out of the overlaps a correction gave them, sub-increments counted in F, and the
// few corrections of an elastic increment.
#include "MicroTestSupport.hpp"
#include "micro/GrainLu.hpp"
#include "micro/ImplicitIncrement.hpp"
#include "micro/IncrementForces.hpp"
#include "micro/LeftOutGrains.hpp"
#include "micro/QuasiStaticDriver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace csm::micro {
namespace {

using testing::kRadius;

// Two frictional disks whose contact starts on its Coulomb cap (ft = +μ·fn); grain j turns back
// so that the trial force reverses. Assumed sliding, the contact keeps +μ·fn (a force smooth in
// the positions) and says what it wants: below the cap, or the cap in the other direction.
TEST(ImplicitActiveSet, SlidingCapKeepsItsDirectionUntilTheActiveSetMovesIt) {
  const ContactParameters p = testing::table1();
  const double d = 2.0 * kRadius * (1.0 - 1.0e-3), fn = p.kn * (2.0 * kRadius - d);
  VolumeElement start = testing::two_disks(d);
  start.contacts.push_back(0, 1, false, p.mu * fn, 0.0);
  const std::vector<IncrementForces::GrainPair> candidates{{0, 1}};
  const auto turned_back = [&](double ft_trial) {
    VolumeElement end = start;
    end.grains.theta[1] = (ft_trial - p.mu * fn) / (p.kt * kRadius);  // Δu_t = −θ_j·r_j
    return end;
  };
  IncrementForces forces(start, p);
  VolumeElement end = turned_back(-2.0 * p.mu * fn);
  forces.compute(end, 0.0, candidates);
  ASSERT_EQ(forces.touching().size(), 1u);
  EXPECT_EQ(forces.touching()[0].slide, 1);
  EXPECT_EQ(forces.touching()[0].wants_slide, -1);
  forces.store_contacts(end);
  EXPECT_NEAR(end.contacts.ft[0], p.mu * fn, 1e-12 * p.mu * fn);
  EXPECT_EQ(forces.update_active_set(), 1);
  forces.compute(end, 0.0, candidates);
  EXPECT_EQ(forces.touching()[0].slide, -1);
  forces.store_contacts(end);
  EXPECT_NEAR(end.contacts.ft[0], -p.mu * fn, 1e-12 * p.mu * fn);

  IncrementForces unloaded(start, p);
  VolumeElement relieved = turned_back(0.25 * p.mu * fn);
  unloaded.compute(relieved, 0.0, candidates);
  EXPECT_EQ(unloaded.touching()[0].wants_slide, 0);
  EXPECT_EQ(unloaded.update_active_set(), 1);
  unloaded.compute(relieved, 0.0, candidates);
  unloaded.store_contacts(relieved);
  EXPECT_NEAR(relieved.contacts.ft[0], 0.25 * p.mu * fn, 1e-9 * p.mu * fn);
}

// Grains 0 and 1 touch along x; grain 2, left out of K, overlaps grain 1 alone: it is moved out
// along their normal to the clearance of 1e-9⟨a⟩. Overlapping both (a cage), it stays.
TEST(ImplicitActiveSet, LeftOutGrainOverlappingOneGrainIsMovedOutOfIt) {
  const ContactParameters p = testing::table1();
  const double r = kRadius, d = 2.0 * r * (1.0 - 1.0e-3);
  const Eigen::Matrix2d H = 40.0 * r * Eigen::Matrix2d::Identity();
  const std::vector<bool> left_out{false, false, true};
  const std::vector<IncrementForces::GrainPair> candidates{{0, 1}, {0, 2}, {1, 2}};
  const auto placed = [&](double x2, double y2) {
    VolumeElement ve =
        testing::disks(H, {{10 * r, 10 * r, r}, {10 * r + d, 10 * r, r}, {x2, y2, r}});
    IncrementForces forces(ve, p);
    forces.compute(ve, 0.0, candidates);
    const VolumeElement start = ve;
    const bool moved = place_left_out_grains(ve, start, left_out, forces, 0.0, candidates);
    return std::make_pair(moved, ve);
  };
  const auto [moved, ve] = placed(10 * r + d + 0.3 * r, 10 * r + 1.9 * r);
  EXPECT_TRUE(moved);
  const double clearance = 1.0e-9 * ve.mean_radius();
  EXPECT_NEAR(ve.branch(1, 2).norm(), 2.0 * r + clearance, 1e-6 * clearance);
  EXPECT_GT(ve.branch(0, 2).norm(), 2.0 * r);
  const auto [caged, cage] = placed(10 * r + 0.5 * d, 10 * r + 1.6 * r);
  EXPECT_FALSE(caged);
  EXPECT_LT(cage.branch(0, 2).norm(), 2.0 * r);
  EXPECT_LT(cage.branch(1, 2).norm(), 2.0 * r);
}

// Grain 2 is held by K (not left out) but touched nothing at the last compute (its pair lost,
// or left open by the grazing rule, since K was built); a correction then pushed it into grain 1
// alone: it is loose, and moved out as a left-out grain is. Had it touched grain 1 at that
// compute, K would answer for the overlap, and it stays.
TEST(ImplicitActiveSet, GrainLooseSinceTheStiffnessIsMovedOutOfItsOneOverlap) {
  const ContactParameters p = testing::table1();
  const double r = kRadius, d = 2.0 * r * (1.0 - 1.0e-3);
  const Eigen::Matrix2d H = 40.0 * r * Eigen::Matrix2d::Identity();
  const std::vector<bool> held_by_K(3, false);
  const std::vector<IncrementForces::GrainPair> candidates{{0, 1}, {0, 2}, {1, 2}};
  const auto ve_with_grain_2_at = [&](double y2) {
    return testing::disks(
        H, {{10 * r, 10 * r, r}, {10 * r + d, 10 * r, r}, {10 * r + d + 0.3 * r, y2, r}});
  };
  const auto placed = [&](double y2_at_compute) {
    const VolumeElement at_compute = ve_with_grain_2_at(y2_at_compute);
    IncrementForces forces(at_compute, p);
    forces.compute(at_compute, 0.0, candidates);
    VolumeElement ve = ve_with_grain_2_at(10 * r + 1.9 * r);
    const bool moved = place_left_out_grains(ve, ve, held_by_K, forces, 0.0, candidates);
    return std::make_pair(moved, ve);
  };
  const auto [moved, ve] = placed(10 * r + 2.5 * r);
  EXPECT_TRUE(moved);
  const double clearance = 1.0e-9 * ve.mean_radius();
  EXPECT_NEAR(ve.branch(1, 2).norm(), 2.0 * r + clearance, 1e-6 * clearance);
  EXPECT_GT(ve.branch(0, 2).norm(), 2.0 * r);
  const auto [held, touching] = placed(10 * r + 1.9 * r);
  EXPECT_FALSE(held);
  EXPECT_LT(touching.branch(1, 2).norm(), 2.0 * r);
}

/// The prepared 100-grain VE compressed dynamically by 0.5 % (a committed state whose cell is
/// not its reference).
VolumeElement compressed_ve() {
  VolumeElement ve = testing::prepared_ve();
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  F(1, 1) = 0.995;
  drive_to(ve, F, testing::table1(), testing::quasi_static());
  return ve;
}

// A macro increment of 5e-4 from the compressed cell is one sub-increment of 5e-4 (|ΔF| in the
// reference cell), bit for bit the solve of the whole increment at once, although its ramp
// H_end·H⁻¹ − I is 5e-4/0.995 long.
TEST(ImplicitActiveSet, SubIncrementsAreCountedInTheDeformationGradient) {
  const ContactParameters p = testing::table1();
  DynamicsSettings s = testing::quasi_static();
  s.solver = VeSolver::implicit;
  s.force_tolerance = 1.0e-8;
  s.stress_tolerance = 1.0e-8;
  const VolumeElement start = compressed_ve();
  Eigen::Matrix2d F = start.deformation_gradient();
  F(1, 1) -= 5.0e-4;
  VolumeElement by_parts = start, at_once = start;
  GrainLu lu_parts, lu_once;
  const VeResponse a = implicit_increment(by_parts, F, p, s, lu_parts);
  s.implicit_substep = 1.0;
  const VeResponse b = implicit_increment(at_once, F, p, s, lu_once);
  ASSERT_TRUE(a.converged) << a.failure;
  EXPECT_EQ(a.implicit_iterations, b.implicit_iterations);
  EXPECT_EQ(a.cauchy, b.cauchy);
}

// An elastic increment of 5e-4 of the prepared 100-grain VE at the default tolerances: the
// first correction takes the stiffness of the affine iterate and the left-out grains are moved
// after every correction, so Newton needs its few corrections and the end state passes the
// DEM's own test with the iteration's stress.
TEST(ImplicitActiveSet, ElasticIncrementConvergesInAFewCorrections) {
  const ContactParameters p = testing::table1();
  DynamicsSettings s;
  s.solver = VeSolver::implicit;
  VolumeElement ve = testing::prepared_ve();
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  F(1, 1) = 1.0 - 5.0e-4;
  GrainLu lu;
  const VeResponse r = implicit_increment(ve, F, p, s, lu);
  ASSERT_TRUE(r.converged) << r.failure;
  std::printf("100-grain VE, 5e-4 at the default tolerances: %lld corrections, ratio %.2e\n",
              static_cast<long long>(r.implicit_iterations), r.unbalanced_force_ratio);
  EXPECT_LE(r.implicit_iterations, 4);
  EXPECT_LT(r.unbalanced_force_ratio, s.force_tolerance);
}

// Drained: σ11 held at −σ0 by the implicit increment's secant iteration while F22 shortens by
// 5e-4. Each trial after the first starts from the last one's grains and active set, and the
// answer is the dynamic servo's to the servo's tolerance.
TEST(ImplicitActiveSet, StressControlledIncrementWarmStartsItsTrials) {
  const ContactParameters p = testing::table1();
  DynamicsSettings dynamic = testing::quasi_static();
  dynamic.stress_tolerance = 1.0e-6;
  dynamic.force_tolerance = 1.0e-5;
  DynamicsSettings implicit = dynamic;
  implicit.solver = VeSolver::implicit;
  StressControl control;
  control.controlled[0] = true;
  control.target(0, 0) = -testing::kSigma0;
  control.compliance[0] = 1.0 / p.kn;
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  F(1, 1) = 1.0 - 5.0e-4;
  VolumeElement by_dem = testing::prepared_ve(), by_newton = testing::prepared_ve();
  const VeResponse d = drive_to(by_dem, F, p, dynamic, &control);
  GrainLu lu;
  const VeResponse n = implicit_increment(by_newton, F, p, implicit, lu, &control);
  ASSERT_TRUE(d.converged) << d.failure;
  ASSERT_TRUE(n.converged) << n.failure;
  std::printf(
      "drained increment: F11 %.9f (dynamic %.9f), sigma22 %.6e (dynamic %.6e) Pa, "
      "%lld corrections\n",
      by_newton.deformation_gradient()(0, 0), by_dem.deformation_gradient()(0, 0), n.cauchy(1, 1),
      d.cauchy(1, 1), static_cast<long long>(n.implicit_iterations));
  const double servo = 10.0 * implicit.stress_tolerance * n.cauchy.norm();
  EXPECT_LT(std::fabs(n.cauchy(0, 0) - control.target(0, 0)), servo);
  EXPECT_LT(std::fabs(n.cauchy(1, 1) - d.cauchy(1, 1)), 2.0 * servo);
  EXPECT_LE(n.implicit_iterations, 12);
}

}  // namespace
}  // namespace csm::micro
