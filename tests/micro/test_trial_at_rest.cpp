// Where a Gauss point's trial starts: from its committed configuration at rest (the velocities
// and Gear derivatives a dynamic relaxation ended with never change the answer), or, once the
// macro side allowed it after a failed attempt and a trial of the step avalanched
// (dem.avalanche_windows), from that trial.
#include "MicroTestSupport.hpp"
#include "micro/VolumePoint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace csm::micro {
namespace {

using testing::axial;

/// The prepared VE with every grain moving: velocities and higher derivatives of a size a
/// relaxation leaves behind (reduced units, per second and its powers), varying grain by grain.
VolumeElement moving(VolumeElement ve) {
  auto& g = ve.grains;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double phase = static_cast<double>(k);
    g.vx[k] = 1e-2 * std::sin(phase);
    g.vy[k] = 1e-2 * std::cos(1.3 * phase);
    g.ax[k] = 1e2 * std::sin(2.1 * phase);
    g.ay[k] = -1e2 * std::cos(0.7 * phase);
    g.bx[k] = 1e6 * std::sin(0.3 * phase);
    g.by[k] = 1e6 * std::cos(1.9 * phase);
    g.omega[k] = 1e1 * std::sin(1.1 * phase);
    g.alpha[k] = 1e5 * std::cos(0.5 * phase);
    g.beta[k] = 1e9 * std::sin(2.7 * phase);
  }
  return ve;
}

bool same_bits(const Eigen::Matrix2d& a, const Eigen::Matrix2d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 4) == 0;
}

TEST(TrialAtRest, TheAnswerDoesNotDependOnTheCommittedVelocities) {
  const VolumeElement still = testing::prepared_ve();
  VolumePoint at_rest(still, testing::table1(), testing::quasi_static(), {});
  VolumePoint in_motion(moving(still), testing::table1(), testing::quasi_static(), {});
  for (const double strain : {0.0, 2e-4, 1e-3}) {
    const VeResponse a = at_rest.evaluate(axial(strain), true);
    const VeResponse b = in_motion.evaluate(axial(strain), true);
    ASSERT_TRUE(a.converged) << a.failure;
    ASSERT_TRUE(b.converged) << b.failure;
    EXPECT_TRUE(same_bits(a.piola, b.piola)) << "strain " << strain;
    EXPECT_EQ(a.dem_steps, b.dem_steps) << "strain " << strain;
    EXPECT_EQ(a.tangent, b.tangent) << "strain " << strain;
    at_rest.rollback();
    in_motion.rollback();
  }
  // The committed state itself is left as it was given: only the trial starts at rest.
  EXPECT_EQ(in_motion.committed().grains.vx, moving(still).grains.vx);
}

TEST(TrialAtRest, ATrialOfTheLastTrialStartAlsoStartsAtRest) {
  DynamicsSettings last = testing::quasi_static();
  last.trial_start = TrialStart::last_trial;
  VolumePoint point(testing::prepared_ve(), testing::table1(), last, {});
  ASSERT_TRUE(point.evaluate(axial(5e-4), false).converged);
  const VolumeElement first = *point.trial();
  const VeResponse next = point.evaluate(axial(1e-3), false);
  ASSERT_TRUE(next.converged) << next.failure;

  // The same second run by hand, from the first trial brought to rest.
  VolumeElement by_hand = first;
  by_hand.grains.stop();
  VolumePoint reference(by_hand, testing::table1(), testing::quasi_static(), {});
  const VeResponse expected = reference.evaluate(axial(1e-3), false);
  ASSERT_TRUE(expected.converged) << expected.failure;
  EXPECT_TRUE(same_bits(next.piola, expected.piola));
}

/// A point whose every relaxation that holds longer than one window counts as an avalanche.
VolumePoint eager_point() {
  DynamicsSettings eager = testing::quasi_static();
  eager.avalanche_windows = 1;
  return VolumePoint(testing::prepared_ve(), testing::table1(), eager, {});
}

TEST(TrialAtRest, WithoutAFailedAttemptEveryTrialStartsFromTheCommittedState) {
  VolumePoint point = eager_point();
  VolumePoint plain(testing::prepared_ve(), testing::table1(), testing::quasi_static(), {});
  for (const double strain : {1e-3, 1.2e-3}) {
    const VeResponse a = point.evaluate(axial(strain), false);
    ASSERT_TRUE(a.converged) << a.failure;
    ASSERT_GT(a.hold_steps, testing::quasi_static().hold_window);  // long enough to count
    EXPECT_FALSE(a.avalanche);
    EXPECT_FALSE(point.has_step_start());
    EXPECT_TRUE(same_bits(a.piola, plain.evaluate(axial(strain), false).piola));
  }
}

TEST(TrialAtRest, AnAvalancheIsTheStartOfTheStepsLaterTrialsUntilCommitOrRollback) {
  VolumePoint point = eager_point();
  point.allow_avalanche_starts();
  const VeResponse first = point.evaluate(axial(1e-3), false);
  ASSERT_TRUE(first.converged) << first.failure;
  ASSERT_GT(first.hold_steps, testing::quasi_static().hold_window);
  ASSERT_TRUE(point.has_step_start());
  EXPECT_TRUE(first.avalanche);
  const VolumeElement after = *point.trial();
  const VeResponse again = point.evaluate(axial(1e-3), false);  // the same trial, from memory
  EXPECT_EQ(again.dem_steps, 0);
  EXPECT_FALSE(again.avalanche) << "an avalanche is counted once, by the run that met it";
  const VeResponse next = point.evaluate(axial(1.2e-3), false);
  ASSERT_TRUE(next.converged) << next.failure;

  // The same trial by hand: from the first trial, at rest, as a committed state.
  VolumePoint by_hand(after, testing::table1(), testing::quasi_static(), {});
  const VeResponse expected = by_hand.evaluate(axial(1.2e-3), false);
  EXPECT_TRUE(same_bits(next.piola, expected.piola));

  // A rollback forgets the start, not the permission: the cut attempt's first trial starts
  // from the committed state and, avalanching, becomes the start again.
  point.rollback();
  EXPECT_FALSE(point.has_step_start());
  VolumePoint fresh(testing::prepared_ve(), testing::table1(), testing::quasi_static(), {});
  const VeResponse cut = point.evaluate(axial(1.2e-3), false);
  EXPECT_TRUE(same_bits(cut.piola, fresh.evaluate(axial(1.2e-3), false).piola));
  EXPECT_TRUE(cut.avalanche);
  EXPECT_TRUE(point.has_step_start());

  // A commit ends both: the next step starts under the committed-state contract.
  point.commit();
  EXPECT_FALSE(point.has_step_start());
  EXPECT_FALSE(point.evaluate(axial(1.4e-3), false).avalanche);
  EXPECT_FALSE(point.has_step_start());
}

// Allowing avalanches changes a failed attempt's answers only where one of its trials held
// past the windows; elsewhere the attempt would be repeated bit for bit, so the macro side
// cuts the increment instead of trying it again. Asked after the rollback, the attempt's
// trials are forgotten and nothing changes; the permission is given all the same.
TEST(TrialAtRest, AllowingAvalanchesCountsOnlyThePointsWhoseTrialsHeldPastTheWindows) {
  VolumePoint held = eager_point();
  EXPECT_EQ(held.allow_avalanche_starts(), 0) << "no trial yet";
  held.rollback();
  const VeResponse a = held.evaluate(axial(1e-3), false);
  ASSERT_TRUE(a.converged) << a.failure;
  ASSERT_GT(a.hold_steps, testing::quasi_static().hold_window);
  EXPECT_TRUE(a.avalanche) << "allowed, even though it changed nothing then";
  held.commit();

  VolumePoint fresh = eager_point();
  const VeResponse first = fresh.evaluate(axial(1e-3), false);
  ASSERT_TRUE(first.converged) << first.failure;
  EXPECT_FALSE(first.avalanche);
  EXPECT_EQ(fresh.allow_avalanche_starts(), 1);
  EXPECT_EQ(fresh.allow_avalanche_starts(), 0) << "allowed already";

  VolumePoint forgot = eager_point();
  ASSERT_TRUE(forgot.evaluate(axial(1e-3), false).converged);
  forgot.rollback();
  EXPECT_EQ(forgot.allow_avalanche_starts(), 0);

  DynamicsSettings patient = testing::quasi_static();
  patient.avalanche_windows = 1000000;
  VolumePoint settled(testing::prepared_ve(), testing::table1(), patient, {});
  const VeResponse once = settled.evaluate(axial(1e-3), false);
  ASSERT_TRUE(once.converged) << once.failure;
  EXPECT_EQ(settled.allow_avalanche_starts(), 0);
  settled.rollback();
  const VeResponse twice = settled.evaluate(axial(1e-3), false);
  EXPECT_TRUE(same_bits(once.piola, twice.piola)) << "the repeated attempt's answer";
  EXPECT_EQ(once.dem_steps, twice.dem_steps);
}

// A rupture pass breaks the bonds where they were overloaded: the next trial (at the converged
// F, where the macro side's next solve starts) relaxes the converged trial with them broken,
// and the step's later trials start from that relaxed state, at rest.
TEST(TrialAtRest, ARupturePassRelaxesTheConvergedTrialAndTheStepGoesOnFromIt) {
  DynamicsSettings held = testing::quasi_static();
  held.hold_ruptures = true;
  VolumePoint point(testing::prepared_ve(), testing::table1(), held, {});
  const double strain = 2e-2;
  const VeResponse loaded = point.evaluate(axial(strain), false);
  ASSERT_TRUE(loaded.converged) << loaded.failure;
  ASSERT_EQ(loaded.broken_bonds, 0);
  const std::int64_t broken = point.break_overloaded_bonds();
  ASSERT_GT(broken, 0);
  EXPECT_FALSE(point.has_step_start());

  const VeResponse relaxed = point.evaluate(axial(strain), false);
  ASSERT_TRUE(relaxed.converged) << relaxed.failure;
  EXPECT_EQ(relaxed.broken_bonds, broken);
  EXPECT_TRUE(point.has_step_start());
  EXPECT_FALSE(relaxed.avalanche) << "a rupture pass is no avalanche";

  VolumePoint by_hand(*point.trial(), testing::table1(), held, {});
  const VeResponse next = point.evaluate(axial(1.1 * strain), false);
  ASSERT_TRUE(next.converged) << next.failure;
  EXPECT_TRUE(same_bits(next.piola, by_hand.evaluate(axial(1.1 * strain), false).piola));

  point.rollback();
  EXPECT_FALSE(point.has_step_start());
  EXPECT_EQ(point.evaluate(axial(strain), false).broken_bonds, 0);
}

TEST(TrialAtRest, AHoldShorterThanTheAvalancheWindowsChangesNothing) {
  DynamicsSettings patient = testing::quasi_static();
  patient.avalanche_windows = 1000000;
  VolumePoint point(testing::prepared_ve(), testing::table1(), patient, {});
  point.allow_avalanche_starts();
  VolumePoint plain(testing::prepared_ve(), testing::table1(), testing::quasi_static(), {});
  for (const double strain : {1e-3, 1.2e-3}) {
    const VeResponse a = point.evaluate(axial(strain), false);
    ASSERT_TRUE(a.converged) << a.failure;
    EXPECT_FALSE(point.has_step_start());
    EXPECT_TRUE(same_bits(a.piola, plain.evaluate(axial(strain), false).piola));
    EXPECT_GT(a.hold_steps, 0);  // the hold is the part of the run after the ramp
    EXPECT_LT(a.hold_steps, a.dem_steps);
  }
}

}  // namespace
}  // namespace csm::micro
