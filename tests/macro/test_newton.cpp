// Newton's quadratic convergence with the consistent tangent, and the domain-error path.
#include "macro/BiaxialTest.hpp"
#include "macro/FailingPointWrapper.hpp"
#include "macro/NeoHookeanPoints.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace csm::macro {
namespace {

const IsotropicElasticity kElastic = IsotropicElasticity::from_young_poisson(1e9, 0.3);

struct NewtonRecorder : BiaxialObserver {
  std::vector<NewtonReport> reports;
  void on_step(const StepSnapshot& s) override { reports.push_back(s.newton); }
};

// One 6 % step with rough platens (an inhomogeneous field) and full Newton steps: once in the
// asymptotic range, the normalised residual must square at each iteration.
TEST(SnesNewton, QuadraticConvergenceWithNeoHookean) {
  BiaxialSettings settings;
  settings.width = 0.01;
  settings.height = 0.02;
  settings.nx = 2;
  settings.ny = 4;
  settings.platen = PlatenFriction::rough;
  settings.confining_pressure = 5e7;
  settings.final_axial_strain = 0.06;
  LoadStepping stepping;
  stepping.initial_increment = stepping.max_increment = 0.06;
  stepping.residual_rtol = 1e-14;
  stepping.residual_atol = 1e-7;  // above the round-off floor of ~3e-9 N/m here
  stepping.correction_rtol = 0.0;
  stepping.line_search = LineSearch::basic;
  BiaxialTest test(settings, stepping);
  NeoHookeanPoints points(static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic,
                          -5e7 * Tensor2::Identity());
  NewtonRecorder recorder;
  const RunStatus status = test.run(points, recorder);
  ASSERT_EQ(status.outcome, RunOutcome::completed) << status.message;
  ASSERT_EQ(recorder.reports.size(), 1u);
  const std::vector<double>& r = recorder.reports[0].residual_norms;
  ASSERT_GE(r.size(), 4u);  // at least 3 iterations
  for (std::size_t k = 0; k + 1 < r.size(); ++k) {
    std::printf("  |R_%zu| / |R_0| = %.3e\n", k + 1, r[k + 1] / r[0]);
    EXPECT_LT(r[k + 1], r[k]);
  }
  int quadratic_checks = 0;
  for (std::size_t k = 1; k + 1 < r.size(); ++k) {
    const double rk = r[k] / r[0], rk1 = r[k + 1] / r[0];
    if (rk < 1e-1 && rk1 > 1e-12) {
      EXPECT_LT(rk1 / (rk * rk), 1.0) << "iteration " << k + 1;
      ++quadratic_checks;
    }
  }
  EXPECT_GE(quadratic_checks, 1);
}

/// One compressed-specimen solve, set up by hand around SnesNewton.
struct SingleSolve {
  BiaxialSettings settings = [] {
    BiaxialSettings s;
    s.width = 0.01;
    s.height = 0.02;
    s.nx = 2;
    s.ny = 2;
    s.confining_pressure = 2e7;
    return s;
  }();
  BiaxialTest test{settings, LoadStepping{}};
  EquilibriumProblem problem{test.mesh()};
  DirichletConditions bc = test.boundary_conditions(0.05);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(test.mesh().dof_count());
  SingleSolve() {
    problem.add_pressure({test.mesh().left_edges(), settings.confining_pressure});
    problem.add_pressure({test.mesh().right_edges(), settings.confining_pressure});
    for (std::size_t d = 0; d < bc.dofs.size(); ++d) u(bc.dofs[d]) = bc.values[d];
  }
  [[nodiscard]] std::size_t points() const {
    return static_cast<std::size_t>(test.mesh().gauss_point_count());
  }
};

TEST(SnesNewton, EveryLineSearchConvergesWithoutStaleJacobians) {
  for (LineSearch ls : {LineSearch::bt, LineSearch::basic, LineSearch::l2}) {
    SingleSolve s;
    NeoHookeanPoints points(s.points(), kElastic, -2e7 * Tensor2::Identity());
    SnesNewton newton(s.problem, points, NewtonSettings{1e-10, 1e-6, 0.0, 20, ls});
    const NewtonReport report = newton.solve(s.bc, s.u);
    EXPECT_TRUE(report.converged) << report.reason;
    EXPECT_GE(report.iterations, 3);
    EXPECT_LT(report.residual_norms.back(), 1e-10 * report.residual_norms.front());
    if (ls != LineSearch::l2) {
      EXPECT_EQ(newton.stale_jacobians(), 0);
    }
    // The cache holds the solution: its residual vanishes on the free dofs.
    Eigen::VectorXd free = newton.full_residual();
    for (PetscInt d : s.bc.dofs) free(d) = 0.0;
    EXPECT_LT(free.norm(), 1e-6 + 1e-10 * report.residual_norms.front());
  }
}

// Full Newton asks for a tangent at every iteration but the last residual; modified Newton
// (tangent_every = 0) builds it once, converges linearly (each residual a fixed fraction of
// the last, not squared) and needs more residual-only evaluations to reach the same tolerance.
TEST(SnesNewton, ModifiedNewtonBuildsOneTangentPerSolve) {
  SingleSolve full_setup, modified_setup;
  NeoHookeanPoints full_points(full_setup.points(), kElastic, -2e7 * Tensor2::Identity());
  NeoHookeanPoints modified_points(modified_setup.points(), kElastic, -2e7 * Tensor2::Identity());
  SnesNewton full(full_setup.problem, full_points,
                  NewtonSettings{1e-10, 1e-6, 0.0, 40, LineSearch::basic, 1});
  SnesNewton modified(modified_setup.problem, modified_points,
                      NewtonSettings{1e-10, 1e-6, 0.0, 40, LineSearch::basic, 0});
  const NewtonReport f = full.solve(full_setup.bc, full_setup.u);
  const NewtonReport m = modified.solve(modified_setup.bc, modified_setup.u);
  ASSERT_TRUE(f.converged && m.converged) << f.reason << " " << m.reason;
  EXPECT_EQ(full.tangent_evaluations(), f.iterations);
  EXPECT_EQ(modified.tangent_evaluations(), 1);
  EXPECT_GT(m.iterations, f.iterations);
  EXPECT_EQ(modified.evaluations(), m.iterations + 1 + 1);  // a residual per iterate, 1 tangent
  const std::vector<double>& r = m.residual_norms;
  for (std::size_t k = 2; k + 1 < r.size(); ++k) {
    const double rate = r[k + 1] / r[k];
    EXPECT_LT(rate, 0.9) << "iteration " << k + 1;
    EXPECT_GT(r[k + 1], 1e-3 * r[k] * r[k] / r[0]) << "not quadratic at iteration " << k + 1;
  }
  EXPECT_NEAR((full_setup.u - modified_setup.u).norm(), 0.0, 1e-8 * full_setup.u.norm());
}

// A small load step from a converged field u_n: the whole displacement |u| is ~100 times the
// step's |u - u_n|, so the displacement test stops modified Newton (linear convergence) while
// the step is still far from converged; the step test runs on until the correction is 1e-6 of
// the step's displacement, and the iterate is then within 1e-6 of the step's exact increment.
// Both under the correction acceptance, with residual tolerances out of reach: the correction
// test alone stops them, and neither is reported in equilibrium.
TEST(SnesNewton, StepCorrectionTestMeasuresTheCorrectionAgainstTheStep) {
  SingleSolve s;
  NeoHookeanPoints points(s.points(), kElastic, -2e7 * Tensor2::Identity());
  SnesNewton tight(s.problem, points, NewtonSettings{1e-13, 1e-9, 0.0, 40, LineSearch::basic});
  ASSERT_TRUE(tight.solve(s.bc, s.u).converged);
  const Eigen::VectorXd u_n = s.u;
  const DirichletConditions next = s.test.boundary_conditions(0.0505);
  const auto start = [&] {
    Eigen::VectorXd u = u_n;
    for (std::size_t d = 0; d < next.dofs.size(); ++d) u(next.dofs[d]) = next.values[d];
    return u;
  };
  Eigen::VectorXd exact = start();
  ASSERT_TRUE(tight.solve(next, exact).converged);
  const double step = (exact - u_n).norm();

  const auto solve_with = [&](CorrectionReference reference, Eigen::VectorXd& u) {
    SnesNewton newton(s.problem, points,
                      NewtonSettings{1e-20, 1e-15, 1e-6, 60, LineSearch::basic, 0, reference,
                                     Acceptance::correction});
    u = start();
    const NewtonReport report = newton.solve(next, u, u_n);
    EXPECT_TRUE(report.converged) << report.reason;
    EXPECT_EQ(report.reason, "CONVERGED_SNORM_RELATIVE");
    EXPECT_FALSE(report.equilibrium);
    EXPECT_GT(report.residual_ratio, 1e-20);
    return report.iterations;
  };
  Eigen::VectorXd by_displacement, by_step;
  const int displacement_its = solve_with(CorrectionReference::displacement, by_displacement);
  const int step_its = solve_with(CorrectionReference::step, by_step);
  std::printf("  iterations %d (displacement) %d (step); error / step %.2e %.2e\n",
              displacement_its, step_its, (by_displacement - exact).norm() / step,
              (by_step - exact).norm() / step);
  EXPECT_GT(step_its, displacement_its);
  EXPECT_LT((by_step - exact).norm(), 1e-6 * step);
  EXPECT_GT((by_displacement - exact).norm(), 10.0 * (by_step - exact).norm());
}

/// Material points that poison one gp's stress with a NaN, or throw.
class BrokenPoints : public MaterialPoints {
 public:
  BrokenPoints(MaterialPoints& inner, bool throws) : inner_(inner), throws_(throws) {}
  [[nodiscard]] std::size_t size() const override { return inner_.size(); }
  void evaluate(const std::vector<Tensor2>& F, bool tangent,
                std::vector<PointResponse>& out) override {
    if (throws_) throw std::runtime_error("worker 3 lost gp 5");
    inner_.evaluate(F, tangent, out);
    out[5].piola(1, 1) = std::nan("");
  }
  void commit() override {}
  void rollback() override {}

 private:
  MaterialPoints& inner_;
  bool throws_;
};

TEST(SnesNewton, NonFiniteStressMakesTheSolveDiverge) {
  SingleSolve s;
  NeoHookeanPoints inner(s.points(), kElastic);
  BrokenPoints points(inner, false);
  SnesNewton newton(s.problem, points, NewtonSettings{});
  const NewtonReport report = newton.solve(s.bc, s.u);
  EXPECT_FALSE(report.converged);
  EXPECT_EQ(report.reason, "DIVERGED_FUNCTION_DOMAIN");
  EXPECT_EQ(report.failure, "gp 5: non-finite response");
}

TEST(SnesNewton, MaterialExceptionReachesTheCaller) {
  SingleSolve s;
  NeoHookeanPoints inner(s.points(), kElastic);
  BrokenPoints points(inner, true);
  SnesNewton newton(s.problem, points, NewtonSettings{});
  try {
    newton.solve(s.bc, s.u);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "worker 3 lost gp 5");
  }
}

}  // namespace
}  // namespace csm::macro

namespace csm::macro {
namespace {

// One SnesNewton for two solves, as in a run: a small converged step, then a large one whose
// first Newton iterate moves gp 0 beyond its limit, so the basic line search fails. PETSc's
// newtonls then compares the correction with correction_rtol·|u| using the norms its line
// search kept from the last solve, and calls the failure CONVERGED_SNORM_RELATIVE at
// iteration 0; SnesNewton must report the failed line search, never a solution.
TEST(SnesNewton, AFailedLineSearchIsNeverASolution) {
  SingleSolve s;
  NeoHookeanPoints inner(s.points(), kElastic, -2e7 * Tensor2::Identity());
  FailingPointWrapper points(inner, 0, 2e-3);
  SnesNewton newton(s.problem, points, NewtonSettings{1e-10, 1e-6, 1e-3, 20, LineSearch::basic});
  Eigen::VectorXd u = Eigen::VectorXd::Zero(s.test.mesh().dof_count());
  const DirichletConditions small = s.test.boundary_conditions(5e-4);
  for (std::size_t d = 0; d < small.dofs.size(); ++d) u(small.dofs[d]) = small.values[d];
  ASSERT_TRUE(newton.solve(small, u).converged);
  points.commit();
  for (std::size_t d = 0; d < s.bc.dofs.size(); ++d) u(s.bc.dofs[d]) = s.bc.values[d];
  const NewtonReport report = newton.solve(s.bc, u);
  EXPECT_FALSE(report.converged);
  EXPECT_EQ(report.reason, "DIVERGED_LINE_SEARCH");
  EXPECT_GE(points.failures(), 1);
}

}  // namespace
}  // namespace csm::macro
