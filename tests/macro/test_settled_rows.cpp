// Settled rows of the explicit scheme (solver.settle_rows; macro/SettledRowPlaten.hpp): the
// platen's programme within a row against its closed form, and a confined elastic specimen
// loaded fast enough to ring, whose settled rows must be the quasi-static solve's states at the
// rows' strains, and whose restart from a row continues bit for bit.
#include "SmallSpecimen.hpp"
#include "macro/BiaxialTest.hpp"
#include "macro/ExplicitDynamics.hpp"
#include "macro/LinearElasticPoints.hpp"
#include "macro/SettledRowPlaten.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

namespace csm::macro {
namespace {

/// Collects every row.
class RowLog : public BiaxialObserver {
 public:
  void on_step(const StepSnapshot& s) override { rows.push_back(s.row); }
  std::vector<CurveRow> rows;
};

TEST(SettledRowPlaten, RisesMovesAndStopsSmoothlyExactlyOnTheRowsStrain) {
  const double rate = 2.0, t0 = 1e-3, e0 = 1e-4, e1 = 3e-4;
  const SettledRowPlaten p(rate, t0, e0, e1);
  // A quarter of the row's strain to rise, t_r = 2(Δε/4)/ε̇; the whole row 3t_r.
  const double tr = 2.0 * 0.25 * (e1 - e0) / rate;
  EXPECT_NEAR(p.end_time(), t0 + 3.0 * tr, 1e-18);
  const PlatenMotion before = p.at(t0 - 1e-6), end = p.at(p.end_time()),
                     later = p.at(p.end_time() + 1.0);
  EXPECT_EQ(before.strain, e0);
  EXPECT_EQ(before.rate, 0.0);
  EXPECT_EQ(end.strain, e1);  // exactly: the next row starts from it
  EXPECT_EQ(later.strain, e1);
  EXPECT_EQ(later.rate, 0.0);
  EXPECT_NEAR(p.at(t0 + tr).strain, e0 + 0.25 * (e1 - e0), 1e-16);
  EXPECT_NEAR(p.at(t0 + tr).rate, rate, 1e-12);
  EXPECT_NEAR(p.at(t0 + 2.0 * tr).strain, e0 + 0.75 * (e1 - e0), 1e-16);
  EXPECT_NEAR(p.at(t0 + 2.0 * tr).rate, rate, 1e-12);
  // The rate is the strain's derivative and the acceleration the rate's, both continuous and
  // zero at the two ends (central differences over the row; the rate never exceeds ε̇).
  const int n = 3000;
  const double h = 3.0 * tr / n;
  double worst_rate = 0.0, worst_acceleration = 0.0, fastest = 0.0;
  for (int i = 1; i < n; ++i) {
    const double t = t0 + i * h;
    const PlatenMotion m = p.at(t), lo = p.at(t - 1e-3 * h), hi = p.at(t + 1e-3 * h);
    worst_rate = std::max(worst_rate, std::abs((hi.strain - lo.strain) / (2e-3 * h) - m.rate));
    worst_acceleration =
        std::max(worst_acceleration, std::abs((hi.rate - lo.rate) / (2e-3 * h) - m.acceleration));
    fastest = std::max(fastest, m.rate);
  }
  EXPECT_LT(worst_rate, 1e-6 * rate);
  EXPECT_LT(worst_acceleration, 1e-5 * rate / tr);
  EXPECT_LE(fastest, rate * (1.0 + 1e-14));
  EXPECT_LT(p.at(t0 + 1e-3 * tr).rate, 1e-5 * rate);
  EXPECT_LT(p.at(p.end_time() - 1e-3 * tr).rate, 1e-5 * rate);
  EXPECT_LT(std::abs(p.at(p.end_time() - 1e-3 * tr).acceleration), 1e-2 * rate / tr);
}

/// The energy test's confined elastic specimen (tests/macro/test_explicit_dynamics.cpp) to 1e-3,
/// rows every 1e-4, loaded at 5 /s: a row then takes about one period of the mesh's slowest
/// mode, and its start rings the mesh above the ratio of 1e-4 that the rows must meet.
struct ConfinedElasticSpecimen {
  static constexpr double kSigma3 = 7e6, kInterval = 1e-4;
  BiaxialSettings settings(double final_strain) const {
    BiaxialSettings s = testing::small_specimen();  // 10 mm × 20 mm at 7 MPa, here 2 × 4
    s.nx = 2;
    s.ny = 4;
    s.final_axial_strain = final_strain;
    return s;
  }
  LinearElasticPoints points() const {
    return LinearElasticPoints(32, IsotropicElasticity::from_young_poisson(3e9, 0.25),
                               -kSigma3 * Tensor2::Identity());
  }
  ExplicitSettings dynamics(bool settle) const {
    ExplicitSettings x;
    x.strain_rate = 5.0;
    x.ramp_strain = 5e-4;
    x.solid_density = 2200.0;
    x.output_interval = kInterval;
    x.equilibrium_ratio = 1e-4;
    x.settle_rows = settle;
    return x;
  }
  std::vector<CurveRow> run(bool settle, double final_strain, LinearElasticPoints& p,
                            const std::optional<MacroState>& start = std::nullopt,
                            MacroState* end = nullptr) const {
    const BiaxialTest test(settings(final_strain), LoadStepping{});
    RowLog log;
    const RunStatus status = ExplicitDynamics(test, dynamics(settle)).run(p, log, start);
    if (end != nullptr) *end = status.state;
    return log.rows;
  }
};

TEST(ExplicitDynamics, SettledRowsAreTheQuasiStaticSolveAtEachRowsStrain) {
  const ConfinedElasticSpecimen specimen;
  // The implicit solve at the rows' strains.
  LoadStepping stepping;
  stepping.initial_increment = stepping.max_increment = specimen.kInterval;
  stepping.residual_rtol = 1e-12;
  stepping.residual_atol = 1e-7;
  BiaxialTest implicit_test(specimen.settings(1e-3), stepping);
  RowLog implicit_rows;
  LinearElasticPoints implicit_points = specimen.points();
  ASSERT_EQ(implicit_test.run(implicit_points, implicit_rows).outcome, RunOutcome::completed);
  ASSERT_EQ(implicit_rows.rows.size(), 10u);

  LinearElasticPoints moving = specimen.points(), settling = specimen.points();
  const std::vector<CurveRow> unsettled = specimen.run(false, 1e-3, moving);
  const std::vector<CurveRow> settled = specimen.run(true, 1e-3, settling);
  ASSERT_EQ(settled.size(), 10u);
  double ringing = 0.0;
  int out_of_equilibrium = 0;
  for (const CurveRow& r : unsettled) {
    ringing = std::max(ringing, r.residual_ratio);
    out_of_equilibrium += 1 - r.equilibrium;
  }
  EXPECT_GT(ringing, 2e-4);          // moving on, the rows ring (measured: 3.9e-4) ...
  EXPECT_GE(out_of_equilibrium, 3);  // (measured: 4 of the 10)
  double worst_q = 0.0, worst_balance = 0.0;
  for (std::size_t k = 0; k < settled.size(); ++k) {
    const CurveRow& r = settled[k];
    EXPECT_EQ(r.equilibrium, 1) << "row " << k + 1;
    EXPECT_LE(r.residual_ratio, 1e-4);
    EXPECT_GE(r.settle_steps, 500);
    EXPECT_NEAR(r.axial_strain, implicit_rows.rows[k].axial_strain, 1e-15);
    // Against σ1: the ratio is of the boundary forces, mostly the confining pressure's.
    worst_q = std::max(worst_q, std::abs(r.q - implicit_rows.rows[k].q) / r.sigma1);
    worst_balance = std::max(worst_balance, std::abs(r.external_work - r.internal_work -
                                                     r.kinetic_energy - r.damping_work) /
                                                r.external_work);
  }
  // ... and a settled row is the quasi-static state at its strain, to its ratio (measured:
  // 4.3e-6 of σ1), with its energy balance kept through the holds (measured: 7.5e-7).
  EXPECT_LT(worst_q, 1e-4);
  EXPECT_LT(worst_balance, 1e-5);
}

TEST(ExplicitDynamics, ASettledRunRestartedAtARowContinuesBitForBit) {
  const ConfinedElasticSpecimen specimen;
  LinearElasticPoints whole = specimen.points(), parts = specimen.points();
  const std::vector<CurveRow> straight = specimen.run(true, 1e-3, whole);
  MacroState at_row_5;
  specimen.run(true, 5e-4, parts, std::nullopt, &at_row_5);
  const std::vector<CurveRow> continued = specimen.run(true, 1e-3, parts, at_row_5);
  ASSERT_EQ(continued.size(), 5u);
  for (std::size_t k = 0; k < continued.size(); ++k) {
    const CurveRow &a = straight[k + 5], &b = continued[k];
    EXPECT_EQ(a.axial_strain, b.axial_strain);
    EXPECT_EQ(a.q, b.q);
    EXPECT_EQ(a.residual_ratio, b.residual_ratio);
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.settle_steps, b.settle_steps);
    EXPECT_EQ(a.damping_work, b.damping_work);
  }
  // The state carries the hold's damping force: a restart cannot turn the settling off.
  LinearElasticPoints again = specimen.points();
  const BiaxialTest test(specimen.settings(1e-3), LoadStepping{});
  RowLog none;
  EXPECT_THROW(ExplicitDynamics(test, specimen.dynamics(false)).run(again, none, at_row_5),
               std::invalid_argument);
}

}  // namespace
}  // namespace csm::macro
