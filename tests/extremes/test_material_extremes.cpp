// Material extremes on ≤ 50-grain VEs: confining pressure 0.5–50 MPa, contact stiffness level
// κ = 1e2–1e5, bonds too weak to survive (zero cohesion) and frictionless grains. Each VE is
// prepared as a scene prepares it and loaded along the drained biaxial path of `csm ve`.
#include "ExtremeVolumes.hpp"
#include "micro/PeriodicCell.hpp"
#include "micro/QuasiStaticDriver.hpp"
#include "micro/VolumePoint.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace csm::micro::extremes {
namespace {

/// The contact law is dimensionless in σ0 (kn = κσ0, fnc = 6σ0⟨a⟩), so every pressure must give
/// a VE at σ0 and a bonded, hardening response of the same order in q/σ0.
class ConfiningPressure : public ::testing::TestWithParam<double> {};

TEST_P(ConfiningPressure, PreparedAtSigma0AndDrainedResponseHardens) {
  Material m;
  m.sigma0 = GetParam();
  VolumeElement ve = prepared(30, m);
  const VeResponse start = measure(ve, m.contact());
  EXPECT_NEAR(-start.cauchy(0, 0), m.sigma0, 0.01 * m.sigma0);
  EXPECT_NEAR(-start.cauchy(1, 1), m.sigma0, 0.01 * m.sigma0);
  const auto path = drive_path(ve, drained_compression(m.sigma0, 1e-3, 5), m.contact(), {});
  ASSERT_TRUE(all_converged_and_finite(path));
  double last_q = 0.0;
  for (const VeResponse& r : path) {
    EXPECT_NEAR(r.cauchy(0, 0), -m.sigma0, 1e-3 * r.cauchy.norm());  // drained: σ11 held
    const double q = axial_deviator(r.cauchy);
    EXPECT_GT(q, last_q);  // bonded and elastic in the first 0.5 %
    last_q = q;
  }
  std::printf("sigma0 %.3g Pa: prepared p/sigma0 = %.5f, q/sigma0 at 0.5 %% = %.4f\n", m.sigma0,
              pressure(start.cauchy) / m.sigma0, last_q / m.sigma0);
  // Measured 1.17 (0.5 MPa), 0.72 (7 MPa), 1.44 (50 MPa): the packings differ (the compaction is
  // chaotic, rounding differs with σ0), the order of magnitude may not.
  EXPECT_GT(last_q / m.sigma0, 0.5);
  EXPECT_LT(last_q / m.sigma0, 2.0);
}

INSTANTIATE_TEST_SUITE_P(Extremes, ConfiningPressure, ::testing::Values(0.5e6, 7e6, 50e6),
                         [](const auto& info) {
                           return "sigma0_" + std::to_string(static_cast<int>(info.param / 1e5)) +
                                  "e5Pa";
                         });

/// κ sets the contact stiffness kn = κσ0: the elastic modulus of the bonded VE must follow it
/// over three decades, C2222 = ∂σ22/∂ε22 ≈ 0.4 κσ0 (30 grains, Z ≈ 3.1).
class StiffnessLevel : public ::testing::TestWithParam<double> {};

TEST_P(StiffnessLevel, PreparedAtSigma0AndModulusFollowsKappa) {
  Material m;
  m.kappa = GetParam();
  // The compaction takes ∝ √κ steps at a given inertial number: 10× the default keeps κ = 1e5
  // at ~1 s (the prepared state is the same kind: σ0 within the servo tolerance, Z on target).
  DynamicsSettings fast_compaction;
  fast_compaction.inertial_number = 1e-2;
  VolumeElement ve = prepared(30, m, fast_compaction);
  const VeResponse start = measure(ve, m.contact());
  EXPECT_NEAR(pressure(start.cauchy), m.sigma0, 0.01 * m.sigma0);
  // The stress change is κσ0·h·C/(κσ0) ≈ 4e-4 σ0 at κ = 1e2: both states of the difference are
  // relaxed from the prepared one at a hold far tighter than the default 1e-4, so that neither
  // the hold's noise nor the prepared state's own relaxation enters it.
  DynamicsSettings tight;
  tight.stress_tolerance = 1e-8;
  tight.force_tolerance = 1e-7;
  tight.max_steps = 200000;
  VolumePoint point(ve, m.contact(), tight, {});
  const VeResponse rest = point.evaluate(Eigen::Matrix2d::Identity(), false);
  ASSERT_TRUE(rest.converged) << rest.failure;
  point.rollback();
  const double h = 1e-5;  // elastic at κ = 1e5 (a bond fails at ~6/κ = 6e-5)
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  F(1, 1) = 1.0 - h;
  const VeResponse r = point.evaluate(F, false);
  ASSERT_TRUE(r.converged) << r.failure;
  ASSERT_TRUE(r.cauchy.allFinite());
  EXPECT_EQ(r.broken_bonds, 0);
  const double modulus = (rest.cauchy(1, 1) - r.cauchy(1, 1)) / h;
  std::printf("kappa %g: prepared p/sigma0 = %.5f, C2222/(kappa sigma0) = %.4f\n", m.kappa,
              pressure(start.cauchy) / m.sigma0, modulus / (m.kappa * m.sigma0));
  // Measured 0.432 (κ = 1e2) and 0.448 (κ = 1e5): the modulus scales with κ.
  EXPECT_GT(modulus, 0.38 * m.kappa * m.sigma0);
  EXPECT_LT(modulus, 0.50 * m.kappa * m.sigma0);
  VolumeElement loaded = ve;
  EXPECT_TRUE(all_converged_and_finite(
      drive_path(loaded, drained_compression(m.sigma0, 1e-3, 5), m.contact(), {})));
}

INSTANTIATE_TEST_SUITE_P(Extremes, StiffnessLevel, ::testing::Values(1e2, 1e5),
                         [](const auto& info) {
                           return "kappa_" + std::to_string(static_cast<int>(info.param));
                         });

/// Every contact of a VE: none bonded, none in tension, Coulomb |ft| ≤ μ·fn.
void expect_cohesionless_contacts(const VolumeElement& ve, const ContactParameters& c) {
  const auto& g = ve.grains;
  const auto& k = ve.contacts;
  for (std::size_t n = 0; n < k.size(); ++n) {
    const auto i = static_cast<std::size_t>(k.i[n]), j = static_cast<std::size_t>(k.j[n]);
    double dsx = g.sx[j] - g.sx[i], dsy = g.sy[j] - g.sy[i];
    nearest_image(dsx, dsy);
    const double overlap = g.radius[i] + g.radius[j] - (ve.cell * Eigen::Vector2d(dsx, dsy)).norm();
    EXPECT_EQ(k.bonded[n], 0) << "contact " << n;
    EXPECT_GE(overlap, 0.0) << "contact " << n << " in tension";
    // The cap used the overlap at Gear's predicted positions, the corrected ones differ by a few
    // 1e-9 of it (measured 4e-9).
    EXPECT_LE(std::fabs(k.ft[n]), c.mu * c.kn * overlap * (1.0 + 1e-6)) << "contact " << n;
  }
}

/// Mean sin φ = (σ1 − σ3)/(σ1 + σ3) over rows 10..end of a path: the plateau after the peak.
double plateau_sin_phi(const std::vector<VeResponse>& path) {
  double sum = 0.0;
  for (std::size_t k = 9; k < path.size(); ++k) sum += stress_ratio(path[k].cauchy).sin_phi;
  return sum / static_cast<double>(path.size() - 9);
}

/// Bond strengths 1e-9 of the default: every bond fails during the bonded relaxation already, and
/// the VE is a frictional, cohesionless packing at σ0 (μ = 0.5 is above the compaction friction
/// 0.35 the search picks, so the packing stays jammed).
TEST(ZeroCohesion, EveryBondBrokenContactsFrictionalNoTension) {
  Material m;
  m.strength = 1e-9;
  VolumeElement ve = prepared(50, m);
  EXPECT_EQ(ve.bonded_count(), 0);
  EXPECT_NEAR(pressure(measure(ve, m.contact()).cauchy), m.sigma0, 0.02 * m.sigma0);
  const auto path = drive_path(ve, drained_compression(m.sigma0, 4e-3, 30), m.contact(), {});
  ASSERT_TRUE(all_converged_and_finite(path));
  for (const VeResponse& r : path) {
    EXPECT_EQ(r.cohesive_coordination, 0.0);
    EXPECT_GT(stress_ratio(r.cauchy).sigma_min, 0.0);  // no tensile principal stress
  }
  expect_cohesionless_contacts(ve, m.contact());
  const double sin_phi = plateau_sin_phi(path);
  std::printf("zero cohesion, mu 0.5: plateau sin(phi) = %.4f over 4-12 %% axial strain\n",
              sin_phi);
  EXPECT_GT(sin_phi, 0.2);  // measured 0.271; 2D disk packings at μ = 0.5: 0.25–0.4
  EXPECT_LT(sin_phi, m.friction);
}

/// μ = 0 and no cohesion: compacted at the default searched friction the packing unjams once
/// its friction is removed, and the preparation refuses it; compacted frictionless it is dense
/// (Z ≈ 4, isostatic) and its shear strength is the small geometric one of frictionless disks.
TEST(Frictionless, UnjammedPreparationRefusedAndFrictionlessStrengthSmall) {
  Material m;
  m.friction = 0.0;
  m.strength = 1e-9;
  try {
    prepared(30, m);
    ADD_FAILURE() << "a frictionless cohesionless VE compacted at friction 0.35 was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bonds cannot hold it"), std::string::npos) << e.what();
  }
  PreparationSettings frictionless = preparation(m);
  frictionless.adjust_friction = false;
  frictionless.compaction_friction = 0.0;
  VolumeElement ve = prepare_volume_element(packing(50), frictionless, m.contact(), {});
  EXPECT_GT(ve.coordination(), 3.5);
  const auto path = drive_path(ve, drained_compression(m.sigma0, 4e-3, 30), m.contact(), {});
  ASSERT_TRUE(all_converged_and_finite(path));
  for (const VeResponse& r : path)  // normal forces only: σ is symmetric to rounding
    EXPECT_LT(std::fabs(r.cauchy(0, 1) - r.cauchy(1, 0)), 1e-12 * r.cauchy.norm());
  for (std::size_t n = 0; n < ve.contacts.size(); ++n) {
    EXPECT_EQ(ve.contacts.ft[n], 0.0);
    EXPECT_EQ(ve.contacts.moment[n], 0.0);
  }
  const double sin_phi = plateau_sin_phi(path);
  std::printf("frictionless, no cohesion: plateau sin(phi) = %.4f\n", sin_phi);
  EXPECT_LT(sin_phi, 0.15);  // measured 0.100; frictionless disks: ≈ 0.1 in the literature
  EXPECT_GT(sin_phi, 0.0);
}

}  // namespace
}  // namespace csm::micro::extremes
