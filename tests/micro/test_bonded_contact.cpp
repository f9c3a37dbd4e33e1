// The bonded contact law on two disks in a periodic cell, driven kinematically: the grains'
// positions and spins are prescribed and the contact forces read back after every step.
#include "MicroTestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace csm::micro {
namespace {

using testing::kRadius;

constexpr double kDt = 1.0e-9;  // s; only products v·dt matter in kinematic driving

/// Two disks at overlap `overlap`, optionally bonded, with their contact-force evaluator.
struct DiskPair {
  DiskPair(const ContactParameters& p, double overlap, bool bonded)
      : ve(testing::two_disks(2.0 * kRadius - overlap)), forces(ve, p, 0.0) {
    if (bonded) forces.bond_touching(1.0e-6 * kRadius);
  }
  /// One step at spins (ω0, ω1): forces from the springs' increments over kDt.
  void step(double omega0, double omega1) {
    ve.grains.omega[0] = omega0;
    ve.grains.omega[1] = omega1;
    forces.compute(Eigen::Matrix2d::Zero(), kDt);
  }
  /// Pulls disk 1 away along x by du (m) and evaluates the forces.
  void pull(double du) {
    ve.grains.sx[1] += du / ve.cell(0, 0);
    ve.grains.vx[1] = du / kDt / ve.cell(0, 0);
    step(0.0, 0.0);
  }
  double normal_force() const { return forces.fx()[1]; }      // on disk 1, n = +x
  double tangential_force() const { return forces.fy()[1]; }  // on disk 1, t = +y
  VolumeElement ve;
  ContactForces forces;
};

class RuptureExponent : public ::testing::TestWithParam<double> {};

TEST_P(RuptureExponent, ShearBreaksWhereZetaReachesOneThenSlidesAtCoulomb) {
  const double nf = GetParam();
  const ContactParameters p = testing::table1(nf);
  const double fn = 0.5 * p.fnc;  // compression strengthens the bond: ζ = −0.5 + (ft/ftc)^nf
  DiskPair pair(p, fn / p.kn, true);
  const double dft = p.ftc / 400.0;                         // tangential force per step
  const double omega = dft / (2.0 * p.kt * kRadius * kDt);  // both spin alike: pure sliding
  const double ft_break = p.ftc * std::pow(1.5, 1.0 / nf);
  int k = 0;
  while (pair.ve.broken_bonds == 0 && k < 2000) {
    ++k;
    pair.step(omega, omega);
    if (pair.ve.broken_bonds == 0) {
      EXPECT_NEAR(pair.tangential_force(), k * dft, 1e-9 * p.ftc);
      EXPECT_NEAR(pair.normal_force(), fn, 1e-9 * fn);
      EXPECT_NEAR(pair.forces.torque()[0], -kRadius * k * dft, 1e-9 * kRadius * p.ftc);
    }
  }
  ASSERT_EQ(pair.ve.broken_bonds, 1);
  EXPECT_GT(k * dft, ft_break);
  EXPECT_LE((k - 1) * dft, ft_break);
  // Frictional from the breaking step on: |ft| = μ·fn while sliding continues.
  for (int extra = 0; extra < 5; ++extra) {
    EXPECT_NEAR(pair.tangential_force(), p.mu * fn, 1e-12 * fn);
    pair.step(omega, omega);
  }
  EXPECT_EQ(pair.ve.broken_bonds, 1);
}

TEST_P(RuptureExponent, RollingBreaksWhereZetaReachesOneThenHoldsTheRollingCap) {
  const double nf = GetParam();
  const ContactParameters p = testing::table1(nf);
  const double fn = 0.5 * p.fnc;
  DiskPair pair(p, fn / p.kn, true);
  const double dM = p.Mc / 400.0;
  const double omega = dM / (2.0 * p.kr * kDt);  // opposite spins: pure rolling, no sliding
  const double M_break = p.Mc * std::pow(1.5, 1.0 / nf);
  int k = 0;
  while (pair.ve.broken_bonds == 0 && k < 2000) {
    ++k;
    pair.step(-omega, omega);
    if (pair.ve.broken_bonds == 0) {
      EXPECT_NEAR(pair.forces.torque()[1], -k * dM, 1e-9 * p.Mc);
      EXPECT_NEAR(pair.tangential_force(), 0.0, 1e-9 * p.ftc);
    }
  }
  ASSERT_EQ(pair.ve.broken_bonds, 1);
  EXPECT_GT(k * dM, M_break);
  EXPECT_LE((k - 1) * dM, M_break);
  EXPECT_NEAR(pair.forces.torque()[1], -p.lr * fn, 1e-12 * p.lr * fn);
}

TEST_P(RuptureExponent, TensionThenShearBreaksAtTheCombinedCriterionAndLosesTheContact) {
  const double nf = GetParam();
  const ContactParameters p = testing::table1(nf);
  DiskPair pair(p, 0.0, true);
  const double du = 0.5 * p.fnc / p.kn / 50.0;
  for (int k = 1; k <= 50; ++k) pair.pull(du);
  EXPECT_NEAR(pair.normal_force(), -0.5 * p.fnc, 1e-9 * p.fnc);  // tension on disk 1
  ASSERT_EQ(pair.ve.broken_bonds, 0);
  pair.ve.grains.vx[1] = 0.0;
  const double dft = p.ftc / 400.0;
  const double omega = dft / (2.0 * p.kt * kRadius * kDt);
  const double ft_break = p.ftc * std::pow(0.5, 1.0 / nf);
  int k = 0;
  while (pair.ve.broken_bonds == 0 && k < 2000) {
    ++k;
    pair.step(omega, omega);
  }
  ASSERT_EQ(pair.ve.broken_bonds, 1);
  EXPECT_GT(k * dft, ft_break * (1.0 - 1e-9));
  EXPECT_LE((k - 1) * dft, ft_break * (1.0 + 1e-9));
  // A broken contact in tension carries nothing and is gone.
  EXPECT_EQ(pair.normal_force(), 0.0);
  EXPECT_EQ(pair.tangential_force(), 0.0);
  EXPECT_EQ(pair.forces.contact_count(), 0);
}

INSTANTIATE_TEST_SUITE_P(Exponents, RuptureExponent, ::testing::Values(1.0, 2.0));

TEST(BondedContact, PureTensionBreaksAtTheNormalStrength) {
  const ContactParameters p = testing::table1();
  DiskPair pair(p, 0.0, true);
  const double du = p.fnc / p.kn / 137.3;
  int k = 0;
  while (pair.ve.broken_bonds == 0 && k < 1000) {
    ++k;
    pair.pull(du);
    if (pair.ve.broken_bonds == 0) {
      EXPECT_NEAR(pair.normal_force(), -p.kn * k * du, 1e-9 * p.fnc);
    }
  }
  EXPECT_EQ(k, 138);  // first k with kn·k·du > fnc
  EXPECT_EQ(pair.normal_force(), 0.0);
}

TEST(BondedContact, BrokenBondNeverHealsAndCarriesNoTension) {
  const ContactParameters p = testing::table1();
  const double fn = 0.5 * p.fnc;
  DiskPair pair(p, fn / p.kn, true);
  const double omega = p.ftc / (20.0 * p.kt * kRadius * kDt);
  while (pair.ve.broken_bonds == 0) pair.step(omega, omega);
  pair.forces.store_contacts();
  ASSERT_EQ(pair.ve.contacts.size(), 1u);
  EXPECT_EQ(pair.ve.contacts.bonded[0], 0);
  // Back to rest and pulled beyond touching: no tension, contact lost, no bond re-forms.
  pair.ve.grains.omega.assign(2, 0.0);
  pair.pull(2.0 * fn / p.kn);
  EXPECT_EQ(pair.normal_force(), 0.0);
  pair.pull(-2.0 * fn / p.kn);  // pressed together again: a fresh frictional contact
  pair.forces.store_contacts();
  ASSERT_EQ(pair.ve.contacts.size(), 1u);
  EXPECT_EQ(pair.ve.contacts.bonded[0], 0);
  EXPECT_NEAR(pair.normal_force(), fn, 1e-9 * fn);
}

TEST(FrictionalContact, CoulombSlidingAtMuFn) {
  const ContactParameters p = testing::table1();
  const double fn = 0.3 * p.fnc;
  DiskPair pair(p, fn / p.kn, false);
  const double dft = p.ftc / 1000.0;
  const double omega = dft / (2.0 * p.kt * kRadius * kDt);
  for (int k = 1; k <= 200; ++k) {
    pair.step(omega, omega);
    EXPECT_NEAR(pair.tangential_force(), std::min(k * dft, p.mu * fn), 1e-9 * fn) << k;
  }
  // Reversal unloads elastically from the cap.
  pair.step(-omega, -omega);
  EXPECT_NEAR(pair.tangential_force(), p.mu * fn - dft, 1e-9 * fn);
}

TEST(FrictionalContact, RollingMomentCappedAtLeverTimesFn) {
  const ContactParameters p = testing::table1();
  const double fn = 0.3 * p.fnc;
  DiskPair pair(p, fn / p.kn, false);
  const double dM = p.lr * fn / 37.0;
  const double omega = dM / (2.0 * p.kr * kDt);
  for (int k = 1; k <= 60; ++k) {
    pair.step(omega, -omega);
    EXPECT_NEAR(pair.forces.torque()[1], std::min(k * dM, p.lr * fn), 1e-9 * p.lr * fn) << k;
  }
}

TEST(FrictionalContact, UnbondedContactIsLostAtSeparation) {
  const ContactParameters p = testing::table1();
  DiskPair pair(p, 1.0e-3 * kRadius, false);
  pair.step(0.0, 0.0);
  EXPECT_EQ(pair.forces.contact_count(), 1);
  pair.pull(2.0e-3 * kRadius);
  EXPECT_EQ(pair.forces.contact_count(), 0);
  EXPECT_EQ(pair.normal_force(), 0.0);
}

TEST(ContactParameters, FromDimensionlessFollowsTheDocumentedConversion) {
  const auto p = ContactParameters::from_dimensionless(750, 2.0, 0.5, 6, 4, 0.1, 2, 7e6, 1e-4);
  EXPECT_DOUBLE_EQ(p.kn, 750 * 7e6);
  EXPECT_DOUBLE_EQ(p.kt, 750 * 7e6 / 2.0);
  EXPECT_DOUBLE_EQ(p.fnc, 6 * 7e6 * 1e-4);
  EXPECT_DOUBLE_EQ(p.ftc, 4 * 7e6 * 1e-4);
  EXPECT_DOUBLE_EQ(p.lr, 0.1 * 0.5 * 1e-4);
  EXPECT_DOUBLE_EQ(p.Mc, p.fnc * p.lr);
  EXPECT_DOUBLE_EQ(p.kr, p.kn * p.lr * p.lr);
  EXPECT_THROW(ContactParameters::from_dimensionless(750, 1, 0.5, 6, 6, 0.1, 2, -1, 1e-4),
               std::invalid_argument);
}

}  // namespace
}  // namespace csm::micro
