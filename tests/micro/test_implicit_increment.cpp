// The implicit VE increment against closed forms, the analytic Coulomb limit, the dynamic
// relaxation, and its fallback.
#include "MicroTestSupport.hpp"
#include "micro/GrainLu.hpp"
#include "micro/ImplicitIncrement.hpp"
#include "micro/QuasiStaticDriver.hpp"
#include "micro/VolumePoint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace csm::micro {
namespace {

using testing::kRadius;

double angle_between(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  return std::atan2(from.x() * to.y() - from.y() * to.x(), from.dot(to));
}

/// Tight implicit settings: equilibrium to 1e-10 of the contact forces.
DynamicsSettings tight_implicit() {
  DynamicsSettings s = testing::quasi_static();
  s.solver = VeSolver::implicit;
  s.force_tolerance = 1.0e-10;
  s.stress_tolerance = 1.0e-10;
  return s;
}

// The bonded hexagonal lattice under simple shear: a Bravais lattice, so every grain sits at a
// centre of inversion and stays at its affine position, and all grains turn alike. With the
// three bond directions k turning by Δα_k and the grains by θ (fluctuation) plus the cell's φ,
// the springs carry ft_k = −kt·2r·(Δα_k − θ − φ); the torque balance Σ_k ft_k = 0 gives
// θ + φ = mean Δα_k, and fn_k = kn(2r − d_k), σ = −(N/A) Σ_k f_k ⊗ l_k.
TEST(ImplicitIncrement, BondedLatticeGivesTheClosedFormGrainsAndStressInOneSolve) {
  const ContactParameters p = testing::table1();
  VolumeElement ve = testing::hexagonal_lattice(4, 2);
  testing::bond_touching(ve, p);
  ASSERT_EQ(ve.contacts.size(), 3 * ve.grain_count());
  const VolumeElement start = ve;
  const double gamma = 2.0e-3;
  Eigen::Matrix2d F;
  F << 1.0, gamma, 0.0, 1.0;
  DynamicsSettings s = tight_implicit();
  s.implicit_substep = 1.0;  // the whole increment in one sub-increment
  GrainLu lu;
  const VeResponse r = implicit_increment(ve, F, p, s, lu);
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_EQ(r.path, SolverPath::implicit);
  // One solve: the grains' rotations are linear in the residual, so the first correction
  // balances the lattice to rounding; the second only shows that the stress has settled.
  EXPECT_EQ(r.implicit_iterations, 2);

  const double d = 2.0 * kRadius, pi = std::acos(-1.0);
  const double phi = std::atan2(F(1, 0) - F(0, 1), F(0, 0) + F(1, 1));
  Eigen::Vector2d L[3], l[3];
  double turned[3], mean_turn = 0.0;
  for (int k = 0; k < 3; ++k) {
    L[k] = d * Eigen::Vector2d(std::cos(k * pi / 3), std::sin(k * pi / 3));
    l[k] = F * L[k];
    turned[k] = angle_between(L[k], l[k]);
    mean_turn += turned[k] / 3.0;
  }
  Eigen::Matrix2d sigma = Eigen::Matrix2d::Zero();
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d n = l[k].normalized(), t(-n.y(), n.x());
    const double fn = p.kn * (d - l[k].norm()), ft = -p.kt * d * (turned[k] - mean_turn);
    sigma -= (fn * n + ft * t) * l[k].transpose();
  }
  sigma *= static_cast<double>(ve.grain_count()) / ve.area();
  double worst_position = 0.0, worst_rotation = 0.0;
  for (std::size_t g = 0; g < ve.grain_count(); ++g) {
    worst_position = std::max({worst_position, std::fabs(ve.grains.sx[g] - start.grains.sx[g]),
                               std::fabs(ve.grains.sy[g] - start.grains.sy[g])});
    worst_rotation = std::max(worst_rotation, std::fabs(ve.grains.theta[g] - (mean_turn - phi)));
  }
  std::printf(
      "hexagonal lattice, shear %.0e: theta %.6e (closed form %.6e), sigma12 %.8e Pa "
      "(closed form %.8e), %lld corrections\n",
      gamma, ve.grains.theta[0], mean_turn - phi, r.cauchy(0, 1), sigma(0, 1),
      static_cast<long long>(r.implicit_iterations));
  EXPECT_LT(worst_position, 1e-13);  // reduced coordinates: affine
  EXPECT_LT(worst_rotation, 1e-12 * std::fabs(mean_turn - phi) + 1e-16);
  EXPECT_LT((r.cauchy - sigma).norm(), 1e-9 * sigma.norm()) << r.cauchy << "\n" << sigma;
  EXPECT_LT(r.unbalanced_force_ratio, 1e-10);
}

// A square lattice of frictional disks, compressed by δ and sheared by γ = F12. Bonds along y
// turn by Δα ≈ −γ, those along x not; the torque balance keeps ft_x = −ft_y, so the springs
// carry kt·r·Δα each until the y contacts (stretched by the shear, fn_y < fn_x) reach Coulomb,
// at γ ≈ μ·kn·δ/(kt·r) = 1e-3. Driven to 3e-3 the y contacts slide at ft_y = μ·kn(2r − d_y) and
// the x contacts stick at ft_x = −ft_y.
TEST(ImplicitIncrement, FrictionalLatticePastCoulombSlidesAtTheAnalyticForce) {
  const ContactParameters p = testing::table1();
  const int side = 3;
  const double d0 = 2.0 * kRadius * (1.0 - 1.0e-3);
  std::vector<Eigen::Vector3d> xyr;
  for (int a = 0; a < side; ++a)
    for (int b = 0; b < side; ++b) xyr.emplace_back((a + 0.5) * d0, (b + 0.5) * d0, kRadius);
  VolumeElement ve = testing::disks(side * d0 * Eigen::Matrix2d::Identity(), xyr);
  measure(ve, p);  // the 2·9 contacts, unbonded, springs unloaded
  const double gamma = 3.0e-3;
  Eigen::Matrix2d F;
  F << 1.0, gamma, 0.0, 1.0;
  DynamicsSettings s = tight_implicit();
  s.implicit_substep = 2.5e-4;
  GrainLu lu;
  const VeResponse r = implicit_increment(ve, F, p, s, lu);
  ASSERT_TRUE(r.converged) << r.failure;
  ASSERT_EQ(ve.contacts.size(), 2u * side * side);

  const Eigen::Vector2d ly = F * Eigen::Vector2d(0.0, d0), lx = F * Eigen::Vector2d(d0, 0.0);
  const double fn_y = p.kn * (2.0 * kRadius - ly.norm()), fn_x = p.kn * (2.0 * kRadius - d0);
  // The y bonds turn clockwise (Δα < 0): the spring force on j opposes it, ft_y > 0.
  const double ft_y = p.mu * fn_y, ft_x = -ft_y;
  const auto force = [](const Eigen::Vector2d& l, double fn, double ft) {
    const Eigen::Vector2d n = l.normalized(), t(-n.y(), n.x());
    return Eigen::Vector2d(fn * n + ft * t);
  };
  const Eigen::Matrix2d sigma =
      -(force(lx, fn_x, ft_x) * lx.transpose() + force(ly, fn_y, ft_y) * ly.transpose()) *
      static_cast<double>(side * side) / ve.area();
  double worst_y = 0.0, worst_x = 0.0;
  for (std::size_t c = 0; c < ve.contacts.size(); ++c) {
    const auto i = static_cast<std::size_t>(ve.contacts.i[c]),
               j = static_cast<std::size_t>(ve.contacts.j[c]);
    const Eigen::Vector2d l = ve.branch(i, j);
    const bool along_y = std::fabs(l.y()) > std::fabs(l.x());
    const double ft = ve.contacts.ft[c];  // the same for (i, j) and (j, i): n and t both turn
    (along_y ? worst_y : worst_x) =
        std::max(along_y ? worst_y : worst_x, std::fabs(ft - (along_y ? ft_y : ft_x)));
  }
  std::printf(
      "square lattice past Coulomb: ft_y %.6f N/m (mu fn_y %.6f), sigma12 %.6e Pa "
      "(analytic %.6e), %lld corrections\n",
      ve.contacts.ft[1], ft_y, r.cauchy(0, 1), sigma(0, 1),
      static_cast<long long>(r.implicit_iterations));
  EXPECT_LT(worst_y, 1e-9 * ft_y);
  EXPECT_LT(worst_x, 1e-9 * ft_y);
  EXPECT_LT((r.cauchy - sigma).norm(), 1e-8 * sigma.norm()) << r.cauchy << "\n" << sigma;
}

// An elastic increment of the bonded 100-grain VE (no bond near rupture, contacts bonded): the
// implicit answer and the tightly held dynamic one agree to the hold's tolerance.
TEST(ImplicitIncrement, AgreesWithTheDynamicRelaxationOnAnElasticIncrement) {
  const ContactParameters p = testing::table1();
  DynamicsSettings dynamic = testing::quasi_static();
  dynamic.stress_tolerance = 1.0e-9;
  dynamic.force_tolerance = 1.0e-8;
  dynamic.max_steps = 2000000;
  DynamicsSettings implicit = tight_implicit();
  implicit.force_tolerance = 1.0e-9;
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  F(1, 1) = 1.0 - 2.0e-4;
  F(0, 1) = 1.0e-4;
  VolumeElement by_dem = testing::prepared_ve(), by_newton = testing::prepared_ve();
  const VeResponse d = drive_to(by_dem, F, p, dynamic);
  GrainLu lu;
  const VeResponse n = implicit_increment(by_newton, F, p, implicit, lu);
  ASSERT_TRUE(d.converged) << d.failure;
  ASSERT_TRUE(n.converged) << n.failure;
  VolumeElement rest = testing::prepared_ve();
  const double change = (d.cauchy - measure(rest, p).cauchy).norm();
  const double misfit = (n.cauchy - d.cauchy).norm();
  std::printf(
      "100-grain VE, elastic increment: |sigma_implicit - sigma_dynamic| = %.3g of the "
      "stress change (%lld DEM steps, %lld corrections)\n",
      misfit / change, static_cast<long long>(d.dem_steps),
      static_cast<long long>(n.implicit_iterations));
  EXPECT_EQ(n.broken_bonds, d.broken_bonds);
  EXPECT_LT(misfit, 1e-4 * change);
}

// A compression of 3 % in one evaluation breaks bonds in a cascade (rupture passes within
// the sub-increments, ruptures not held): with a budget of 8 corrections per sub-increment the
// implicit increment gives up, and auto falls back on the dynamic relaxation from the same
// start, whose answer is the dynamic solver's, bit for bit, and in equilibrium.
TEST(ImplicitIncrement, CascadeFallsBackOnTheDynamicRelaxationFromTheSameStart) {
  const ContactParameters p = testing::table1();
  DynamicsSettings automatic = testing::quasi_static();
  automatic.force_tolerance = 1.0e-4;
  automatic.stress_tolerance = 1.0e-5;
  automatic.solver = VeSolver::automatic;
  automatic.implicit_max_iterations = 8;
  automatic.implicit_substep = 5.0e-3;
  DynamicsSettings dynamic = automatic;
  dynamic.solver = VeSolver::dynamic;
  TangentSettings tangent;
  tangent.kind = TangentKind::condensed;
  VolumePoint by_auto(testing::prepared_ve(), p, automatic, tangent);
  VolumePoint by_dem(testing::prepared_ve(), p, dynamic, tangent);
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  F(1, 1) = 0.97;
  const VeResponse a = by_auto.evaluate(F, false);
  const VeResponse d = by_dem.evaluate(F, false);
  ASSERT_TRUE(a.converged) << a.failure;
  std::printf(
      "cascade: %lld bonds broken, %lld implicit corrections, then %lld DEM steps; "
      "unbalanced force ratio %.2e\n",
      static_cast<long long>(a.broken_bonds), static_cast<long long>(a.implicit_iterations),
      static_cast<long long>(a.dem_steps), a.unbalanced_force_ratio);
  EXPECT_EQ(a.path, SolverPath::fallback);
  EXPECT_EQ(d.path, SolverPath::dynamic);
  EXPECT_GT(a.implicit_iterations, 0);
  EXPECT_GT(a.broken_bonds, 10);
  EXPECT_EQ(a.dem_steps, d.dem_steps);
  EXPECT_EQ(a.broken_bonds, d.broken_bonds);
  EXPECT_EQ(a.cauchy, d.cauchy);
  EXPECT_LT(a.unbalanced_force_ratio, automatic.force_tolerance);
}

}  // namespace
}  // namespace csm::micro
