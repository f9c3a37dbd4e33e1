// The stagnation test of a Newton solve (NewtonSettings::stagnation_window): it ends a solve
// that its recent residuals say the cap would end, and never one that converges within the cap.
#include "SmallSpecimen.hpp"
#include "macro/BiaxialTest.hpp"
#include "macro/LinearElasticPoints.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace csm::macro {
namespace {

/// Linear elastic points that report their tangent times `scale`: full Newton steps are then
/// 1/scale of the exact correction, and each iteration multiplies the residual by about
/// 1 − 1/scale (scale 0.5: a 2-cycle, scale 5: a slow linear rate of 0.8).
class ScaledTangentPoints : public LinearElasticPoints {
 public:
  ScaledTangentPoints(std::size_t count, double scale)
      : LinearElasticPoints(count, IsotropicElasticity::from_young_poisson(1e9, 0.3),
                            -7e6 * Tensor2::Identity()),
        scale_(scale) {}
  void evaluate(const std::vector<Tensor2>& F_trial, bool want_tangent,
                std::vector<PointResponse>& out) override {
    LinearElasticPoints::evaluate(F_trial, want_tangent, out);
    for (PointResponse& r : out) r.tangent *= scale_;
  }

 private:
  double scale_;
};

/// One solve of the small specimen's 0.5 % step from rest, with full Newton steps, to the
/// residual ratio `rtol`.
NewtonReport solve(double tangent_scale, int window, int max_iterations, double rtol = 1e-3) {
  const BiaxialSettings settings = testing::small_specimen();
  const BiaxialTest test(settings, LoadStepping{});
  EquilibriumProblem problem(test.mesh());
  problem.add_pressure({test.mesh().left_edges(), settings.confining_pressure});
  problem.add_pressure({test.mesh().right_edges(), settings.confining_pressure});
  ScaledTangentPoints points(static_cast<std::size_t>(test.mesh().gauss_point_count()),
                             tangent_scale);
  NewtonSettings newton_settings{rtol, 1e-9, 0.0, max_iterations, LineSearch::basic};
  newton_settings.stagnation_window = window;
  SnesNewton newton(problem, points, newton_settings);
  const DirichletConditions bc = test.boundary_conditions(0.005);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(test.mesh().dof_count());
  for (std::size_t d = 0; d < bc.dofs.size(); ++d) u(bc.dofs[d]) = bc.values[d];
  return newton.solve(bc, u);
}

// Steps of twice the exact correction: the residual flips between two states, iterate after
// iterate. The cap would end it at 30; the test ends it as soon as its window is full.
TEST(Stagnation, ATwoCycleEndsWhenItsWindowIsFull) {
  const NewtonReport capped = solve(0.5, 0, 30), ended = solve(0.5, 8, 30);
  EXPECT_EQ(capped.reason, "DIVERGED_MAX_IT");
  EXPECT_EQ(capped.iterations, 30);
  // Between two states of different boundary forces, so two ratios, each met every other step.
  const double cycle = capped.iterates[12].residual_ratio / capped.iterates[10].residual_ratio;
  EXPECT_NEAR(cycle, 1.0, 0.01) << "not a 2-cycle";
  EXPECT_FALSE(ended.converged);
  EXPECT_EQ(ended.reason, "DIVERGED_STAGNATION");
  EXPECT_EQ(ended.iterations, 8);
  EXPECT_NE(ended.failure.find("less than a tenth better"), std::string::npos) << ended.failure;
}

// A creep of about 0.93 an iteration (steps of 1/14 of the correction) improves by 44 % over a
// window of 8: progress, which the test leaves to the cap, whether the cap comes first (the
// tolerance 1e-3) or the tolerance does (one met at its 20th iteration, as without the test).
TEST(Stagnation, ACreepIsLeftToTheCap) {
  const NewtonReport plain = solve(14.0, 0, 200);
  ASSERT_TRUE(plain.converged) << plain.reason;
  const double rate =
      std::pow(plain.iterates[20].residual_ratio / plain.iterates[10].residual_ratio, 0.1);
  EXPECT_NEAR(rate, 0.93, 0.01);
  ASSERT_GT(plain.iterations, 30) << "the tolerance 1e-3 within the cap";
  const NewtonReport capped = solve(14.0, 8, 30);
  EXPECT_EQ(capped.reason, "DIVERGED_MAX_IT");
  EXPECT_EQ(capped.iterations, 30);
  const double reachable = plain.iterates[20].residual_ratio * (1.0 + 1e-9);
  const NewtonReport reached = solve(14.0, 8, 30, reachable);
  EXPECT_TRUE(reached.converged) << reached.reason << ": " << reached.failure;
  EXPECT_EQ(reached.iterations, 20);
}

// A rate of 0.8 an iteration, towards a tolerance of 1e-9: the test never ends it; within the cap
// it converges in the iterations it takes without the test, beyond it the cap ends it.
TEST(Stagnation, ASolveThatHalvesItsResidualWithinTheWindowIsNeverEnded) {
  const NewtonReport plain = solve(5.0, 0, 200, 1e-9);
  ASSERT_TRUE(plain.converged) << plain.reason;
  ASSERT_GE(plain.iterations, 60) << "not a slow solve";
  const NewtonReport watched = solve(5.0, 8, plain.iterations, 1e-9);
  EXPECT_TRUE(watched.converged) << watched.reason << ": " << watched.failure;
  EXPECT_EQ(watched.iterations, plain.iterations);
  const NewtonReport capped = solve(5.0, 8, 40, 1e-9);
  EXPECT_EQ(capped.reason, "DIVERGED_MAX_IT");
  EXPECT_EQ(capped.iterations, 40);
}

}  // namespace
}  // namespace csm::macro
