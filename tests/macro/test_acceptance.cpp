// The acceptance test of a load step: a step is a solution only when its out-of-balance force
// is small against the boundary forces, whatever its Newton correction.
#include "macro/BiaxialTest.hpp"
#include "macro/LinearElasticPoints.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace csm::macro {
namespace {

const IsotropicElasticity kElastic = IsotropicElasticity::from_young_poisson(1e9, 0.3);
constexpr double kSigma3 = 2e7;

/// Material points whose tangent is `factor` times too stiff: Newton's corrections are 1/factor
/// of what the residual needs, so they are small while the residual stays large.
class StiffTangentPoints : public MaterialPoints {
 public:
  StiffTangentPoints(MaterialPoints& inner, double factor) : inner_(inner), factor_(factor) {}
  [[nodiscard]] std::size_t size() const override { return inner_.size(); }
  void evaluate(const std::vector<Tensor2>& F, bool tangent,
                std::vector<PointResponse>& out) override {
    inner_.evaluate(F, tangent, out);
    for (PointResponse& r : out) r.tangent *= factor_;
  }
  void commit() override {}
  void rollback() override {}

 private:
  MaterialPoints& inner_;
  double factor_;
};

BiaxialSettings specimen(BiaxialLoading loading, double final_strain) {
  return {.width = 0.01,
          .height = 0.02,
          .nx = 2,
          .ny = 2,
          .loading = loading,
          .confining_pressure = kSigma3,
          .final_axial_strain = final_strain};
}

/// One 1 % compression step of the specimen, the step's Dirichlet values in the first iterate.
struct OneStep {
  BiaxialTest test{specimen(BiaxialLoading::compression, 0.01), LoadStepping{}};
  EquilibriumProblem problem{test.mesh()};
  DirichletConditions bc = test.boundary_conditions(0.01);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(test.mesh().dof_count());
  LinearElasticPoints elastic{static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic,
                              -kSigma3* Tensor2::Identity()};
  OneStep() {
    problem.add_pressure({test.mesh().left_edges(), kSigma3});
    problem.add_pressure({test.mesh().right_edges(), kSigma3});
    for (std::size_t d = 0; d < bc.dofs.size(); ++d) u(bc.dofs[d]) = bc.values[d];
  }
};

// A tangent 1e6 times too stiff: each correction is 1e-6 of the one needed, far below
// correction_rtol = 0.5 of |u| (the step starts from u_n = 0, so the table's |du|/|u - u_n| is
// |du|/|u|), while the residual stays where the first iterate left it. The
// correction acceptance takes the first iterate (and says it is not in equilibrium); the
// equilibrium acceptance never does, at every iterate up to the iteration limit.
TEST(Acceptance, ASmallCorrectionWithALargeResidualIsNoSolution) {
  const double rtol = 1e-6;
  for (Acceptance acceptance : {Acceptance::equilibrium, Acceptance::correction}) {
    OneStep s;
    StiffTangentPoints points(s.elastic, 1e6);
    SnesNewton newton(s.problem, points,
                      NewtonSettings{rtol, 1e-9, 0.5, 8, LineSearch::basic, 1,
                                     CorrectionReference::displacement, acceptance});
    const NewtonReport report = newton.solve(s.bc, s.u, Eigen::VectorXd::Zero(s.u.size()));
    ASSERT_FALSE(report.iterates.empty());
    for (const NewtonIterate& it : report.iterates) {
      EXPECT_GT(it.residual_ratio, 1e-2) << "iteration " << it.iteration;
      if (it.iteration > 0) {
        EXPECT_LT(it.correction_ratio, 1e-5) << "iteration " << it.iteration;
      }
    }
    if (acceptance == Acceptance::correction) {
      EXPECT_TRUE(report.converged) << report.reason;
      EXPECT_EQ(report.reason, "CONVERGED_SNORM_RELATIVE");
      EXPECT_EQ(report.iterations, 1);
      EXPECT_FALSE(report.equilibrium);
      EXPECT_GT(report.residual_ratio, 1e-2);
    } else {
      EXPECT_FALSE(report.converged);
      EXPECT_EQ(report.reason, "DIVERGED_MAX_IT");
      EXPECT_EQ(report.iterations, 8);
      EXPECT_EQ(report.iterates.size(), 9u);
    }
  }
}

// A tangent 3 times too stiff converges linearly (each residual 2/3 of the last): the
// equilibrium acceptance iterates until the residual ratio is below residual_rtol although the
// correction (below 0.5 |u| from the first iteration on) would have stopped it at once.
TEST(Acceptance, NewtonIteratesUntilTheResidualTestIsMet) {
  const double rtol = 1e-6;
  OneStep s;
  StiffTangentPoints points(s.elastic, 3.0);
  SnesNewton newton(s.problem, points, NewtonSettings{rtol, 1e-9, 0.5, 80, LineSearch::basic});
  const NewtonReport report = newton.solve(s.bc, s.u);
  ASSERT_TRUE(report.converged) << report.reason;
  EXPECT_EQ(report.reason, "CONVERGED_FNORM_RELATIVE");
  EXPECT_TRUE(report.equilibrium);
  EXPECT_LE(report.residual_ratio, rtol);
  EXPECT_GT(report.iterations, 10);
  EXPECT_DOUBLE_EQ(report.iterates.back().residual_ratio, report.residual_ratio);
  for (std::size_t k = 0; k + 1 < report.iterates.size(); ++k) {
    EXPECT_GT(report.iterates[k].residual_ratio, rtol) << "iterate " << k;
  }
  const double rate = report.iterates[6].residual_ratio / report.iterates[5].residual_ratio;
  EXPECT_NEAR(rate, 2.0 / 3.0, 0.05);
}

/// The rows of a run with, for each, ‖R_free‖ and ‖f_boundary‖ recomputed from the snapshot
/// by another route than SnesNewton's: the problem's own internal and external forces.
struct BalanceRecorder : BiaxialObserver {
  explicit BalanceRecorder(const BiaxialTest& test) : test(test), problem(test.mesh()) {
    problem.add_pressure({test.mesh().left_edges(), kSigma3});
    problem.add_pressure({test.mesh().right_edges(), kSigma3});
  }
  void on_step(const StepSnapshot& s) override {
    rows.push_back(s.row);
    const Eigen::VectorXd internal = problem.internal_force(s.responses);
    const Eigen::VectorXd pressure = problem.external_force(s.displacements);
    Eigen::VectorXd free = internal - pressure, boundary = pressure;
    for (PetscInt d : test.boundary_conditions(0.0).dofs) {
      free(d) = 0.0;
      boundary(d) = internal(d);
    }
    free_norms.push_back(free.norm());
    boundary_norms.push_back(boundary.norm());
    pressure_norms.push_back(pressure.norm());
  }
  const BiaxialTest& test;
  EquilibriumProblem problem;
  std::vector<CurveRow> rows;
  std::vector<double> free_norms, boundary_norms, pressure_norms;
};

LoadStepping stepping(double increment) {
  LoadStepping l;
  l.initial_increment = l.max_increment = increment;
  l.residual_rtol = 1e-6;
  l.residual_atol = 1e-9;
  l.correction_rtol = 0.5;  // would accept the first iterate of every step on its own
  l.line_search = LineSearch::basic;
  l.max_iterations = 80;
  return l;
}

/// A run of the linear elastic specimen with a tangent 3 times too stiff, in steps of
/// `increment`: Newton converges linearly, so each step takes several iterations.
struct StiffRun {
  StiffRun(BiaxialLoading loading, double increment)
      : test(specimen(loading, 0.03), stepping(increment)),
        elastic(static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic,
                -kSigma3 * Tensor2::Identity()),
        points(elastic, 3.0),
        recorder(test),
        status(test.run(points, recorder)) {}
  BiaxialTest test;
  LinearElasticPoints elastic;
  StiffTangentPoints points;
  BalanceRecorder recorder;
  RunStatus status;
};

void expect_every_row_in_equilibrium(const StiffRun& run, double rtol) {
  ASSERT_EQ(run.status.outcome, RunOutcome::completed) << run.status.message;
  const BalanceRecorder& r = run.recorder;
  for (std::size_t k = 0; k < r.rows.size(); ++k) {
    EXPECT_EQ(r.rows[k].equilibrium, 1) << "step " << r.rows[k].step;
    EXPECT_LE(r.rows[k].residual_ratio, rtol) << "step " << r.rows[k].step;
    EXPECT_GT(r.rows[k].newton_iterations, 3) << "step " << r.rows[k].step;
    EXPECT_NEAR(r.rows[k].residual_ratio, r.free_norms[k] / r.boundary_norms[k], 1e-12)
        << "step " << r.rows[k].step;
  }
}

TEST(Acceptance, EveryAcceptedRowOfARunIsInEquilibrium) {
  const StiffRun run(BiaxialLoading::compression, 0.005);
  EXPECT_EQ(run.recorder.rows.size(), 6u);
  expect_every_row_in_equilibrium(run, 1e-6);
}

// In extension the axial stress goes from sigma3 (compression) through zero into tension,
// near 1.8 % here: the platen reaction passes through zero there, but the boundary forces
// still hold the confining pressure's nodal forces, so the test stays load-relative and every
// step, the one beside the zero crossing included, is solved to 1e-6 of them.
TEST(Acceptance, TheTestHoldsWhereTheAxialReactionPassesThroughZero) {
  const StiffRun run(BiaxialLoading::extension, 0.002);
  expect_every_row_in_equilibrium(run, 1e-6);
  const auto& rows = run.recorder.rows;
  const auto nearest =
      static_cast<std::size_t>(std::min_element(rows.begin(), rows.end(),
                                                [](const CurveRow& a, const CurveRow& b) {
                                                  return std::abs(a.sigma1) < std::abs(b.sigma1);
                                                }) -
                               rows.begin());
  std::printf("  sigma1 nearest zero: %.3e Pa at axial strain %.4f, ratio %.2e\n",
              rows[nearest].sigma1, rows[nearest].axial_strain, rows[nearest].residual_ratio);
  EXPECT_LT(std::abs(rows[nearest].sigma1), 0.05 * kSigma3);
  EXPECT_GT(rows.front().sigma1, 0.5 * kSigma3);  // compressive at the start ...
  EXPECT_LT(rows.back().sigma1, -0.2 * kSigma3);  // ... tensile at the end
  EXPECT_GE(run.recorder.boundary_norms[nearest], run.recorder.pressure_norms[nearest]);
}

}  // namespace
}  // namespace csm::macro
