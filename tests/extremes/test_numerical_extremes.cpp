// Numerical extremes on a 30-grain VE: the DEM time step at and beyond the Gear stability limit
// (refused), FIRE started beyond its own largest step (cut), and strain increments from 1e-6
// to 1e-2 imposed on a Gauss point.
#include "ExtremeVolumes.hpp"
#include "micro/ContactTangent.hpp"
#include "micro/QuasiStaticDriver.hpp"
#include "micro/VolumePoint.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace csm::micro::extremes {
namespace {

bool mentions(const std::string& text, const char* what) {
  return text.find(what) != std::string::npos;
}

const VolumeElement& bonded_ve() {
  static const VolumeElement ve = prepared(30, Material{});
  return ve;
}

TEST(TimeStepLimit, GearLimitIsTheGershgorinBound) {
  // α_max = √2/√(6·max(2(1 + kt/kn), (4 + 2√2)kt/kn + 4kr/(kn r_min²))) with kt = kn
  // (docs/micro.md); this material's rolling lever is short (0.1 μ⟨a⟩).
  const ContactParameters c = Material{}.contact();
  const double r_min = bonded_ve().min_radius();
  const double rolling = 4.0 * c.kr / (c.kn * r_min * r_min);
  EXPECT_GT(rolling, 0.0);
  EXPECT_NEAR(max_time_step_factor(c, bonded_ve()),
              std::sqrt(2.0) / std::sqrt(6.0 * (4.0 + 2.0 * std::sqrt(2.0) + rolling)), 1e-15);
}

TEST(TimeStepLimit, ThePapersRollingSpringsRefuseTwoTenths) {
  // The paper's rolling lever ℓr = 2μ⟨a⟩ = ⟨a⟩ (μ = 0.5) makes kr = kn⟨a⟩², and on the smallest
  // grains 4kr/(kn r_min²) is about as large as the tangential springs' 4 + 2√2: the limit
  // falls from 0.221 to about 0.16. Before the bound had the rolling springs, an FBS02 VE
  // relaxed at 0.2 went non-finite within 144 DEM steps; now 0.2 is refused up front.
  const Material m;
  const ContactParameters paper = ContactParameters::from_dimensionless(
      m.kappa, 1.0, 0.5, m.strength, m.strength, 2.0, 2.0, m.sigma0, kRadius);
  const double limit = max_time_step_factor(paper, bonded_ve());
  EXPECT_LT(limit, 0.2);
  EXPECT_GT(limit, 0.12);
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  F(1, 1) = 1.0 - 1e-3;
  for (const double alpha : {0.2, 0.98 * limit}) {
    VolumeElement ve = bonded_ve();
    DynamicsSettings s;
    s.time_step_factor = alpha;
    const VeResponse r = drive_to(ve, F, paper, s);
    if (alpha >= limit) {
      EXPECT_TRUE(mentions(r.failure, "is at or beyond the Gear stability limit")) << r.failure;
      EXPECT_EQ(r.dem_steps, 0);
    } else {
      EXPECT_TRUE(r.converged) << r.failure;  // stable just under the bound
      EXPECT_TRUE(r.cauchy.allFinite());
    }
  }
}

TEST(TimeStepLimit, GearDriveRefusesAtAndBeyondTheLimitAndLeavesTheVeUntouched) {
  const ContactParameters c = Material{}.contact();
  const double limit = max_time_step_factor(c, bonded_ve());
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  F(1, 1) = 1.0 - 1e-3;
  for (const double alpha : {limit, 0.3, 1.0}) {
    VolumeElement ve = bonded_ve();
    DynamicsSettings s;
    s.time_step_factor = alpha;
    const VeResponse r = drive_to(ve, F, c, s);
    EXPECT_FALSE(r.converged) << alpha;
    EXPECT_TRUE(mentions(r.failure, "is at or beyond the Gear stability limit")) << r.failure;
    EXPECT_EQ(r.dem_steps, 0);
    EXPECT_EQ(ve.steps, bonded_ve().steps);
    EXPECT_EQ(ve.cell, bonded_ve().cell);
  }
  VolumeElement ve = bonded_ve();
  DynamicsSettings below;
  below.time_step_factor = 0.95 * limit;
  const VeResponse r = drive_to(ve, F, c, below);
  EXPECT_TRUE(r.converged) << r.failure;
  EXPECT_TRUE(r.cauchy.allFinite());
}

TEST(TimeStepLimit, PreparationRefusesBeforeCompacting) {
  DynamicsSettings s;
  s.time_step_factor = 0.3;
  const auto start = std::chrono::steady_clock::now();
  try {
    prepared(30, Material{}, s);
    ADD_FAILURE() << "a preparation at time_step_factor 0.3 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(mentions(e.what(),
                         "time_step_factor 0.300000 is at or beyond the Gear stability "
                         "limit 0.220695"))
        << e.what();
  }
  // Refused up front: the unstable compaction used to run its 5e6-step budget (30 s) first.
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.1);
}

TEST(TimeStepLimit, FireStartsAtMostAtItsLargestStep) {
  // FIRE's largest step is 0.15·√(m_min/kn): any larger time_step_factor starts there, so it
  // gives the 0.15 answer bit for bit (α = 1 used to break 44 of 46 bonds in its first steps).
  const ContactParameters c = Material{}.contact();
  const auto answer = [&](double alpha) {
    VolumeElement ve = bonded_ve();
    DynamicsSettings s;
    s.integrator = Integrator::fire;
    s.time_step_factor = alpha;
    return drive_path(ve, drained_compression(Material{}.sigma0, 1e-3, 3), c, s);
  };
  const auto reference = answer(0.15);
  ASSERT_TRUE(all_converged_and_finite(reference));
  EXPECT_EQ(reference.back().broken_bonds, 0);
  for (const double alpha : {0.5, 1.0}) {
    const auto path = answer(alpha);
    ASSERT_TRUE(all_converged_and_finite(path)) << alpha;
    EXPECT_EQ(path.back().cauchy, reference.back().cauchy) << alpha;
    EXPECT_EQ(path.back().broken_bonds, 0) << alpha;
  }
}

/// One load step of a Gauss point, ε22 = −h at ε11 = 0, from the prepared state. The secant
/// modulus −Δσ22/h must be positive (compression stiffens) and below the affine (contact) bound;
/// in the elastic range it is one number. Below h ≈ 1e-5 the equilibrium test (stress steady to
/// 1e-4 of ‖σ‖) ends the hold before the grains relax: the answer is between relaxed and affine.
TEST(StrainIncrements, FromOneMicrostrainToOnePercent) {
  const ContactParameters c = Material{}.contact();
  VolumeElement measured = bonded_ve();
  const VeResponse start = measure(measured, c);
  const double affine = contact_tangent(bonded_ve(), c)(3, 3);
  double relaxed = 0.0;
  for (const double h : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2}) {
    VolumePoint point(bonded_ve(), c, {}, {});
    Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
    F(1, 1) = 1.0 - h;
    const VeResponse r = point.evaluate(F, false);
    ASSERT_TRUE(r.converged) << h << ": " << r.failure;
    ASSERT_TRUE(r.cauchy.allFinite()) << h;
    const double secant = (start.cauchy(1, 1) - r.cauchy(1, 1)) / h;
    const double lateral = (start.cauchy(0, 0) - r.cauchy(0, 0)) / h;
    std::printf("h %g: secant %.1f sigma0, lateral %.1f sigma0, affine %.1f sigma0, %lld steps\n",
                h, secant / 7e6, lateral / 7e6, affine / 7e6, static_cast<long long>(r.dem_steps));
    EXPECT_GT(secant, 0.0) << h;
    EXPECT_GT(lateral, 0.0) << h;  // confined: the lateral stress grows too
    EXPECT_LT(secant, affine) << h;
    if (h == 1e-4) relaxed = secant;
    if (h > 1e-4) {
      EXPECT_NEAR(secant, relaxed, 0.05 * relaxed) << h;  // measured 240, 240, 247 σ0
    }
  }
}

}  // namespace
}  // namespace csm::micro::extremes
