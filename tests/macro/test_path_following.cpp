// Path following by indirect displacement control: a strip of bars in series whose weak bar
// softens (a snap-back in closed form), and a brittle fibre bundle in series with elastic bars
// (a sawtooth with a snap-back at every rupture), traced through their equilibrium paths.
#include "UniaxialBars.hpp"
#include "macro/BiaxialTest.hpp"
#include "macro/EquilibriumProblem.hpp"
#include "macro/LinearElasticPoints.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace csm::macro {
namespace {

using testing::FibreBundlePoints;
using testing::SofteningBarPoints;

constexpr int kBars = 4;          // elements in series, one element wide
constexpr double kLength = 0.01;  // m, of each bar (element height) and the strip's width
constexpr int kSpecialRow = 1;    // the weak bar / the bundle: element row 1
constexpr double kYoung = 1e9;    // Pa, every bar's axial modulus

/// The unconfined strip, 1 × 4 elements of 10 mm, compressed to `final_strain`.
BiaxialSettings strip(double final_strain) {
  BiaxialSettings s;
  s.width = kLength;
  s.height = kBars * kLength;
  s.nx = 1;
  s.ny = kBars;
  s.confining_pressure = 0.0;
  s.final_axial_strain = final_strain;
  return s;
}

LoadStepping tight_stepping() {
  LoadStepping s;
  s.initial_increment = 1e-4;
  s.max_increment = 1e-4;
  s.min_increment = 1e-8;
  s.residual_rtol = 1e-13;
  s.residual_atol = 1e-8;
  s.max_rupture_passes = 10;
  return s;
}

/// The gauge across the special bar: the shortening between its lower and upper node lines.
PathFollowing gauge_on_special_bar() {
  PathFollowing p;
  p.control = PathControl::gauge;
  p.gauge_bottom = kSpecialRow * kLength;
  p.gauge_top = (kSpecialRow + 1) * kLength;
  p.min_increment = 1e-9;
  p.max_increment = 1e-4;
  return p;
}

/// Each accepted row with the special bar's shortening, measured from the nodal displacements.
struct BarRows : BiaxialObserver {
  struct Row {
    CurveRow curve;
    double bar_strain = 0.0;
  };
  std::vector<Row> rows;
  void on_step(const StepSnapshot& s) override {
    double top = 0.0, bottom = 0.0;
    int top_count = 0, bottom_count = 0;
    for (int n = 0; n < s.mesh.node_count(); ++n) {
      const double y = s.mesh.node(n)(1);
      if (std::abs(y - (kSpecialRow + 1) * kLength) < 1e-12)
        top += s.displacements(2 * n + 1), ++top_count;
      if (std::abs(y - kSpecialRow * kLength) < 1e-12)
        bottom += s.displacements(2 * n + 1), ++bottom_count;
    }
    rows.push_back({s.row, -(top / top_count - bottom / bottom_count) / kLength});
  }
};

/// The axial force per unit thickness of a row, N/m.
double force(const CurveRow& row) { return row.q * kLength; }
/// The platen displacement of a row, m.
double shortening(const CurveRow& row) { return row.axial_strain * kBars * kLength; }
/// The shortening of the strip whose special bar carries σ at strain e, the others elastic.
double strip_shortening(double sigma, double e) {
  return (kBars - 1) * kLength * sigma / kYoung + kLength * e;
}

// The weak bar (peak 0.95 MPa at e0 = 9.5e-4, off the steps' grid of 1e-4; zero at 3 e0) softens
// while the three others unload: with (eu − e0)/e0 = 2 < 3 bars − 1 the strip snaps back. Every
// accepted row must lie on F(e_w) = σ(e_w)·w, u = 3 L σ/E + L e_w.
TEST(PathFollowing, TheSofteningStripFollowsItsSnapBackToZeroLoad) {
  const double strength = 0.95e6, e0 = strength / kYoung, ultimate = 3.0 * e0;
  BiaxialTest test(strip(1.0e-3), tight_stepping(), gauge_on_special_bar());
  SofteningBarPoints points(static_cast<std::size_t>(test.mesh().gauss_point_count()), 1,
                            kSpecialRow, kYoung, strength, ultimate);
  BarRows observed;
  const RunStatus status = test.run(points, observed);
  ASSERT_EQ(status.outcome, RunOutcome::completed) << status.message;
  const double peak_force = strength * kLength, peak_shortening = kBars * kLength * e0;
  bool snapped_back = false, reached_zero = false;
  for (std::size_t r = 0; r < observed.rows.size(); ++r) {
    const auto& [row, e] = observed.rows[r];
    const double sigma = points.envelope(e);
    EXPECT_NEAR(force(row) / peak_force, sigma / strength, 1e-6) << "row " << r;
    EXPECT_NEAR(shortening(row) / peak_shortening, strip_shortening(sigma, e) / peak_shortening,
                1e-6)
        << "row " << r;
    EXPECT_EQ(row.equilibrium, 1);
    if (e < e0) {
      EXPECT_EQ(row.negative_pivots, 0) << "row " << r << " before the peak";
    }
    if (e > e0 && e < ultimate) {
      EXPECT_GE(row.negative_pivots, 1) << "row " << r << " softening";
    }
    if (r > 0 && shortening(row) < shortening(observed.rows[r - 1].curve)) snapped_back = true;
    if (force(row) <= 1e-9 * peak_force) reached_zero = true;
  }
  EXPECT_TRUE(snapped_back) << "the platen never moved back";
  EXPECT_TRUE(reached_zero) << "the strip never lost its whole load";
  EXPECT_GE(status.state.axial_strain, 1.0e-3);
}

// Five fibres of modulus E/5 breaking at 1.05, 1.15, ... 1.45e-3 (off the steps' grid), in series
// with three elastic bars: at every accepted row the intact fibres are those stronger than the
// bundle's strain (every overloaded one broken by the rupture passes), F = n(e)·E/5·e·w, u = 3 L
// σ/E + L e. Each rupture drops the force at a fixed gauge strain and moves the platen back.
TEST(PathFollowing, TheFibreBundleTracesItsSawtooth) {
  const std::vector<double> strengths = {1.05e-3, 1.15e-3, 1.25e-3, 1.35e-3, 1.45e-3};
  BiaxialTest test(strip(1.2e-3), tight_stepping(), gauge_on_special_bar());
  FibreBundlePoints points(static_cast<std::size_t>(test.mesh().gauss_point_count()), 1,
                           kSpecialRow, kYoung, strengths);
  BarRows observed;
  const RunStatus status = test.run(points, observed);
  ASSERT_EQ(status.outcome, RunOutcome::completed) << status.message;
  const double scale = kYoung * strengths.front() * kLength;
  int drops = 0, passes = 0;
  for (std::size_t r = 0; r < observed.rows.size(); ++r) {
    const auto& [row, e] = observed.rows[r];
    const double sigma = points.intact_at(e) * points.fibre_modulus() * e;
    EXPECT_NEAR(force(row) / scale, sigma * kLength / scale, 1e-9) << "row " << r;
    EXPECT_NEAR(shortening(row), strip_shortening(sigma, e), 1e-9 * kLength) << "row " << r;
    EXPECT_EQ(row.equilibrium, 1);
    passes += row.rupture_passes;
    if (r > 0 && force(row) < force(observed.rows[r - 1].curve) &&
        shortening(row) < shortening(observed.rows[r - 1].curve))
      ++drops;
  }
  EXPECT_EQ(points.intact_at(observed.rows.back().bar_strain), 0);
  EXPECT_GE(passes, 5) << "every fibre breaks in a rupture pass";
  EXPECT_GE(drops, 4) << "the ruptures must show as drops with a snap-back";
}

// The bordered Newton system of a controlled solve is the exact derivative of its residual: on a
// linear elastic specimen under the lateral control, one iteration from a guess far from the
// solution (u = 0, λ = 0) meets the constraint and a residual tolerance of 1e-12, at the platen
// displacement of the closed form. Unconfined plane strain, P linear in F: the lateral strain is
// ν/(1 − ν) = 1/3 of the axial one.
TEST(PathFollowing, TheControlledNewtonStepIsExact) {
  const BiaxialSettings specimen = strip(2e-3);
  BiaxialTest test(specimen, tight_stepping());
  EquilibriumProblem problem(test.mesh());
  LinearElasticPoints points(static_cast<std::size_t>(test.mesh().gauss_point_count()),
                             IsotropicElasticity::from_young_poisson(1e9, 0.25));
  NewtonSettings settings;
  settings.residual_rtol = 1e-12;
  settings.residual_atol = 1e-12;
  settings.path_following = true;
  SnesNewton newton(problem, points, settings);
  PathFollowing lateral;
  lateral.control = PathControl::lateral;
  const ControlMeasure measure = control_measure(test.mesh(), lateral, 1.0);
  const DirichletConditions bc = test.boundary_conditions(0.0);
  const DirichletConditions unit = test.boundary_conditions(1.0 / specimen.height);
  ControlConstraint control{{}, measure.form, 1e-3 / 3.0 * kLength};
  for (std::size_t d = 0; d < bc.values.size(); ++d)
    control.rates.push_back(unit.values[d] - bc.values[d]);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(test.mesh().dof_count());
  double lambda = 0.0;
  const NewtonReport report =
      newton.solve_controlled(bc, control, u, lambda, Eigen::VectorXd::Zero(u.size()), 0.0);
  ASSERT_TRUE(report.converged) << report.reason << " " << report.failure;
  EXPECT_EQ(report.iterations, 1);
  EXPECT_NEAR(measure.form.of(u), control.target, 1e-15);
  EXPECT_NEAR(lambda, 1e-3 * specimen.height, 1e-12 * specimen.height);
}

}  // namespace
}  // namespace csm::macro
