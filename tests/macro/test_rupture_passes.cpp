// The rupture passes of a load step: re-solves after bonds break at the converged state, never
// a step accepted with bonds still overloaded.
#include "SmallSpecimen.hpp"
#include "macro/BiaxialTest.hpp"
#include "macro/NeoHookeanPoints.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace csm::macro {
namespace {

const IsotropicElasticity kElastic = IsotropicElasticity::from_young_poisson(1e9, 0.3);

/// Material points with bonds: each bond broken leaves 95 % of the stiffness and stress of the
/// material before it. A step's converged trial overloads `bonds_per_step` bonds, which the
/// rupture passes break one per pass; a rollback forgets them, a commit keeps them.
class RupturingPoints : public MaterialPoints {
 public:
  RupturingPoints(MaterialPoints& inner, int bonds_per_step)
      : inner_(inner), bonds_per_step_(bonds_per_step) {}
  [[nodiscard]] std::size_t size() const override { return inner_.size(); }
  void evaluate(const std::vector<Tensor2>& F_trial, bool want_tangent,
                std::vector<PointResponse>& out) override {
    inner_.evaluate(F_trial, want_tangent, out);
    const double intact = std::pow(0.95, committed_broken_ + step_broken_);
    for (PointResponse& r : out) {
      r.cauchy *= intact;
      r.piola *= intact;
      r.tangent *= intact;
    }
    ++evaluations_since_pass_;
  }
  void commit() override {
    inner_.commit();
    committed_broken_ += step_broken_;
    step_broken_ = 0;
  }
  void rollback() override {
    inner_.rollback();
    step_broken_ = 0;
  }
  std::int64_t break_overloaded_bonds() override {
    EXPECT_GT(evaluations_since_pass_, 0) << "a pass without a solve since the last one";
    evaluations_since_pass_ = 0;
    if (step_broken_ == bonds_per_step_) return 0;
    ++step_broken_;
    return 1;
  }
  [[nodiscard]] int committed_broken() const { return committed_broken_; }

 private:
  MaterialPoints& inner_;
  int bonds_per_step_;
  int committed_broken_ = 0, step_broken_ = 0, evaluations_since_pass_ = 0;
};

struct Rows : BiaxialObserver {
  std::vector<CurveRow> rows;
  std::vector<std::string> failures;
  std::vector<std::size_t> failed_iterates;  ///< of each failed attempt, its iterates 0..k
  void on_step(const StepSnapshot& s) override { rows.push_back(s.row); }
  void on_failed_attempt(const FailedAttempt& a) override {
    failures.push_back(a.reason);
    failed_iterates.push_back(a.iterates.size());
  }
  void on_stop(const RunStatus&) override {}
};

/// Unconfined, to 0.3 % in steps of 1e-3.
BiaxialSettings unconfined_specimen() {
  BiaxialSettings s = testing::small_specimen();
  s.confining_pressure = 0.0;
  s.final_axial_strain = 0.003;
  return s;
}

LoadStepping stepping(int max_rupture_passes) {
  LoadStepping s;
  s.initial_increment = 1e-3;
  s.max_increment = 1e-3;
  s.min_increment = 2.5e-4;
  s.residual_rtol = 1e-10;
  s.residual_atol = 1e-6;
  s.max_rupture_passes = max_rupture_passes;
  return s;
}

/// A run of the unconfined specimen whose steps overload `bonds_per_step` bonds each.
struct RupturingRun {
  RupturingRun(int max_rupture_passes, int bonds_per_step)
      : test(unconfined_specimen(), stepping(max_rupture_passes)),
        inner(static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic),
        points(inner, bonds_per_step),
        status(test.run(points, observed)) {}
  BiaxialTest test;
  NeoHookeanPoints inner;
  RupturingPoints points;
  Rows observed;
  RunStatus status;
};

TEST(RupturePasses, EachStepIsSolvedAgainUntilNoBondIsOverloaded) {
  RupturingRun run(5, 2);
  const RunStatus& status = run.status;
  const Rows& observed = run.observed;
  const RupturingPoints& points = run.points;
  ASSERT_EQ(status.outcome, RunOutcome::completed) << status.message;
  ASSERT_EQ(observed.rows.size(), 3u);
  EXPECT_TRUE(observed.failures.empty());
  for (const CurveRow& row : observed.rows) {
    EXPECT_EQ(row.rupture_passes, 2);
    // A uniform loss of stiffness leaves the displacement-controlled, unconfined specimen in
    // equilibrium: the solves after the passes take no iteration, but they do evaluate the
    // points again (the stresses below are those after the ruptures).
    EXPECT_GE(row.newton_iterations, 1);
    EXPECT_EQ(row.equilibrium, 1);
  }
  EXPECT_EQ(points.committed_broken(), 6);
  // Unconfined plane strain, uniform: the axial stress is E/(1 − ν²)·ε of the material left
  // after the ruptures, 0.95^(2k) of it at step k (finite strain, so to 1 %).
  for (int k = 1; k <= 3; ++k) {
    const double expected = 1e9 / (1.0 - 0.09) * 1e-3 * k * std::pow(0.95, 2 * k);
    EXPECT_NEAR(observed.rows[k - 1].sigma1, expected, 1e-2 * expected) << "step " << k;
  }
}

TEST(RupturePasses, AStepWithBondsStillOverloadedIsNeverAccepted) {
  RupturingRun run(1, 2);
  const RunStatus& status = run.status;
  const Rows& observed = run.observed;
  const RupturingPoints& points = run.points;
  EXPECT_EQ(status.outcome, RunOutcome::step_too_small);
  EXPECT_TRUE(observed.rows.empty());
  ASSERT_EQ(observed.failures.size(), 3u);  // 1e-3, 5e-4, 2.5e-4, then below the minimum
  for (const std::string& reason : observed.failures)
    EXPECT_NE(reason.find("RUPTURE_PASSES_EXHAUSTED"), std::string::npos) << reason;
  EXPECT_EQ(points.committed_broken(), 0);
}

// A step is easy on the iterations of each of its solves: two rupture passes of one or two
// iterations each do not stop the increment from growing (1, 2, then 4e-3 to land on 7e-3).
TEST(RupturePasses, EasySolvesLetTheIncrementGrow) {
  BiaxialSettings specimen = unconfined_specimen();
  specimen.final_axial_strain = 0.007;
  LoadStepping growing = stepping(5);
  growing.max_increment = 4e-3;
  growing.growth_factor = 2.0;
  BiaxialTest test(specimen, growing);
  NeoHookeanPoints inner(static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic);
  RupturingPoints points(inner, 2);
  Rows observed;
  const RunStatus status = test.run(points, observed);
  ASSERT_EQ(status.outcome, RunOutcome::completed) << status.message;
  ASSERT_EQ(observed.rows.size(), 3u);
  const double expected[] = {1e-3, 3e-3, 7e-3};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(observed.rows[k].axial_strain, expected[k], 1e-15) << "step " << k + 1;
    EXPECT_EQ(observed.rows[k].rupture_passes, 2);
    EXPECT_LE(observed.rows[k].newton_iterations, 3 * growing.easy_iterations);
  }
}

// Trials from the step's last trial make an accepted state depend on the iterates that led to it:
// such rows are never marked in equilibrium, however small their residual.
TEST(RupturePasses, RowsOfPathDependentTrialsAreNotInEquilibrium) {
  LoadStepping path_dependent = stepping(0);
  path_dependent.path_dependent_trials = true;
  BiaxialTest test(unconfined_specimen(), path_dependent);
  NeoHookeanPoints points(static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic);
  Rows observed;
  const RunStatus status = test.run(points, observed);
  ASSERT_EQ(status.outcome, RunOutcome::completed) << status.message;
  ASSERT_EQ(observed.rows.size(), 3u);
  for (const CurveRow& row : observed.rows) {
    EXPECT_LT(row.residual_ratio, 1e-10);
    EXPECT_EQ(row.equilibrium, 0);
  }
}

/// One bond per gp that breaks at the shortening `strength` (ζ = (1 − F_yy)/strength, reported
/// as the trials' largest rupture index while it is intact), leaving 95 % of the stiffness.
class StrainBondPoints : public MaterialPoints {
 public:
  StrainBondPoints(MaterialPoints& inner, double strength) : inner_(inner), strength_(strength) {}
  [[nodiscard]] std::size_t size() const override { return inner_.size(); }
  void evaluate(const std::vector<Tensor2>& F_trial, bool want_tangent,
                std::vector<PointResponse>& out) override {
    inner_.evaluate(F_trial, want_tangent, out);
    zeta_.assign(out.size(), 0.0);
    for (std::size_t gp = 0; gp < out.size(); ++gp) {
      if (broken_ || step_broken_) {
        out[gp].cauchy *= 0.95;
        out[gp].piola *= 0.95;
        out[gp].tangent *= 0.95;
      } else {
        zeta_[gp] = (1.0 - F_trial[gp](1, 1)) / strength_;
      }
      out[gp].stats.largest_rupture_index = zeta_[gp];
    }
  }
  void commit() override {
    inner_.commit();
    broken_ = broken_ || step_broken_;
    if (step_broken_ && first_rupture_ == 0.0) first_rupture_ = rupture_strain_;
  }
  void rollback() override {
    inner_.rollback();
    step_broken_ = false;
  }
  std::int64_t break_overloaded_bonds() override {
    if (broken_ || step_broken_ || zeta_.empty() || zeta_.front() <= 1.0) return 0;
    step_broken_ = true;
    rupture_strain_ = zeta_.front() * strength_;
    return static_cast<std::int64_t>(zeta_.size());
  }
  /// The shortening at which the bonds broke, in the step that committed their rupture.
  [[nodiscard]] double first_rupture() const { return first_rupture_; }

 private:
  MaterialPoints& inner_;
  double strength_;
  std::vector<double> zeta_;
  bool broken_ = false, step_broken_ = false;
  double rupture_strain_ = 0.0, first_rupture_ = 0.0;
};

/// The overshoot cut's run of `StrainBondPoints` of strength 1.3e-3 in steps of 1e-3.
struct OvershootRun {
  OvershootRun(double overshoot, bool at_iterates)
      : test(unconfined_specimen(), cut(overshoot, at_iterates)),
        inner(static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic),
        points(inner, kStrength),
        status(test.run(points, observed)) {}
  static LoadStepping cut(double overshoot, bool at_iterates) {
    LoadStepping s = stepping(5);
    s.min_increment = 1e-6;
    s.rupture_overshoot = overshoot;
    s.overshoot_at_iterates = at_iterates;
    return s;
  }
  [[nodiscard]] long overshoots() const {
    return std::count_if(
        observed.failures.begin(), observed.failures.end(),
        [](const std::string& r) { return r.find("RUPTURE_OVERSHOOT") != std::string::npos; });
  }
  static constexpr double kStrength = 1.3e-3;
  BiaxialTest test;
  NeoHookeanPoints inner;
  StrainBondPoints points;
  Rows observed;
  RunStatus status;
};

/// Steps of 1e-3 over bonds of strength 1.3e-3: without the overshoot cut the bonds break at the
/// end of the second step (ζ = 1.54); with rupture_overshoot 0.1 the steps that would load them
/// past ζ = 1.1 are cut, and they break between 1.3e-3 and 1.43e-3.
TEST(RupturePasses, TheOvershootCutBreaksBondsNearTheirStrength) {
  for (const double overshoot : {0.0, 0.1}) {
    const OvershootRun run(overshoot, false);
    ASSERT_EQ(run.status.outcome, RunOutcome::completed) << run.status.message;
    if (overshoot == 0.0) {
      EXPECT_EQ(run.overshoots(), 0);
      EXPECT_NEAR(run.points.first_rupture(), 2e-3, 1e-12);
    } else {
      EXPECT_GE(run.overshoots(), 2);
      EXPECT_GT(run.points.first_rupture(), OvershootRun::kStrength);
      EXPECT_LE(run.points.first_rupture(), 1.1 * OvershootRun::kStrength);
    }
  }
}

/// Tested at the iterates, the same cut ends each overloading attempt at its predictor (the
/// uniform axial field of the step already loads the bonds as its solution does), one iterate
/// instead of a whole solve, and the bonds break at the same shortening as with the test at
/// the solutions: the cuts are the same, only cheaper.
TEST(RupturePasses, TheOvershootTestAtTheIteratesEndsAnAttemptAtItsPredictor) {
  const OvershootRun at_solutions(0.1, false), at_iterates(0.1, true);
  ASSERT_EQ(at_iterates.status.outcome, RunOutcome::completed) << at_iterates.status.message;
  EXPECT_EQ(at_iterates.overshoots(), at_solutions.overshoots());
  EXPECT_GE(at_iterates.overshoots(), 2);
  for (std::size_t k = 0; k < at_iterates.observed.failures.size(); ++k) {
    EXPECT_EQ(at_iterates.observed.failed_iterates[k], 1u) << at_iterates.observed.failures[k];
    EXPECT_GT(at_solutions.observed.failed_iterates[k], 1u);
  }
  EXPECT_DOUBLE_EQ(at_iterates.points.first_rupture(), at_solutions.points.first_rupture());
  ASSERT_EQ(at_iterates.observed.rows.size(), at_solutions.observed.rows.size());
  for (std::size_t r = 0; r < at_iterates.observed.rows.size(); ++r)
    EXPECT_DOUBLE_EQ(at_iterates.observed.rows[r].q, at_solutions.observed.rows[r].q) << r;
}

}  // namespace
}  // namespace csm::macro
