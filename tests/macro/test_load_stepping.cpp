// Adaptive load stepping: cutback on a failed point, stop below the minimum step, restart.
#include "SmallSpecimen.hpp"
#include "macro/BiaxialTest.hpp"
#include "macro/FailingPointWrapper.hpp"
#include "macro/NeoHookeanPoints.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace csm::macro {
namespace {

const IsotropicElasticity kElastic = IsotropicElasticity::from_young_poisson(1e9, 0.3);

struct Attempts : BiaxialObserver {
  std::vector<double> increments;  ///< every attempt, failed ones negative
  std::vector<CurveRow> rows;
  std::vector<MacroState> states;
  Eigen::VectorXd u;
  bool stopped = false;
  double last_level = 0.0;
  void on_step(const StepSnapshot& s) override {
    increments.push_back(std::abs(s.row.axial_strain) - last_level);
    last_level = std::abs(s.row.axial_strain);
    rows.push_back(s.row);
    states.push_back(s.state);
    u = s.displacements;
  }
  void on_failed_attempt(const FailedAttempt& a) override { increments.push_back(-a.increment); }
  void on_stop(const RunStatus&) override { stopped = true; }
};

using testing::small_specimen;

/// Steps of 0.004 cut by half on failure and doubled after every step (growth 2, every step easy).
LoadStepping cutback_stepping() {
  LoadStepping stepping;
  stepping.initial_increment = 0.004;
  stepping.max_increment = 0.004;
  stepping.growth_factor = 2.0;
  stepping.cut_factor = 0.5;
  stepping.easy_iterations = 100;
  return stepping;
}

// gp 0 fails whenever its F moves by more than 0.003 in one step: with nu = 0.3 a step of 0.004
// moves it by ~0.0046 (fails), a step of 0.002 by ~0.0023 (passes).
TEST(LoadStepping, CutbackOnAFailedPointThenGrowth) {
  BiaxialTest test(small_specimen(), cutback_stepping());
  NeoHookeanPoints inner(static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic,
                         -7e6 * Tensor2::Identity());
  FailingPointWrapper points(inner, 0, 0.003);
  Attempts attempts;
  const RunStatus status = test.run(points, attempts);
  ASSERT_EQ(status.outcome, RunOutcome::completed) << status.message;
  const std::vector<double> expected = {-0.004, 0.002, -0.004, 0.002, -0.004, 0.002, 0.002};
  ASSERT_EQ(attempts.increments.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_NEAR(attempts.increments[k], expected[k], 1e-15) << k;
  EXPECT_EQ(status.state.axial_strain, 0.008);  // the trimmed last step lands exactly
  EXPECT_EQ(status.state.step, 4);
  EXPECT_TRUE(attempts.stopped);
}

/// Passes every call to the wrapped points (which it does not own); the test wrappers below
/// override what they observe.
class ForwardingPoints : public MaterialPoints {
 public:
  explicit ForwardingPoints(MaterialPoints& inner) : inner_(inner) {}
  [[nodiscard]] std::size_t size() const override { return inner_.size(); }
  void evaluate(const std::vector<Tensor2>& F_trial, bool want_tangent,
                std::vector<PointResponse>& out) override {
    inner_.evaluate(F_trial, want_tangent, out);
  }
  void commit() override { inner_.commit(); }
  void rollback() override { inner_.rollback(); }
  std::int64_t allow_avalanche_starts() override { return inner_.allow_avalanche_starts(); }

 private:
  MaterialPoints& inner_;
};

/// Reports gp·1 DEM steps for gp g on every evaluation (gp 0: none) and counts the evaluations
/// of each load step, failed attempts included.
class CostlyPoints : public ForwardingPoints {
 public:
  using ForwardingPoints::ForwardingPoints;
  void evaluate(const std::vector<Tensor2>& F_trial, bool want_tangent,
                std::vector<PointResponse>& out) override {
    ForwardingPoints::evaluate(F_trial, want_tangent, out);
    for (std::size_t gp = 0; gp < out.size(); ++gp)
      out[gp].stats.dem_steps = static_cast<std::int64_t>(gp);
    ++calls_;
  }
  void commit() override {
    ForwardingPoints::commit();
    calls_per_step.push_back(calls_);
    calls_ = 0;
  }
  std::vector<std::int64_t> calls_per_step;

 private:
  std::int64_t calls_ = 0;
};

// The same cutback sequence as above: each row carries the DEM work of its step's attempts.
TEST(LoadStepping, EachRowCountsTheDemWorkOfItsStepFailedAttemptsIncluded) {
  BiaxialTest test(small_specimen(), cutback_stepping());
  NeoHookeanPoints elastic(static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic,
                           -7e6 * Tensor2::Identity());
  FailingPointWrapper failing(elastic, 0, 0.003);
  CostlyPoints points(failing);
  Attempts attempts;
  ASSERT_EQ(test.run(points, attempts).outcome, RunOutcome::completed);
  const auto gps = static_cast<std::int64_t>(points.size());
  ASSERT_EQ(points.calls_per_step.size(), attempts.rows.size());
  for (std::size_t k = 0; k < attempts.rows.size(); ++k) {
    const std::int64_t calls = points.calls_per_step[k];
    EXPECT_GT(calls, attempts.rows[k].newton_iterations) << k;
    EXPECT_EQ(attempts.rows[k].dem_evaluations, calls * (gps - 1)) << k;
    EXPECT_EQ(attempts.rows[k].dem_steps, calls * gps * (gps - 1) / 2) << k;
  }
}

/// Logs the calls the load stepping makes that end or change a step: 'c' commit, 'r' rollback,
/// 'a' allow_avalanche_starts. With `avalanching`, the first allow_avalanche_starts of a step
/// reports that it changed the points' answers.
class StepEventLog : public ForwardingPoints {
 public:
  using ForwardingPoints::ForwardingPoints;
  void commit() override {
    ForwardingPoints::commit();
    events += 'c';
    allowed_ = false;
  }
  void rollback() override {
    ForwardingPoints::rollback();
    events += 'r';
  }
  std::int64_t allow_avalanche_starts() override {
    ForwardingPoints::allow_avalanche_starts();
    events += 'a';
    const bool newly = avalanching && !allowed_;
    allowed_ = true;
    return newly ? 1 : 0;
  }
  bool avalanching = false;
  std::string events;

 private:
  bool allowed_ = false;
};

// The cutback sequence of CutbackOnAFailedPointThenGrowth: every step's first attempt is made
// under the committed-state contract, and only a failed attempt lets the points take
// avalanches as step starts, until the step commits.
TEST(LoadStepping, AvalanchesAreAllowedOnlyAfterAFailedAttempt) {
  BiaxialTest test(small_specimen(), cutback_stepping());
  NeoHookeanPoints elastic(static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic,
                           -7e6 * Tensor2::Identity());
  StepEventLog log(elastic);
  FailingPointWrapper points(log, 0, 0.003);
  Attempts attempts;
  ASSERT_EQ(test.run(points, attempts).outcome, RunOutcome::completed);
  EXPECT_EQ(log.events, "arcarcarcc");
}

// Points whose avalanches a failed attempt newly allows get the same increment once more
// before it is cut: 0.004 fails twice (from the committed states, then with avalanches), 0.002
// passes, in each of the three cut steps.
TEST(LoadStepping, AFailedStepIsTriedAgainWithAvalanchesBeforeItIsCut) {
  BiaxialTest test(small_specimen(), cutback_stepping());
  NeoHookeanPoints elastic(static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic,
                           -7e6 * Tensor2::Identity());
  StepEventLog log(elastic);
  log.avalanching = true;
  FailingPointWrapper points(log, 0, 0.003);
  Attempts attempts;
  ASSERT_EQ(test.run(points, attempts).outcome, RunOutcome::completed);
  EXPECT_EQ(log.events, "ararcararcararcc");
  const std::vector<double> expected = {-0.004, -0.004, 0.002,  -0.004, -0.004,
                                        0.002,  -0.004, -0.004, 0.002,  0.002};
  ASSERT_EQ(attempts.increments.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_NEAR(attempts.increments[k], expected[k], 1e-15) << k;
}

TEST(LoadStepping, StopsBelowTheMinimumIncrementWithARestartableState) {
  LoadStepping stepping;
  stepping.initial_increment = 0.004;
  stepping.max_increment = 0.004;
  stepping.min_increment = 1e-3;
  BiaxialTest test(small_specimen(), stepping);
  NeoHookeanPoints inner(static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic,
                         -7e6 * Tensor2::Identity());
  FailingPointWrapper points(inner, 3, 1e-5);
  Attempts attempts;
  const RunStatus status = test.run(points, attempts);
  EXPECT_EQ(status.outcome, RunOutcome::step_too_small);
  EXPECT_NE(status.message.find("min_increment"), std::string::npos) << status.message;
  EXPECT_NE(status.message.find("gp 3"), std::string::npos) << status.message;
  const std::vector<double> expected = {-0.004, -0.002, -0.001};
  ASSERT_EQ(attempts.increments.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_NEAR(attempts.increments[k], expected[k], 1e-15);
  EXPECT_EQ(status.state.step, 0);
  EXPECT_EQ(status.state.increment, 0.0005);
  // The stopped state is a valid start: with a healthy material it completes, its increment
  // clamped back to min_increment and then grown (1e-3, 1.5e-3, ... up to 0.008).
  Attempts again;
  EXPECT_EQ(test.run(inner, again, status.state).outcome, RunOutcome::completed);
  ASSERT_GE(again.increments.size(), 2u);
  EXPECT_NEAR(again.increments[0], 1e-3, 1e-15);
  EXPECT_NEAR(again.increments[1], 1.5e-3, 1e-15);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Rough platens (an inhomogeneous field); a run restarted from the state exported after step 2
// reproduces every later row (wall time aside) and the displacements bit for bit.
TEST(LoadStepping, RestartFromMacroStateIsBitForBit) {
  BiaxialSettings settings = small_specimen();
  settings.nx = 2;
  settings.ny = 3;
  settings.platen = PlatenFriction::rough;
  LoadStepping stepping;
  stepping.initial_increment = 0.001;
  stepping.growth_factor = 1.3;
  stepping.residual_rtol = 1e-10;
  auto make_points = [](const BiaxialTest& t) {
    return NeoHookeanPoints(static_cast<std::size_t>(t.mesh().gauss_point_count()), kElastic,
                            -7e6 * Tensor2::Identity());
  };
  BiaxialTest full(settings, stepping);
  NeoHookeanPoints full_points = make_points(full);
  Attempts whole;
  ASSERT_EQ(full.run(full_points, whole).outcome, RunOutcome::completed);
  ASSERT_GE(whole.rows.size(), 5u);

  BiaxialTest restarted(settings, stepping);
  NeoHookeanPoints restarted_points = make_points(restarted);
  Attempts rest;
  ASSERT_EQ(restarted.run(restarted_points, rest, whole.states[1]).outcome, RunOutcome::completed);
  ASSERT_EQ(rest.rows.size(), whole.rows.size() - 2);
  for (std::size_t k = 0; k < rest.rows.size(); ++k) {
    const CurveRow& a = whole.rows[k + 2];
    const CurveRow& b = rest.rows[k];
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.newton_iterations, b.newton_iterations);
    for (auto member : {&CurveRow::axial_strain, &CurveRow::q, &CurveRow::p, &CurveRow::sigma1,
                        &CurveRow::sigma3, &CurveRow::volumetric_strain}) {
      EXPECT_TRUE(same_bits(a.*member, b.*member)) << "step " << a.step;
    }
  }
  ASSERT_EQ(rest.u.size(), whole.u.size());
  for (Eigen::Index i = 0; i < whole.u.size(); ++i)
    EXPECT_TRUE(same_bits(rest.u(i), whole.u(i))) << i;
  EXPECT_EQ(rest.states.back().curve.size(), whole.rows.size());
}

TEST(BiaxialTest, RejectsMismatchedPointsAndStates) {
  BiaxialTest test(small_specimen(), LoadStepping{});
  NeoHookeanPoints wrong(3, kElastic);
  Attempts attempts;
  EXPECT_THROW(test.run(wrong, attempts), std::invalid_argument);
  NeoHookeanPoints right(static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic);
  MacroState bad = test.initial_state();
  bad.displacements.pop_back();
  EXPECT_THROW(test.run(right, attempts, bad), std::invalid_argument);
}

}  // namespace
}  // namespace csm::macro

namespace csm::macro {
namespace {

struct FirstResiduals : BiaxialObserver {
  std::vector<double> first;  ///< |R| of each converged step's first iterate
  int iterations = 0;
  Eigen::VectorXd u;
  void on_step(const StepSnapshot& s) override {
    first.push_back(s.newton.residual_norms.front());
    iterations += s.newton.iterations;
    u = s.displacements;
  }
};

FirstResiduals run_with(StepPredictor predictor) {
  BiaxialSettings settings = small_specimen();
  settings.nx = 2;
  settings.ny = 4;
  settings.platen = PlatenFriction::rough;  // barrelling: the field is not a uniform strain
  settings.final_axial_strain = 0.04;
  LoadStepping stepping;
  stepping.initial_increment = stepping.max_increment = 0.01;
  stepping.residual_rtol = 1e-12;
  stepping.residual_atol = 1e-6;
  stepping.correction_rtol = 0.0;
  stepping.line_search = LineSearch::basic;
  stepping.predictor = predictor;
  BiaxialTest test(settings, stepping);
  NeoHookeanPoints points(static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic,
                          -7e6 * Tensor2::Identity());
  FirstResiduals recorder;
  EXPECT_EQ(test.run(points, recorder).outcome, RunOutcome::completed);
  return recorder;
}

// Equal steps on a barrelling specimen: from the second step on, the last increment is a far
// better first iterate than a uniform axial strain (the first residual is at least 10 times
// smaller), Newton needs fewer iterations, and both land on the same solution.
TEST(LoadStepping, SecantPredictorStartsCloserAndEndsOnTheSameSolution) {
  const FirstResiduals axial = run_with(StepPredictor::axial);
  const FirstResiduals secant = run_with(StepPredictor::secant);
  ASSERT_EQ(axial.first.size(), 4u);
  ASSERT_EQ(secant.first.size(), 4u);
  EXPECT_EQ(secant.first[0], axial.first[0]);  // the first step has no last increment
  for (std::size_t k = 1; k < 4; ++k) EXPECT_LT(secant.first[k], 0.1 * axial.first[k]) << k;
  EXPECT_LT(secant.iterations, axial.iterations);
  EXPECT_LT((secant.u - axial.u).norm(), 1e-9 * axial.u.norm());
}

}  // namespace
}  // namespace csm::macro
