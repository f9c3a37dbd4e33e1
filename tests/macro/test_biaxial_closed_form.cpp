// Uniaxial and biaxial compression/extension of homogeneous specimens against closed forms.
//
// With smooth platens the deformation is homogeneous, F = diag(lx, ly) with ly = 1 -/+ strain.
// The material carries the prestress -sigma3 I (P0 = -sigma3 J F^-T), which the follower
// pressure balances exactly on the lateral faces, so the law alone must give a zero lateral
// stress: that fixes lx, solved here by a scalar Newton independent of the FEM.
#include "macro/BiaxialTest.hpp"
#include "macro/LinearElasticPoints.hpp"
#include "macro/NeoHookeanPoints.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace csm::macro {
namespace {

const IsotropicElasticity kElastic = IsotropicElasticity::from_young_poisson(2e9, 0.3);

struct Recorder : BiaxialObserver {
  std::vector<CurveRow> rows;
  Eigen::VectorXd u;
  void on_step(const StepSnapshot& s) override {
    rows.push_back(s.row);
    u = s.displacements;
  }
};

double solve_scalar(const std::function<double(double)>& f, double x) {
  for (int k = 0; k < 50; ++k) {
    const double h = 1e-8;
    x -= f(x) / ((f(x + h) - f(x - h)) / (2 * h));
  }
  return x;
}

/// Closed-form curve point: sigma1, lateral stretch, volumetric strain.
struct Expected {
  double sigma1, lx, volumetric;
};

// Neo-Hookean, F = diag(lx, ly): J sigma_xx = mu (lx^2 - 1) + lambda ln J = 0, and
// sigma1 = sigma3 - sigma_yy with J sigma_yy = mu (ly^2 - 1) + lambda ln J.
Expected neo_hookean(double ly, double sigma3) {
  const double mu = kElastic.mu, lambda = kElastic.lambda;
  const double lx =
      solve_scalar([&](double x) { return mu * (x * x - 1) + lambda * std::log(x * ly); }, 1.0);
  const double J = lx * ly;
  const double syy = (mu * (ly * ly - 1) + lambda * std::log(J)) / J;
  return {sigma3 - syy, lx, -(J - 1)};
}

// Small-strain elasticity plus the large-strain prestress term: sigma_el_xx = 0 gives
// eps_x = -lambda/(lambda + 2 mu) eps_y; the platen force is (sigma_el_yy - sigma3 lx) W0.
Expected linear_elastic(double ly, double sigma3) {
  const double mu = kElastic.mu, lambda = kElastic.lambda;
  const double ey = ly - 1.0;
  const double lx = 1.0 - lambda / (lambda + 2 * mu) * ey;
  const double syy = 4 * mu * (lambda + mu) / (lambda + 2 * mu) * ey;
  return {sigma3 - syy / lx, lx, -(lx * ly - 1)};
}

BiaxialSettings specimen(BiaxialLoading loading, double sigma3) {
  BiaxialSettings s;
  s.width = 0.01;
  s.height = 0.02;
  s.nx = 2;
  s.ny = 3;
  s.loading = loading;
  s.confining_pressure = sigma3;
  s.final_axial_strain = 0.03;
  return s;
}

LoadStepping stepping() {
  LoadStepping l;
  l.initial_increment = 0.01;
  l.max_increment = 0.01;
  l.residual_rtol = 1e-12;
  l.residual_atol = 1e-7;
  return l;
}

template <class Points>
void check_against(const BiaxialSettings& settings,
                   const std::function<Expected(double, double)>& closed_form) {
  BiaxialTest test(settings, stepping());
  Points points(static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic,
                -settings.confining_pressure * Tensor2::Identity());
  Recorder recorder;
  const RunStatus status = test.run(points, recorder);
  ASSERT_EQ(status.outcome, RunOutcome::completed) << status.message;
  ASSERT_EQ(recorder.rows.size(), 3u);
  const double sign = settings.loading == BiaxialLoading::compression ? 1.0 : -1.0;
  for (std::size_t k = 0; k < 3; ++k) {
    const CurveRow& row = recorder.rows[k];
    const double strain = 0.01 * static_cast<double>(k + 1);
    EXPECT_EQ(row.step, static_cast<int>(k + 1));
    EXPECT_NEAR(row.axial_strain, sign * strain, 1e-15);
    const Expected e = closed_form(1.0 - sign * strain, settings.confining_pressure);
    EXPECT_NEAR(row.sigma1, e.sigma1, 1e-9 * kElastic.mu) << "step " << row.step;
    EXPECT_EQ(row.sigma3, settings.confining_pressure);
    EXPECT_NEAR(row.q, e.sigma1 - settings.confining_pressure, 1e-9 * kElastic.mu);
    EXPECT_NEAR(row.p, 0.5 * (e.sigma1 + settings.confining_pressure), 1e-9 * kElastic.mu);
    EXPECT_NEAR(row.volumetric_strain, e.volumetric, 1e-12);
    EXPECT_GT(sign * row.q, 0.0);
  }
  const Expected last = closed_form(1.0 - sign * 0.03, settings.confining_pressure);
  const int corner = test.mesh().top_nodes().back();
  EXPECT_NEAR(recorder.u(2 * corner), (last.lx - 1.0) * 0.5 * settings.width, 1e-14);
  EXPECT_NEAR(recorder.u(2 * corner + 1), -sign * 0.03 * settings.height, 1e-16);
}

TEST(BiaxialClosedForm, NeoHookeanCompression) {
  check_against<NeoHookeanPoints>(specimen(BiaxialLoading::compression, 7e6), neo_hookean);
}
TEST(BiaxialClosedForm, NeoHookeanExtension) {
  check_against<NeoHookeanPoints>(specimen(BiaxialLoading::extension, 7e6), neo_hookean);
}
TEST(BiaxialClosedForm, NeoHookeanUniaxialCompression) {
  check_against<NeoHookeanPoints>(specimen(BiaxialLoading::compression, 0.0), neo_hookean);
}
TEST(BiaxialClosedForm, LinearElasticCompression) {
  check_against<LinearElasticPoints>(specimen(BiaxialLoading::compression, 7e6), linear_elastic);
}
TEST(BiaxialClosedForm, LinearElasticUniaxialCompression) {
  check_against<LinearElasticPoints>(specimen(BiaxialLoading::compression, 0.0), linear_elastic);
}

// The paper's specimen and mesh (11 x 22 mm, 5 x 10 Q8) with the default stepping to 8 %:
// the curve follows the closed form at every step, and the steps grow to max_increment.
TEST(BiaxialClosedForm, PaperMeshToEightPercent) {
  BiaxialSettings settings;
  const LoadStepping stepping;
  BiaxialTest test(settings, stepping);
  NeoHookeanPoints points(static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic,
                          -settings.confining_pressure * Tensor2::Identity());
  Recorder recorder;
  ASSERT_EQ(test.run(points, recorder).outcome, RunOutcome::completed);
  for (const CurveRow& row : recorder.rows) {
    const Expected e = neo_hookean(1.0 - row.axial_strain, settings.confining_pressure);
    EXPECT_NEAR(row.sigma1, e.sigma1, 1e-9 * kElastic.mu) << "step " << row.step;
    EXPECT_NEAR(row.volumetric_strain, e.volumetric, 1e-10) << "step " << row.step;  // rtol 1e-8
    EXPECT_LE(row.newton_iterations, stepping.easy_iterations);
  }
  EXPECT_EQ(recorder.rows.back().axial_strain, 0.08);
  // 1e-3 growing by 1.5 to 5e-3 (1, 1.5, 2.25, 3.375 then 5 mills: 8.125e-3 in 4 steps), then
  // 14 steps of 5e-3 and a trimmed one: 19 steps.
  EXPECT_EQ(recorder.rows.size(), 19u);
}

// Rough platens hold the ends: the response is stiffer than the smooth one, the top stays
// fixed in x, and the specimen bulges symmetrically.
TEST(BiaxialTest, RoughPlatensStiffenAndKeepSymmetry) {
  BiaxialSettings settings = specimen(BiaxialLoading::compression, 7e6);
  settings.final_axial_strain = 0.01;
  std::array<double, 2> q{};
  for (auto platen : {PlatenFriction::smooth, PlatenFriction::rough}) {
    settings.platen = platen;
    BiaxialTest test(settings, stepping());
    NeoHookeanPoints points(static_cast<std::size_t>(test.mesh().gauss_point_count()), kElastic,
                            -7e6 * Tensor2::Identity());
    Recorder recorder;
    ASSERT_EQ(test.run(points, recorder).outcome, RunOutcome::completed);
    q[platen == PlatenFriction::rough ? 1 : 0] = recorder.rows.back().q;
    if (platen == PlatenFriction::rough) {
      for (int n : test.mesh().top_nodes()) EXPECT_EQ(recorder.u(2 * n), 0.0);
      const auto& left = test.mesh().left_nodes();
      const auto& right = test.mesh().right_nodes();
      for (std::size_t k = 0; k < left.size(); ++k) {
        EXPECT_NEAR(recorder.u(2 * left[k]), -recorder.u(2 * right[k]), 1e-15);
      }
    }
  }
  EXPECT_GT(q[1], q[0] * 1.001);
}

}  // namespace
}  // namespace csm::macro
