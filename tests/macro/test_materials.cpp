// The analytical materials: stresses and exact tangents against finite differences of P.
#include "macro/FailingPointWrapper.hpp"
#include "macro/LinearElasticPoints.hpp"
#include "macro/NeoHookeanPoints.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

namespace csm::macro {
namespace {

const IsotropicElasticity kElastic = IsotropicElasticity::from_young_poisson(2e9, 0.3);

Tensor2 prestress(double s11, double s12, double s22) {
  Tensor2 s;
  s << s11, s12, s12, s22;
  return s;
}

void expect_tangent_matches_fd(const AnalyticalPoints& points, const Tensor2& F) {
  const PointResponse r = points.respond(F, true);
  ASSERT_TRUE(r.ok);
  const double h = 1e-7;
  for (int k = 0; k < 2; ++k) {
    for (int l = 0; l < 2; ++l) {
      Tensor2 Fp = F, Fm = F;
      Fp(k, l) += h;
      Fm(k, l) -= h;
      const Tensor2 dP =
          (points.respond(Fp, false).piola - points.respond(Fm, false).piola) / (2 * h);
      for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
          EXPECT_NEAR(r.tangent(2 * i + j, 2 * k + l), dP(i, j), 1e-6 * kElastic.mu)
              << "A_" << i << j << k << l;
        }
      }
    }
  }
}

Tensor2 sample_F() {
  Tensor2 F;
  F << 0.97, 0.04, -0.03, 1.05;
  return F;
}

TEST(NeoHookeanPoints, TangentMatchesFiniteDifferencesWithPrestress) {
  expect_tangent_matches_fd(NeoHookeanPoints(1, kElastic, prestress(-7e6, 1e6, -5e6)), sample_F());
  expect_tangent_matches_fd(NeoHookeanPoints(1, kElastic), sample_F());
}

TEST(LinearElasticPoints, TangentMatchesFiniteDifferencesWithPrestress) {
  expect_tangent_matches_fd(LinearElasticPoints(1, kElastic, prestress(-7e6, 0.0, -7e6)),
                            sample_F());
  expect_tangent_matches_fd(LinearElasticPoints(1, kElastic), sample_F());
}

// Stress free at F = I apart from the prestress; sigma = P F^T / J; a uniaxial closed form.
TEST(NeoHookeanPoints, StressesAgainstClosedForm) {
  const Tensor2 s0 = prestress(-7e6, 0.0, -7e6);
  const NeoHookeanPoints points(1, kElastic, s0);
  const PointResponse at_rest = points.respond(Tensor2::Identity(), false);
  EXPECT_NEAR((at_rest.cauchy - s0).norm(), 0.0, 1e-6);
  EXPECT_NEAR((at_rest.piola - s0).norm(), 0.0, 1e-6);
  const Tensor2 F = sample_F();
  const PointResponse r = points.respond(F, false);
  EXPECT_NEAR((r.cauchy - r.piola * F.transpose() / F.determinant()).norm(), 0.0, 1e-6);
  // F = diag(a, b) without prestress: sigma_11 = (mu (a^2 - 1) + lambda ln(ab)) / (ab).
  const NeoHookeanPoints plain(1, kElastic);
  const double a = 1.02, b = 0.95;
  const PointResponse d = plain.respond(Eigen::Vector2d(a, b).asDiagonal().toDenseMatrix(), false);
  EXPECT_NEAR(d.cauchy(0, 0),
              (kElastic.mu * (a * a - 1) + kElastic.lambda * std::log(a * b)) / (a * b), 1e-3);
  EXPECT_NEAR(d.cauchy(0, 1), 0.0, 1e-6);
}

TEST(AnalyticalPoints, InvertedDeformationFailsTheTrial) {
  NeoHookeanPoints points(2, kElastic);
  std::vector<PointResponse> out;
  Tensor2 bad;
  bad << -1.0, 0.0, 0.0, 1.0;
  points.evaluate({Tensor2::Identity(), bad}, true, out);
  EXPECT_TRUE(out[0].ok);
  EXPECT_FALSE(out[1].ok);
  EXPECT_NE(out[1].failure.find("det F"), std::string::npos);
  EXPECT_THROW(points.evaluate({bad}, true, out), std::invalid_argument);
}

TEST(FailingPointWrapper, FailsTheChosenPointAboveTheStepLimit) {
  LinearElasticPoints inner(3, kElastic);
  FailingPointWrapper points(inner, 1, 0.01);
  std::vector<PointResponse> out;
  const Tensor2 small = Tensor2::Identity() * 1.005;
  const Tensor2 large = Tensor2::Identity() * 1.02;
  points.evaluate({large, large, large}, false, out);
  EXPECT_TRUE(out[0].ok);
  EXPECT_FALSE(out[1].ok);
  points.rollback();
  points.evaluate({small, small, small}, false, out);
  EXPECT_TRUE(out[1].ok);
  points.commit();  // the committed F of gp 1 is now 1.005 I: 1.02 I is a step of 0.021
  points.evaluate({large, large, large}, false, out);
  EXPECT_FALSE(out[1].ok);
  EXPECT_EQ(points.failures(), 2);
  EXPECT_THROW(FailingPointWrapper(inner, 3, 0.01), std::invalid_argument);
}

}  // namespace
}  // namespace csm::macro
