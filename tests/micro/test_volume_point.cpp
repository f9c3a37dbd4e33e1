// Trial/commit semantics, determinism, budget and objectivity of VolumePoint on a prepared VE.
#include "MicroTestSupport.hpp"
#include "micro/ContactTangent.hpp"
#include "micro/NeighbourList.hpp"
#include "micro/PeriodicCell.hpp"
#include "micro/VolumePoint.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace csm::micro {
namespace {

/// Bitwise equality of two flattened states.
bool same_bits(const FlatState& a, const FlatState& b) {
  if (a.reals.size() != b.reals.size() || a.ints.size() != b.ints.size()) return false;
  for (std::size_t c = 0; c < a.reals.size(); ++c) {
    const auto& x = a.reals[c].values;
    const auto& y = b.reals[c].values;
    if (a.reals[c].name != b.reals[c].name || x.size() != y.size() ||
        std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) != 0)
      return false;
  }
  for (std::size_t c = 0; c < a.ints.size(); ++c)
    if (a.ints[c].name != b.ints[c].name || a.ints[c].values != b.ints[c].values) return false;
  return true;
}

using testing::axial;

Eigen::Matrix2d rotation(double phi) {
  Eigen::Matrix2d R;
  R << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
  return R;
}

/// The prepared VE relaxed tightly once more (so later runs start from rest) as a gp.
VolumePoint relaxed_point(const TangentSettings& tangent = TangentSettings{}) {
  VolumePoint point(testing::prepared_ve(), testing::table1(), testing::quasi_static(), tangent);
  const VeResponse r = point.evaluate(Eigen::Matrix2d::Identity(), false);
  EXPECT_TRUE(r.converged) << r.failure;
  point.commit();
  return point;
}

TEST(VolumePoint, EvaluateNeverChangesTheCommittedState) {
  VolumePoint point(testing::prepared_ve(), testing::table1(), testing::quasi_static(), {});
  const FlatState before = point.committed().flatten();
  const VeResponse r = point.evaluate(axial(1e-3), true);
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_TRUE(same_bits(before, point.committed().flatten()));
  point.rollback();
  EXPECT_EQ(point.trial(), nullptr);
  EXPECT_TRUE(same_bits(before, point.committed().flatten()));
}

TEST(VolumePoint, SameCommittedStateAndFGiveTheSameBitsAndCommitAdoptsTheTrial) {
  VolumePoint point(testing::prepared_ve(), testing::table1(), testing::quasi_static(), {});
  VolumePoint twin = point;
  const VeResponse a = point.evaluate(axial(5e-4), false);
  const VeResponse b = twin.evaluate(axial(5e-4), false);
  ASSERT_TRUE(a.converged && b.converged);
  EXPECT_EQ(std::memcmp(a.cauchy.data(), b.cauchy.data(), sizeof(double) * 4), 0);
  EXPECT_EQ(a.dem_steps, b.dem_steps);
  const FlatState trial = point.trial()->flatten();
  point.commit();
  EXPECT_TRUE(same_bits(trial, point.committed().flatten()));
  EXPECT_THROW(point.commit(), std::logic_error);
  EXPECT_LT(a.cauchy(1, 1), -testing::kSigma0);  // axial compression adds to the pressure
}

// Each trial starts from its start state's Verlet list (the committed one, kept from the run
// that made it) instead of building one: the answers are the bits of a point that has none.
TEST(VolumePoint, TrialsFromACarriedListGiveTheBitsOfAFreshPoint) {
  VolumePoint point = relaxed_point();
  ASSERT_TRUE(point.evaluate(axial(5e-4), false).converged);
  const VeResponse second = point.evaluate(axial(1e-3), false);
  VolumePoint fresh(point.committed(), testing::table1(), testing::quasi_static(), {});
  const VeResponse direct = fresh.evaluate(axial(1e-3), false);
  ASSERT_TRUE(second.converged && direct.converged);
  EXPECT_EQ(std::memcmp(second.cauchy.data(), direct.cauchy.data(), sizeof(double) * 4), 0);
  EXPECT_EQ(second.dem_steps, direct.dem_steps);
  point.commit();
  const VeResponse next = point.evaluate(axial(2e-3), false);
  VolumePoint restarted(point.committed(), testing::table1(), testing::quasi_static(), {});
  const VeResponse again = restarted.evaluate(axial(2e-3), false);
  ASSERT_TRUE(next.converged && again.converged);
  EXPECT_EQ(std::memcmp(next.cauchy.data(), again.cauchy.data(), sizeof(double) * 4), 0);
  EXPECT_TRUE(same_bits(point.trial()->flatten(), restarted.trial()->flatten()));
}

// Newton asks for the stress at a trial, then for the tangent at the same F: the second call
// answers from the trial (no DEM steps for the stress) and gives the bits of a one-call tangent.
TEST(VolumePoint, TangentAskedAtTheLastTrialReusesItAndMatchesAOneCallTangent) {
  VolumePoint point(testing::prepared_ve(), testing::table1(), testing::quasi_static(), {});
  VolumePoint twin = point;
  const VeResponse stress_only = point.evaluate(axial(5e-4), false);
  const VeResponse reused = point.evaluate(axial(5e-4), true);
  const VeResponse at_once = twin.evaluate(axial(5e-4), true);
  ASSERT_TRUE(stress_only.converged && reused.converged && at_once.converged);
  EXPECT_EQ(std::memcmp(reused.cauchy.data(), stress_only.cauchy.data(), sizeof(double) * 4), 0);
  EXPECT_EQ(std::memcmp(reused.tangent.data(), at_once.tangent.data(), sizeof(double) * 16), 0);
  EXPECT_EQ(reused.dem_steps + stress_only.dem_steps, at_once.dem_steps);
  EXPECT_GT(reused.dem_steps, 0);  // the four perturbed drives
  const VeResponse again = point.evaluate(axial(5e-4), true);
  EXPECT_EQ(again.dem_steps, 0);
  EXPECT_GT(point.evaluate(axial(6e-4), false).dem_steps, 0);  // another F drives again
}

// With trial_start = last_trial, a second iterate of the step continues from the first: the
// same bits as committing the first and driving on. The default starts every iterate afresh.
TEST(VolumePoint, LastTrialStartContinuesFromTheStepsLastIterate) {
  DynamicsSettings continuing = testing::quasi_static();
  continuing.trial_start = TrialStart::last_trial;
  VolumePoint point(testing::prepared_ve(), testing::table1(), continuing, {});
  VolumePoint stepwise = point;
  point.evaluate(axial(5e-4), false);
  const VeResponse continued = point.evaluate(axial(8e-4), false);
  stepwise.evaluate(axial(5e-4), false);
  stepwise.commit();
  const VeResponse committed_then_driven = stepwise.evaluate(axial(8e-4), false);
  ASSERT_TRUE(continued.converged && committed_then_driven.converged);
  EXPECT_EQ(
      std::memcmp(continued.cauchy.data(), committed_then_driven.cauchy.data(), sizeof(double) * 4),
      0);

  VolumePoint fresh(testing::prepared_ve(), testing::table1(), testing::quasi_static(), {});
  VolumePoint direct = fresh;
  fresh.evaluate(axial(5e-4), false);
  const VeResponse afresh = fresh.evaluate(axial(8e-4), false);
  const VeResponse at_once = direct.evaluate(axial(8e-4), false);
  EXPECT_EQ(std::memcmp(afresh.cauchy.data(), at_once.cauchy.data(), sizeof(double) * 4), 0);
}

// The budget is spent on the hold: min_steps_per_increment = 10 ramp steps, then a hold that
// needs far more than the 5 steps left.
TEST(VolumePoint, OutOfBudgetReportsNonConvergenceWithoutNaN) {
  DynamicsSettings tight = testing::quasi_static();
  tight.integrator = Integrator::fire;
  tight.max_steps = 15;
  VolumePoint point(testing::prepared_ve(), testing::table1(), tight, {});
  const VeResponse r = point.evaluate(axial(1e-3), true);
  EXPECT_FALSE(r.converged);
  EXPECT_FALSE(r.has_tangent);
  EXPECT_NE(r.failure.find("no equilibrium within max_steps = 15"), std::string::npos) << r.failure;
  EXPECT_TRUE(r.cauchy.allFinite());
  EXPECT_EQ(r.dem_steps, 15);
}

// Gear's ramp of a 1e-3 increment at I = 1e-3 takes ~100 steps: with a budget of 5 the trial
// fails before any DEM step, naming the ramp length.
TEST(VolumePoint, ARampBeyondTheBudgetFailsAtOnce) {
  DynamicsSettings tight = testing::quasi_static();
  tight.max_steps = 5;
  VolumePoint point(testing::prepared_ve(), testing::table1(), tight, {});
  const VeResponse r = point.evaluate(axial(1e-3), true);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.failure.find("beyond max_steps = 5"), std::string::npos) << r.failure;
  EXPECT_EQ(r.dem_steps, 0);
  EXPECT_TRUE(r.cauchy.allFinite());
}

TEST(VolumePoint, NonFiniteOrInvertedDeformationIsAFailureNotANaN) {
  VolumePoint point(testing::prepared_ve(), testing::table1(), testing::quasi_static(), {});
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  F(0, 1) = std::numeric_limits<double>::quiet_NaN();
  const VeResponse nan = point.evaluate(F, true);
  EXPECT_FALSE(nan.converged);
  EXPECT_NE(nan.failure.find("not finite"), std::string::npos) << nan.failure;
  EXPECT_TRUE(nan.cauchy.allFinite() && nan.piola.allFinite() && nan.tangent.allFinite());
  Eigen::Matrix2d mirror = Eigen::Matrix2d::Identity();
  mirror(0, 0) = -1.0;
  const VeResponse mirrored = point.evaluate(mirror, false);
  EXPECT_FALSE(mirrored.converged);
  EXPECT_NE(mirrored.failure.find("det F <= 0"), std::string::npos) << mirrored.failure;
}

// A diverging Newton iterate of the macro solve can ask a gp for a cell narrower than its
// grains' neighbour search allows (a 1×1 element at 4 %: 0.65 mm across a 5.2 mm cell). That is
// a failed evaluation, which the macro side cuts, not a throw that ends the run; the point is
// unchanged, and its next trial is that of a fresh point. Both solvers refuse it before any work.
TEST(VolumePoint, ACellTooNarrowForTheNeighbourSearchIsAFailedEvaluation) {
  const VolumeElement& ve = testing::prepared_ve();
  const double r_max = *std::max_element(ve.grains.radius.begin(), ve.grains.radius.end());
  const double needed = 2.0 * (2.0 * r_max + list_skin(ve));
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  // Squeezed across its first cell vector to 90 % of the width the search needs, det F > 0.
  F(1, 1) = 0.9 * needed / cell_width_across(ve.reference_cell, 0);
  ASSERT_GT(F.determinant(), 0.0);
  ASSERT_LT(2.0 * unambiguous_range(F * ve.reference_cell), needed);
  for (const VeSolver solver : {VeSolver::dynamic, VeSolver::implicit, VeSolver::automatic}) {
    DynamicsSettings settings = testing::quasi_static();
    settings.solver = solver;
    VolumePoint point(ve, testing::table1(), settings, {});
    VolumePoint fresh = point;
    VeResponse narrow;
    ASSERT_NO_THROW(narrow = point.evaluate(F, true));
    EXPECT_FALSE(narrow.converged);
    EXPECT_NE(narrow.failure.find("beyond the VE's neighbour search"), std::string::npos)
        << narrow.failure;
    EXPECT_NE(narrow.failure.find("narrowest width"), std::string::npos) << narrow.failure;
    EXPECT_EQ(narrow.dem_steps, 0);
    EXPECT_EQ(narrow.implicit_iterations, 0);
    EXPECT_TRUE(narrow.cauchy.allFinite() && narrow.tangent.allFinite());
    const VeResponse a = point.evaluate(axial(5e-4), false);
    const VeResponse b = fresh.evaluate(axial(5e-4), false);
    EXPECT_EQ(a.converged, b.converged);
    EXPECT_EQ(a.failure, b.failure);
    EXPECT_EQ(a.dem_steps, b.dem_steps);
    EXPECT_EQ(a.cauchy, b.cauchy);
  }
}

TEST(VolumePoint, RigidRotationRotatesTheStressAndChangesNothingElse) {
  VolumePoint point = relaxed_point();
  const VeResponse rest = point.evaluate(Eigen::Matrix2d::Identity(), false);
  const Eigen::Matrix2d R = rotation(0.3);
  const VeResponse turned = point.evaluate(R, false);
  ASSERT_TRUE(rest.converged && turned.converged) << turned.failure;
  const Eigen::Matrix2d expected = R * rest.cauchy * R.transpose();
  std::printf("rigid rotation 0.3 rad: |sigma - R sigma0 R^T|/|sigma0| = %.3g (%lld steps)\n",
              (turned.cauchy - expected).norm() / rest.cauchy.norm(),
              static_cast<long long>(turned.dem_steps));
  EXPECT_LT((turned.cauchy - expected).norm(), 1e-6 * rest.cauchy.norm())
      << turned.cauchy << "\nexpected\n"
      << expected;
  EXPECT_EQ(turned.broken_bonds, rest.broken_bonds);
  EXPECT_EQ(turned.coordination, rest.coordination);
  EXPECT_NEAR(turned.void_ratio, rest.void_ratio, 1e-12);
  // P = J σ F⁻ᵀ = R σ_rest for a rotation.
  EXPECT_LT((turned.piola - R * rest.cauchy).norm(), 1e-6 * rest.cauchy.norm());
}

TEST(VolumePoint, FireAndGearRelaxToTheSameStressIncrement) {
  VolumePoint gear_point = relaxed_point();
  DynamicsSettings fire = testing::quasi_static();
  fire.integrator = Integrator::fire;
  VolumePoint fire_point(gear_point.committed(), testing::table1(), fire, {});
  const VeResponse rest = gear_point.evaluate(Eigen::Matrix2d::Identity(), false);
  const VeResponse by_gear = gear_point.evaluate(axial(1e-4), false);
  const VeResponse by_fire = fire_point.evaluate(axial(1e-4), false);
  ASSERT_TRUE(rest.converged && by_gear.converged && by_fire.converged) << by_fire.failure;
  const Eigen::Matrix2d d_gear = by_gear.cauchy - rest.cauchy,
                        d_fire = by_fire.cauchy - rest.cauchy;
  std::printf("gear %lld steps, fire %lld steps, |dsigma| %.4g, difference %.3g\n",
              static_cast<long long>(by_gear.dem_steps), static_cast<long long>(by_fire.dem_steps),
              d_gear.norm(), (d_gear - d_fire).norm() / d_gear.norm());
  EXPECT_LT((d_gear - d_fire).norm(), 1e-3 * d_gear.norm());
  EXPECT_LT(by_fire.dem_steps, by_gear.dem_steps);
}

TEST(VolumePoint, NumericalTangentMatchesFiniteDifferencesOfEvaluate) {
  TangentSettings tangent;
  tangent.kind = TangentKind::numerical;
  tangent.scheme = DifferenceScheme::central;
  tangent.perturbation = 1e-5;
  VolumePoint point = relaxed_point(tangent);
  const VeResponse base = point.evaluate(Eigen::Matrix2d::Identity(), true);
  ASSERT_TRUE(base.converged && base.has_tangent) << base.failure;
  Eigen::Matrix4d fd;
  const double h = 1e-5;
  for (int k = 0; k < 4; ++k) {
    Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
    F(k / 2, k % 2) += h;
    const VeResponse plus = point.evaluate(F, false);
    F(k / 2, k % 2) -= 2 * h;
    const VeResponse minus = point.evaluate(F, false);
    ASSERT_TRUE(plus.converged && minus.converged);
    const Eigen::Matrix2d column = (plus.piola - minus.piola) / (2 * h);
    for (int m = 0; m < 4; ++m) fd(m, k) = column(m / 2, m % 2);
  }
  std::printf("numerical tangent vs finite differences of evaluate: %.3g (relative)\n",
              (base.tangent - fd).norm() / fd.norm());
  EXPECT_LT((base.tangent - fd).norm(), 1e-3 * fd.norm()) << base.tangent << "\n\n" << fd;
  // The contact operator ignores the grains' non-affine relaxation: it is stiffer.
  const Eigen::Matrix4d contact = contact_tangent(*point.trial(), point.contact());
  for (int k : {0, 3}) EXPECT_GT(contact(k, k), base.tangent(k, k));
  for (int k : {0, 3}) EXPECT_GT(base.tangent(k, k), 0.0);
}

}  // namespace
}  // namespace csm::micro
