// Newton's quadratic convergence with the consistent tangent, and the domain-error path.
#include "macro/BiaxialTest.hpp"
#include "macro/NeoHookeanPoints.hpp"

#include <gtest/gtest.h>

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
  NeoHookeanPoints points(static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic, -5e7 * Tensor2::Identity());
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

}  // namespace
}  // namespace csm::macro
