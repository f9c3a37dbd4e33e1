// The one-rank farm: trials start from the committed state, commit/rollback, failures.
#include "comm/LocalFarm.hpp"
#include "tests/comm/DamagePoint.hpp"

#include <gtest/gtest.h>

namespace csm::comm {
namespace {

using testing::DamagePoint;
using testing::DamageSettings;
using testing::FailureMode;

/// Uniaxial stretch F = diag(1 + e, 1); powers of two for e keep 1 + e - 1 == e exact.
macro::Tensor2 stretch(double e) {
  macro::Tensor2 F = macro::Tensor2::Identity();
  F(0, 0) += e;
  return F;
}

LocalFarm<DamagePoint> farm_of(std::size_t n, const DamageSettings& s = {}) {
  return LocalFarm<DamagePoint>(n, [&](std::size_t gp) { return DamagePoint(gp, s); });
}

TEST(LocalFarm, ElasticResponseMatchesHooke) {
  DamageSettings s;
  s.grains = 0;  // no grain perturbation: exactly Hooke's law
  LocalFarm<DamagePoint> plain(1, [&](std::size_t gp) { return DamagePoint(gp, s); });
  std::vector<macro::PointResponse> out;
  const double e = 0x1p-11;  // below the damage threshold 1e-3
  plain.evaluate({stretch(e)}, true, out);
  EXPECT_DOUBLE_EQ(out[0].cauchy(0, 0), (s.lambda + 2 * s.mu) * e);
  EXPECT_DOUBLE_EQ(out[0].cauchy(1, 1), s.lambda * e);
  EXPECT_DOUBLE_EQ(out[0].tangent(0, 3), s.lambda);
  EXPECT_DOUBLE_EQ(out[0].tangent(1, 1), s.mu);
}

TEST(LocalFarm, TrialsNeverAccumulateHistory) {
  auto farm = farm_of(2);
  std::vector<macro::PointResponse> fresh, damaged, again;
  farm.evaluate({stretch(5e-4), stretch(5e-4)}, false, fresh);
  farm.evaluate({stretch(2e-2), stretch(2e-2)}, false, damaged);  // a trial far into damage
  EXPECT_GT(damaged[0].stats.void_ratio, 0.5);
  farm.evaluate({stretch(5e-4), stretch(5e-4)}, false, again);  // no commit: still undamaged
  EXPECT_EQ(again[0].cauchy, fresh[0].cauchy);
  farm.rollback();
  farm.evaluate({stretch(5e-4), stretch(5e-4)}, false, again);
  EXPECT_EQ(again[1].cauchy, fresh[1].cauchy);
  EXPECT_EQ(farm.point(0).kappa(), 0.0);
}

TEST(LocalFarm, CommitKeepsTheLastTrial) {
  auto farm = farm_of(1);
  std::vector<macro::PointResponse> out;
  farm.evaluate({stretch(0x1p-6)}, false, out);
  farm.evaluate({stretch(0x1p-8)}, false, out);  // the last trial is the one committed
  farm.commit();
  EXPECT_EQ(farm.point(0).kappa(), 0x1p-8);
  farm.evaluate({stretch(0x1p-11)}, false, out);  // unloading: damage d(2^-8) stays
  const double k = 0x1p-8;
  const double d = 1.0 - (1e-3 / k) * std::exp(-(k - 1e-3) / 4e-3);
  EXPECT_DOUBLE_EQ(out[0].stats.void_ratio, d);
}

TEST(LocalFarm, NonConvergenceIsPassedThrough) {
  DamageSettings s;
  s.failure = FailureMode::not_converged;
  s.failure_level = 1e-3;
  auto farm = farm_of(3, s);
  std::vector<macro::PointResponse> out;
  farm.evaluate({stretch(5e-4), stretch(2e-3), stretch(5e-4)}, false, out);
  EXPECT_TRUE(out[0].ok);
  EXPECT_FALSE(out[1].ok);
  EXPECT_NE(out[1].failure.find("non-convergence"), std::string::npos);
}

TEST(LocalFarm, ExceptionBecomesFarmErrorWithGpAndStep) {
  DamageSettings s;
  s.failure = FailureMode::raise;
  s.failure_level = 1e-3;
  auto farm = farm_of(3, s);
  farm.set_load_step(12);
  std::vector<macro::PointResponse> out;
  try {
    farm.evaluate({stretch(5e-4), stretch(5e-4), stretch(2e-3)}, false, out);
    FAIL() << "no FarmError";
  } catch (const FarmError& e) {
    EXPECT_EQ(e.gp(), 2u);
    EXPECT_EQ(e.step(), 12);
    EXPECT_NE(e.reason().find("injected failure"), std::string::npos);
  }
}

TEST(LocalFarm, WrongBatchSizeIsRefused) {
  auto farm = farm_of(2);
  std::vector<macro::PointResponse> out;
  EXPECT_THROW(farm.evaluate({stretch(0.0)}, false, out), std::invalid_argument);
}

}  // namespace
}  // namespace csm::comm
