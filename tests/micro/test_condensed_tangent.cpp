// The condensed (consistent) VE tangent against closed forms and differences of the relaxed VE.
// Over 250 lines on purpose: the closed-form honeycomb and the difference checks share the
// fixtures above the tests, and each test reads against them.
#include "MicroTestSupport.hpp"
#include "micro/CondensedTangent.hpp"
#include "micro/ContactForces.hpp"
#include "micro/ContactLinearisation.hpp"
#include "micro/ContactTangent.hpp"
#include "micro/GrainStiffness.hpp"
#include "micro/Preparation.hpp"
#include "micro/QuasiStaticDriver.hpp"
#include "micro/VolumePoint.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace csm::micro {
namespace {

using testing::kRadius;

Eigen::Matrix2d unit(int k) {
  Eigen::Matrix2d E = Eigen::Matrix2d::Zero();
  E(k / 2, k % 2) = 1.0;
  return E;
}

Eigen::Vector4d flat(const Eigen::Matrix2d& m) { return {m(0, 0), m(0, 1), m(1, 0), m(1, 1)}; }

Eigen::Matrix2d rotation(double phi) {
  Eigen::Matrix2d R;
  R << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
  return R;
}

/// The honeycomb lattice of touching equal disks (bond length d = 2r) as a k × k supercell of its
/// rhombic primitive cell a₁ = d(−√3/2, 3/2), a₂ = d(√3/2, 3/2), two grains per cell: A, and B
/// at A + d·n₁. The bonds from A point along n₁ = (0, 1), n₂ = (√3/2, −½), n₃ = (−√3/2, −½).
VolumeElement honeycomb(int k) {
  const double d = 2.0 * kRadius, s3 = std::sqrt(3.0);
  const Eigen::Vector2d a1(-0.5 * s3 * d, 1.5 * d), a2(0.5 * s3 * d, 1.5 * d);
  Eigen::Matrix2d H;
  H.col(0) = k * a2;  // (a₂, a₁): a right-handed cell, det H > 0
  H.col(1) = k * a1;
  std::vector<Eigen::Vector3d> xyr;
  for (int m = 0; m < k; ++m)
    for (int n = 0; n < k; ++n) {
      const Eigen::Vector2d A = (m + 0.25) * a1 + (n + 0.25) * a2;
      xyr.emplace_back(A.x(), A.y(), kRadius);
      xyr.emplace_back(A.x(), A.y() + d, kRadius);
    }
  return testing::disks(H, xyr);
}

/// Relaxed moduli of the unstressed honeycomb, in closed form. Under a small displacement
/// gradient G (ε its symmetric part, Ω its spin) sublattice B moves by an inner displacement u
/// relative to the affine field, and each grain turns with the cell (the fluctuation rotations
/// vanish: Σ_k t_k·ε·n_k = 0 for a symmetric ε over three bonds 120° apart). Bond k then
/// stretches by a_k = n_k·(d ε n_k + u) and slips by s_k = t_k·(d ε n_k + u), the force on B is
/// f_k = −kn a_k n_k − kt s_k t_k, and B's balance Σ_k f_k = 0 with Σ_k n_k n_kᵀ = Σ_k t_k t_kᵀ =
/// 3I/2 gives
///   u = −(2d/3) Σ_k (kn (n_k·ε n_k) n_k + kt (t_k·ε n_k) t_k) / (kn + kt).
/// The stress is σ = −(1/A_c) Σ_k f_k ⊗ d n_k with A_c = (3√3/2) d², and at zero stress
/// A = ∂P/∂F = ∂σ/∂G. The affine answer (u = 0) is the contact operator's on sym(G).
Eigen::Matrix4d honeycomb_moduli(const ContactParameters& p) {
  const double d = 2.0 * kRadius, s3 = std::sqrt(3.0), area = 1.5 * s3 * d * d;
  const std::array<Eigen::Vector2d, 3> normals{
      Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(0.5 * s3, -0.5), Eigen::Vector2d(-0.5 * s3, -0.5)};
  Eigen::Matrix4d A;
  for (int col = 0; col < 4; ++col) {
    const Eigen::Matrix2d G = unit(col), eps = 0.5 * (G + G.transpose());
    Eigen::Vector2d u = Eigen::Vector2d::Zero();
    for (const auto& n : normals) {
      const Eigen::Vector2d t(-n.y(), n.x());
      u += p.kn * n.dot(eps * n) * n + p.kt * t.dot(eps * n) * t;
    }
    u *= -2.0 * d / 3.0 / (p.kn + p.kt);
    Eigen::Matrix2d sigma = Eigen::Matrix2d::Zero();
    for (const auto& n : normals) {
      const Eigen::Vector2d t(-n.y(), n.x()), dl = d * eps * n + u;
      const Eigen::Vector2d f = -p.kn * n.dot(dl) * n - p.kt * t.dot(dl) * t;
      sigma -= f * (d * n).transpose() / area;
    }
    A.col(col) = flat(sigma);
  }
  return A;
}

/// The force on j and the torques on i and j of one contact after one ContactForces step that
/// moves grain j by dl and turns the grains by dθ_i, dθ_j (κ), from the state of `ve`.
Eigen::Vector4d stepped_response(VolumeElement ve, const ContactParameters& p,
                                 const Eigen::Vector4d& kappa) {
  const Eigen::Vector2d ds = ve.cell.inverse() * kappa.head<2>();
  ve.grains.sx[1] += ds.x();
  ve.grains.sy[1] += ds.y();
  ve.grains.vx[1] = ds.x();  // over dt = 1
  ve.grains.vy[1] = ds.y();
  ve.grains.omega[0] = kappa(2);
  ve.grains.omega[1] = kappa(3);
  ContactForces forces(ve, p, 0.0);
  forces.compute(Eigen::Matrix2d::Zero(), 1.0);
  return {forces.fx()[1], forces.fy()[1], forces.torque()[0], forces.torque()[1]};
}

/// C of ContactLinearisation against central differences of one DEM step around the motion
/// `carrier` (which keeps a sliding contact sliding on both sides), column by column.
double response_misfit(const VolumeElement& ve, const ContactParameters& p,
                       const Eigen::Vector4d& carrier) {
  const std::vector<LinearisedContact> c = linearise_contacts(ve, p);
  double worst = 0.0;
  for (int m = 0; m < 4; ++m) {
    const double h = m < 2 ? 1e-9 * kRadius : 1e-9;
    Eigen::Vector4d step = Eigen::Vector4d::Zero();
    step(m) = h;
    const Eigen::Vector4d column =
        (stepped_response(ve, p, carrier + step) - stepped_response(ve, p, carrier - step)) /
        (2.0 * h);
    worst = std::max(worst, (column - c[0].response.col(m)).norm() / column.norm());
  }
  return worst;
}

TEST(ContactLinearisation, IsTheDerivativeOfTheDemContactLawInEveryStatus) {
  const ContactParameters p = testing::table1();
  const double d = 1.9 * kRadius, fn = p.kn * 0.1 * kRadius;
  struct Case {
    const char* name;
    bool bonded;
    double ft, M;
    ContactStatus status;
    bool capped;
  };
  const Case cases[] = {
      {"bonded", true, 0.4 * p.ftc, -0.3 * p.Mc, ContactStatus::bonded, false},
      {"sticking", false, -0.3 * p.mu * fn, 0.3 * p.lr * fn, ContactStatus::sticking, false},
      {"sliding on both caps", false, p.mu * fn, p.lr * fn, ContactStatus::sliding, true}};
  for (const Case& k : cases) {
    VolumeElement ve = testing::two_disks(d);
    ve.grains.sy[1] += 0.3 * kRadius / ve.cell(1, 1);  // a tilted contact: n has both components
    const double tilted = (ve.cell * Eigen::Vector2d(ve.grains.sx[1] - ve.grains.sx[0],
                                                     ve.grains.sy[1] - ve.grains.sy[0]))
                              .norm();
    const double k_fn = p.kn * (2 * kRadius - tilted);
    ve.contacts.push_back(0, 1, k.bonded, k.ft * k_fn / fn, k.M * k_fn / fn);
    const std::vector<LinearisedContact> c = linearise_contacts(ve, p);
    ASSERT_EQ(c[0].status, k.status) << k.name;
    ASSERT_EQ(c[0].rolling_capped, k.capped) << k.name;
    // Turning grain i by s/r_i slips the contact by −s and unloads the rolling spring's j side:
    // ft and M grow, so a contact on its caps keeps sliding on both of them.
    Eigen::Vector4d carrier = Eigen::Vector4d::Zero();
    if (k.capped) carrier(2) = 1e-7;
    const double misfit = response_misfit(ve, p, carrier);
    std::printf("%s: C against one DEM step, worst column %.3g\n", k.name, misfit);
    EXPECT_LT(misfit, 1e-5) << k.name;
  }
}

/// A linearised contact between grains i and j with the given status (only the graph matters).
LinearisedContact graph_edge(int i, int j, ContactStatus status) {
  LinearisedContact c;
  c.i = i;
  c.j = j;
  c.status = status;
  return c;
}

TEST(GrainStiffness, RattlersGoRepeatedlyAndFloatingClustersGoWhole) {
  using S = ContactStatus;
  // A triangle 0-1-2 carries the load; grain 3 touches it once (a rattler), grain 4 touches only
  // 3 (a rattler once 3 is gone); 5-6-7 is a bonded chain floating in a pore; 8 is bonded to 0.
  std::vector<LinearisedContact> contacts{
      graph_edge(0, 1, S::sticking), graph_edge(1, 2, S::sliding),  graph_edge(0, 2, S::sticking),
      graph_edge(2, 3, S::sticking), graph_edge(3, 4, S::sticking), graph_edge(5, 6, S::bonded),
      graph_edge(6, 7, S::bonded),   graph_edge(0, 8, S::bonded)};
  EXPECT_EQ(exclude_rattlers(contacts, 9), 2);
  EXPECT_EQ(exclude_floating_clusters(contacts, 9), 3);
  const std::vector<S> expected{S::sticking, S::sliding, S::sticking, S::open,
                                S::open,     S::open,    S::open,     S::bonded};
  for (std::size_t k = 0; k < contacts.size(); ++k)
    EXPECT_EQ(contacts[k].status, expected[k]) << "contact " << k;
}

TEST(CondensedTangent, HoneycombGivesTheRelaxedClosedFormAndTheContactOperatorDoesNot) {
  // kn ≠ kt: with kn = kt each bond is an isotropic spring, Σ_k ε·n_k = 0, and B does not move.
  const ContactParameters p = ContactParameters::from_dimensionless(750.0, 2.0, 0.5, 6.0, 6.0, 0.1,
                                                                    2.0, testing::kSigma0, kRadius);
  VolumeElement ve = honeycomb(3);
  testing::bond_touching(ve, p);
  ASSERT_EQ(ve.contacts.size(), 27u);
  ASSERT_EQ(ve.bonded_count(), 27);
  const Eigen::Matrix4d closed = honeycomb_moduli(p);
  const auto A = condensed_tangent(ve, p);
  ASSERT_TRUE(A.has_value());
  EXPECT_LT((*A - closed).norm(), 1e-10 * closed.norm()) << *A << "\nexpected\n" << closed;
  // The inner displacement softens the shear, which the affine contact operator misses.
  const Eigen::Matrix4d contact = contact_tangent(ve, p);
  const Eigen::Vector4d shear = flat(unit(1) + unit(2));
  std::printf("honeycomb: shear modulus relaxed %.6g, affine (contact) %.6g Pa\n",
              0.5 * (closed * shear)(1), 0.5 * (contact * shear)(1));
  EXPECT_GT((contact * shear - closed * shear).norm(), 0.1 * (closed * shear).norm());
}

/// Tight quasi-static dynamics: the relaxation error of a DEM answer well below the stress
/// change of a perturbation h = 1e-5 (about 2e-3 of σ per 1e-5 of strain).
DynamicsSettings tight_hold() {
  DynamicsSettings s = testing::quasi_static();
  s.stress_tolerance = 1.0e-11;
  s.force_tolerance = 1.0e-9;
  s.max_steps = 2000000;
  return s;
}

/// `ve` driven to F and relaxed under `dynamics`.
VolumeElement relaxed_at(VolumeElement ve, const Eigen::Matrix2d& F, const ContactParameters& p,
                         const DynamicsSettings& dynamics) {
  const VeResponse r = drive_to(ve, F, p, dynamics);
  EXPECT_TRUE(r.converged) << r.failure;
  return ve;
}

/// Central differences of the relaxed VE's P at its F, each perturbation ±h of one component
/// driven from `ve` under `dynamics`; fails the test if a bond breaks or a contact comes or goes.
Eigen::Matrix4d central_differences(const VolumeElement& ve, const ContactParameters& p,
                                    const DynamicsSettings& dynamics, double h) {
  const Eigen::Matrix2d F = ve.deformation_gradient();
  Eigen::Matrix4d A;
  for (int k = 0; k < 4; ++k) {
    std::array<Eigen::Matrix2d, 2> P;
    for (int side = 0; side < 2; ++side) {
      VolumeElement copy = ve;
      const VeResponse r = drive_to(copy, F + (side ? -h : h) * unit(k), p, dynamics);
      EXPECT_TRUE(r.converged) << r.failure;
      EXPECT_EQ(copy.broken_bonds, ve.broken_bonds);
      EXPECT_EQ(copy.contacts.size(), ve.contacts.size());
      P[side] = r.piola;
    }
    A.col(k) = flat(P[0] - P[1]) / (2.0 * h);
  }
  return A;
}

TEST(CondensedTangent, MatchesCentralDifferencesOfTheRelaxedVeAtFrozenStatus) {
  const ContactParameters p = testing::table1();
  const DynamicsSettings hold = tight_hold();
  const VolumeElement ve = relaxed_at(testing::prepared_ve(), Eigen::Matrix2d::Identity(), p, hold);
  ASSERT_EQ(ve.bonded_count(), static_cast<std::int64_t>(ve.contacts.size()));
  const auto A = condensed_tangent(ve, p);
  ASSERT_TRUE(A.has_value());
  const Eigen::Matrix4d reference = central_differences(ve, p, hold, 1e-5);
  const double misfit = (*A - reference).cwiseAbs().maxCoeff() / reference.norm();
  const double contact =
      (contact_tangent(ve, p) - reference).cwiseAbs().maxCoeff() / reference.norm();
  std::printf(
      "100-grain bonded VE at 7 MPa: condensed vs central differences %.3g of |A|, "
      "contact operator %.3g\n",
      misfit, contact);
  EXPECT_LT(misfit, 1e-4) << *A << "\nreference\n" << reference;
  EXPECT_GT(contact, 0.1);
}

/// ‖A:(W·F) − W·P‖/‖P‖ for the unit spin W = e₁⊗e₂ − e₂⊗e₁: the linearised P(QF) = Q·P(F).
double spin_misfit(const Eigen::Matrix4d& A, const VolumeElement& ve, const Eigen::Matrix2d& P) {
  Eigen::Matrix2d W;
  W << 0.0, 1.0, -1.0, 0.0;
  return (A * flat(W * ve.deformation_gradient()) - flat(W * P)).norm() / P.norm();
}

TEST(CondensedTangent, KeptPivotsGiveTheFreshTangentOfTheNextStateOfThePattern) {
  const ContactParameters p = testing::table1();
  const DynamicsSettings hold = testing::quasi_static();
  const VolumeElement rest =
      relaxed_at(testing::prepared_ve(), Eigen::Matrix2d::Identity(), p, hold);
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  F(1, 1) -= 1e-5;
  const VolumeElement pressed = relaxed_at(rest, F, p, hold);
  ASSERT_EQ(pressed.contacts.size(), rest.contacts.size());
  GrainLu factors;
  ASSERT_TRUE(condensed_tangent(rest, p, &factors).has_value());
  EXPECT_FALSE(factors.reused());
  const auto kept = condensed_tangent(pressed, p, &factors);
  ASSERT_TRUE(kept.has_value());
  EXPECT_TRUE(factors.reused());
  const auto fresh = condensed_tangent(pressed, p);
  ASSERT_TRUE(fresh.has_value());
  EXPECT_LT((*kept - *fresh).norm(), 1e-12 * fresh->norm());
  factors.clear();
  ASSERT_TRUE(condensed_tangent(pressed, p, &factors).has_value());
  EXPECT_FALSE(factors.reused());
}

TEST(CondensedTangent, IsObjectiveAtRestAndAfterShearWhereTheContactOperatorIsNot) {
  const ContactParameters p = testing::table1();
  const DynamicsSettings hold = testing::quasi_static();
  Eigen::Matrix2d shear = Eigen::Matrix2d::Identity();
  shear(0, 1) = 0.02;
  for (const Eigen::Matrix2d& F : {Eigen::Matrix2d(Eigen::Matrix2d::Identity()), shear}) {
    VolumeElement ve = testing::prepared_ve();
    const VeResponse r = drive_to(ve, F, p, hold);
    ASSERT_TRUE(r.converged) << r.failure;
    const auto A = condensed_tangent(ve, p);
    ASSERT_TRUE(A.has_value());
    const double condensed = spin_misfit(*A, ve, r.piola);
    const double contact = spin_misfit(contact_tangent(ve, p), ve, r.piola);
    std::printf("F12 = %.2f (%lld bonds broken): |A:(WF) - WP|/|P| condensed %.3g, contact %.3g\n",
                F(0, 1), static_cast<long long>(ve.broken_bonds), condensed, contact);
    EXPECT_LT(condensed, 1e-2);
    EXPECT_GT(contact, 1e-2);
    // The VE itself: P(QF) = Q·P(F) at Q = 30°.
    VolumeElement turned = ve;
    const Eigen::Matrix2d Q = rotation(M_PI / 6.0);
    const VeResponse rq = drive_to(turned, Q * F, p, hold);
    ASSERT_TRUE(rq.converged) << rq.failure;
    EXPECT_LT((rq.piola - Q * r.piola).norm(), 1e-6 * r.piola.norm());
  }
}

/// The prepared VE of the paper scene fbs02-compression.yaml: 400 grains, seed 1, Table 1 as
/// calibrated there (normal strength 3, shear strength 12, rolling lever 2), at 7 MPa.
struct PaperVolume {
  ContactParameters contact = ContactParameters::from_dimensionless(750.0, 1.0, 0.5, 3.0, 12.0, 2.0,
                                                                    2.0, testing::kSigma0, 1.3e-4);
  VolumeElement ve =
      prepare_volume_element(PackingSettings{}, PreparationSettings{}, contact, DynamicsSettings{});
};

TEST(CondensedTangent, MatchesPlainCentralDifferencesOnThePreparedPaperVe) {
  const PaperVolume paper;
  ASSERT_EQ(paper.ve.grain_count(), 400u);
  ASSERT_EQ(paper.ve.bonded_count(), static_cast<std::int64_t>(paper.ve.contacts.size()));
  DynamicsSettings hold;
  hold.stress_tolerance = 1.0e-8;
  hold.force_tolerance = 1.0e-7;
  hold.max_steps = 2000000;
  TangentSettings central;
  central.kind = TangentKind::numerical;
  central.scheme = DifferenceScheme::central;
  central.perturbation = 1.0e-5;
  VolumePoint numerical(paper.ve, paper.contact, hold, central);
  const VeResponse reference = numerical.evaluate(Eigen::Matrix2d::Identity(), true);
  ASSERT_TRUE(reference.converged && reference.has_tangent) << reference.failure;
  const VolumeElement& relaxed = *numerical.trial();
  const auto A = condensed_tangent(relaxed, paper.contact);
  ASSERT_TRUE(A.has_value());
  const double misfit = (*A - reference.tangent).cwiseAbs().maxCoeff() / reference.tangent.norm();
  std::printf(
      "paper VE (%zu contacts, all bonded): condensed vs central differences %.3g of |A|, "
      "A2222 %.4g against %.4g GPa\n",
      relaxed.contacts.size(), misfit, (*A)(3, 3) * 1e-9, reference.tangent(3, 3) * 1e-9);
  EXPECT_LT(misfit, 1e-2) << *A << "\nreference\n" << reference.tangent;
}

}  // namespace
}  // namespace csm::micro
