// Regular lattices of bonded disks driven through VolumePoint: closed-form elastic response.
#include "MicroTestSupport.hpp"
#include "micro/ContactTangent.hpp"
#include "micro/VolumePoint.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace csm::micro {
namespace {

using testing::kRadius;

/// Closed-form moduli of the hexagonal lattice of touching disks (spacing d, 3 contacts per
/// grain at θ = 0°, 60°, 120°, cell area per grain A_g = (√3/2)d²), affine by symmetry:
///   C_ijkl = (d²/A_g) Σ_θ [kn n_i n_j n_k n_l + kt t_i n_j t_k n_l].
/// With Σ_θ n_i n_j n_k n_l = (3/8)(δ_ij δ_kl + δ_ik δ_jl + δ_il δ_jk), Σ_θ n_j n_l = (3/2)δ_jl and
/// t_i t_k = δ_ik − n_i n_k:
///   C_ijkl = (√3/4)[kn(δ_ij δ_kl + δ_ik δ_jl + δ_il δ_jk) + kt(3δ_ik δ_jl − δ_ij δ_kl − δ_il
///   δ_jk)],
/// so for a symmetric strain σ = λ tr(ε) I + 2μ ε with λ = (√3/4)(kn − kt), μ = (√3/4)(kn + kt).
double hexagonal_modulus(const ContactParameters& p, int i, int j, int k, int l) {
  const auto d = [](int a, int b) { return a == b ? 1.0 : 0.0; };
  return std::sqrt(3.0) / 4.0 *
         (p.kn * (d(i, j) * d(k, l) + d(i, k) * d(j, l) + d(i, l) * d(j, k)) +
          p.kt * (3.0 * d(i, k) * d(j, l) - d(i, j) * d(k, l) - d(i, l) * d(j, k)));
}

ContactParameters lattice_contacts() {
  return ContactParameters::from_dimensionless(750.0, 2.0, 0.5, 6.0, 6.0, 0.1, 2.0,
                                               testing::kSigma0, kRadius);
}

VolumePoint bonded_lattice(TangentKind kind) {
  const ContactParameters p = lattice_contacts();
  VolumeElement ve = testing::hexagonal_lattice(4, 2);
  testing::bond_touching(ve, p);
  TangentSettings tangent;
  tangent.kind = kind;
  tangent.scheme = DifferenceScheme::central;
  tangent.perturbation = 1e-7;
  return VolumePoint(std::move(ve), p, testing::quasi_static(), tangent);
}

TEST(HexagonalLattice, SmallStrainStressMatchesClosedFormModuli) {
  const ContactParameters p = lattice_contacts();
  VolumePoint point = bonded_lattice(TangentKind::contact);
  EXPECT_DOUBLE_EQ(point.committed().coordination(), 6.0);
  Eigen::Matrix2d eps;
  eps << 1.0e-6, 0.4e-6, 0.4e-6, -0.5e-6;
  const VeResponse r = point.evaluate(Eigen::Matrix2d::Identity() + eps, false);
  ASSERT_TRUE(r.converged) << r.failure;
  const double lambda = std::sqrt(3.0) / 4.0 * (p.kn - p.kt);
  const double mu = std::sqrt(3.0) / 4.0 * (p.kn + p.kt);
  const Eigen::Matrix2d expected =
      lambda * eps.trace() * Eigen::Matrix2d::Identity() + 2 * mu * eps;
  EXPECT_LT((r.cauchy - expected).norm(), 1e-4 * expected.norm()) << "got\n"
                                                                  << r.cauchy << "\nexpected\n"
                                                                  << expected;
  EXPECT_EQ(r.broken_bonds, 0);
}

TEST(HexagonalLattice, ContactAndNumericalTangentsMatchClosedFormModuli) {
  const ContactParameters p = lattice_contacts();
  VolumePoint numerical = bonded_lattice(TangentKind::numerical);
  const Eigen::Matrix4d A_contact = contact_tangent(numerical.committed(), p);
  Eigen::Matrix4d closed;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l) closed(2 * i + j, 2 * k + l) = hexagonal_modulus(p, i, j, k, l);
  EXPECT_LT((A_contact - closed).norm(), 1e-12 * closed.norm());
  // The grains spin with the cell, so the VE's true response to the skew part of dF is a rigid
  // rotation (no change at zero prestress): the numerical tangent is C acting on sym(dF), where
  // the contact operator's kt term also loads the skew part.
  Eigen::Matrix4d symmetrizer = Eigen::Matrix4d::Zero();
  for (int k = 0; k < 2; ++k)
    for (int l = 0; l < 2; ++l) {
      symmetrizer(2 * k + l, 2 * k + l) += 0.5;
      symmetrizer(2 * l + k, 2 * k + l) += 0.5;
    }
  const VeResponse r = numerical.evaluate(Eigen::Matrix2d::Identity(), true);
  ASSERT_TRUE(r.converged && r.has_tangent) << r.failure;
  EXPECT_LT((r.tangent - closed * symmetrizer).norm(), 1e-4 * closed.norm()) << r.tangent;
  EXPECT_LT((r.tangent * symmetrizer - A_contact * symmetrizer).norm(), 1e-4 * closed.norm());
}

/// A chain of three bonded disks spanning the periodic cell along x, stretched by F11.
/// Each bond carries fn = −kn·d·e (d = 2r), so σ11 = 3·kn·d²e(1+e)/A = kn·e/3 with A = 9d²(1+e),
/// until e reaches fnc/(kn·d).
VolumePoint chain(bool hold_ruptures = false) {
  const ContactParameters p = testing::table1();
  DynamicsSettings dynamics = testing::quasi_static();
  dynamics.hold_ruptures = hold_ruptures;
  Eigen::Matrix2d H = 6.0 * kRadius * Eigen::Matrix2d::Identity();
  VolumeElement ve = testing::disks(H, {{kRadius, 3 * kRadius, kRadius},
                                        {3 * kRadius, 3 * kRadius, kRadius},
                                        {5 * kRadius, 3 * kRadius, kRadius}});
  testing::bond_touching(ve, p);
  return VolumePoint(std::move(ve), p, dynamics, TangentSettings{});
}

TEST(BondedChain, TensionFollowsTheBondStiffnessThenBreaks) {
  const ContactParameters p = testing::table1();
  const double e_break = p.fnc / (p.kn * 2.0 * kRadius);
  VolumePoint point = chain();
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  F(0, 0) = 1.0 + 0.9 * e_break;
  const VeResponse below = point.evaluate(F, false);
  ASSERT_TRUE(below.converged) << below.failure;
  EXPECT_NEAR(below.cauchy(0, 0), p.kn * 0.9 * e_break / 3.0, 1e-6 * p.kn * e_break);
  EXPECT_EQ(below.broken_bonds, 0);
  F(0, 0) = 1.0 + 1.05 * e_break;
  const VeResponse beyond = point.evaluate(F, false);
  EXPECT_GE(beyond.broken_bonds, 1);
  EXPECT_NEAR(beyond.cauchy(0, 0), 0.0, 1e-6 * p.kn * e_break);
}

TEST(BondedChain, HeldRupturesBreakOnlyWhenTheMacroSideSaysSo) {
  const ContactParameters p = testing::table1();
  const double e_break = p.fnc / (p.kn * 2.0 * kRadius);
  VolumePoint point = chain(true);
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  F(0, 0) = 1.0 + 1.05 * e_break;
  // Held: the overloaded bonds stay intact and the chain answers elastically, σ11 = kn·e/3.
  const VeResponse held = point.evaluate(F, false);
  ASSERT_TRUE(held.converged) << held.failure;
  EXPECT_EQ(held.broken_bonds, 0);
  EXPECT_NEAR(held.cauchy(0, 0), p.kn * 1.05 * e_break / 3.0, 1e-6 * p.kn * e_break);
  EXPECT_NEAR(held.largest_rupture_index, 1.05, 1e-6);  // ζ = kn·2r·e/fnc of every bond
  // A rupture pass breaks the three equally loaded bonds; the trial at the same F then carries
  // nothing, and a second pass finds no bond left to break.
  EXPECT_EQ(point.break_overloaded_bonds(), 3);
  const VeResponse broken = point.evaluate(F, false);
  ASSERT_TRUE(broken.converged) << broken.failure;
  EXPECT_EQ(broken.broken_bonds, 3);
  EXPECT_NEAR(broken.cauchy(0, 0), 0.0, 1e-6 * p.kn * e_break);
  EXPECT_EQ(broken.largest_rupture_index, 0.0);  // no bond left intact
  EXPECT_EQ(point.break_overloaded_bonds(), 0);
  // A rollback forgets the step's ruptures; a commit keeps them in the committed state.
  point.rollback();
  EXPECT_EQ(point.evaluate(F, false).broken_bonds, 0);
  EXPECT_EQ(point.break_overloaded_bonds(), 3);
  EXPECT_EQ(point.evaluate(F, false).broken_bonds, 3);
  point.commit();
  EXPECT_EQ(point.committed().broken_bonds, 3);
  EXPECT_EQ(point.committed().bonded_count(), 0);
  EXPECT_EQ(point.step_rupture_count(), 0);
}

}  // namespace
}  // namespace csm::micro
