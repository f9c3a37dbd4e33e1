// The explicit scheme (macro/ExplicitDynamics.hpp, macro/LumpedMass.hpp) on linear-elastic
// specimens: the HRZ lumping, the stable step against the assembled mesh's, the wave of a
// velocity step against its closed form, and the energy balance.
#include "macro/AnalyticalPoints.hpp"
#include "macro/BiaxialTest.hpp"
#include "macro/ExplicitDynamics.hpp"
#include "macro/LinearElasticPoints.hpp"
#include "macro/LumpedMass.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace csm::macro {
namespace {

/// Calls `f` with every row's snapshot.
class RowProbe : public BiaxialObserver {
 public:
  explicit RowProbe(std::function<void(const StepSnapshot&)> f) : f_(std::move(f)) {}
  void on_step(const StepSnapshot& s) override { f_(s); }

 private:
  std::function<void(const StepSnapshot&)> f_;
};

BiaxialSettings bar(int ny, double confining) {
  BiaxialSettings s;
  s.width = 0.002;
  s.height = 0.02;
  s.nx = 1;
  s.ny = ny;
  s.confining_pressure = confining;
  return s;
}

TEST(LumpedMass, HrzGivesARectangleThreeAndSixteenSeventySixths) {
  NodalCoordinates X;
  X << 0, 0, 2, 0, 2, 1, 0, 1, 1, 0, 2, 0.5, 1, 1, 0, 0.5;
  const auto w = hrz_weights(X);
  for (int a = 0; a < 4; ++a) EXPECT_NEAR(w(a), 3.0 / 76.0, 1e-14);
  for (int a = 4; a < 8; ++a) EXPECT_NEAR(w(a), 16.0 / 76.0, 1e-14);
  const StructuredMesh mesh(0.01, 0.02, 3, 5);
  const Eigen::VectorXd m = lumped_mass(mesh, 2000.0);
  EXPECT_GT(m.minCoeff(), 0.0);
  EXPECT_NEAR(m.sum(), 2.0 * 2000.0 * 0.01 * 0.02, 1e-12);  // both dofs carry the mass
}

TEST(StableStep, TheElementBoundIsBelowTheAssembledMeshLimitAndAStepAboveItIsRefused) {
  BiaxialSettings s = bar(3, 0.0);
  s.nx = 2;
  const BiaxialTest test(s, LoadStepping{});
  const double rho = 2200.0;
  LinearElasticPoints points(24, IsotropicElasticity::from_young_poisson(3e9, 0.25));
  std::vector<PointResponse> r;
  points.evaluate(std::vector<Tensor2>(24, Tensor2::Identity()), true, r);
  const double limit = stable_time_step(test.problem(), rho, r);
  // The assembled, unsupported mesh: ω_max of M^-1/2 K M^-1/2, dense.
  const StructuredMesh& mesh = test.mesh();
  const int n = mesh.dof_count();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  for (int e = 0; e < mesh.element_count(); ++e) {
    const std::array<Tangent4, 4> A{r[4 * e].tangent, r[4 * e + 1].tangent, r[4 * e + 2].tangent,
                                    r[4 * e + 3].tangent};
    const ElementMatrix Ke = Q8Element::stiffness(test.problem().geometry(e), A);
    for (int a = 0; a < 16; ++a)
      for (int b = 0; b < 16; ++b)
        K(2 * mesh.element(e)[a / 2] + a % 2, 2 * mesh.element(e)[b / 2] + b % 2) += Ke(a, b);
  }
  const Eigen::VectorXd m = lumped_mass(mesh, rho).cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd S = m.asDiagonal() * K * m.asDiagonal();
  const double omega =
      std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S).eigenvalues().maxCoeff());
  EXPECT_LE(limit, 2.0 / omega);          // the bound is safe ...
  EXPECT_GT(limit, 0.5 * (2.0 / omega));  // ... and not far below the mesh's own limit
  // A run asked for a step above the limit is refused before its first step.
  ExplicitSettings x;
  x.strain_rate = 1.0;
  x.solid_density = rho;
  x.time_step = 1.01 * limit;
  RowProbe none([](const StepSnapshot&) {});
  EXPECT_THROW(ExplicitDynamics(test, x).run(points, none), TimeStepError);
}

TEST(ExplicitDynamics, AVelocityStepSendsTheClosedFormWaveDownABar) {
  // ν = 0: the axial and lateral motions uncouple, the bar is exactly one-dimensional.
  const double E = 1e9, rho = 2000.0, c = std::sqrt(E / rho), H = 0.02, T = H / c;
  const double rate = 10.0, v = rate * H, amplitude = rho * c * v;  // σ behind the front
  BiaxialSettings s = bar(40, 0.0);
  s.final_axial_strain = rate * 1.2 * T;
  const BiaxialTest test(s, LoadStepping{});
  LinearElasticPoints points(160, IsotropicElasticity::from_young_poisson(E, 0.0));
  ExplicitSettings x;
  x.strain_rate = rate;
  x.ramp_strain = 0.0;  // the velocity step
  x.solid_density = rho;
  x.output_interval = s.final_axial_strain / 240.0;
  // The gps of the element at mid-height (element 20 spans y = 0.5 H to 0.525 H).
  const double y_gp = (0.5 + 0.025 * (1.0 - 1.0 / std::sqrt(3.0)) / 2.0) * H;
  const double arrival = (H - y_gp) / c;
  double first_half = -1.0, sum = 0.0;
  int count = 0;
  RowProbe probe([&](const StepSnapshot& snap) {
    const double t = snap.row.time, sigma = -snap.responses[80].cauchy(1, 1);
    if (first_half < 0.0 && sigma > 0.5 * amplitude) first_half = t;
    if (t > arrival + 0.2 * T && t < arrival + 0.6 * T) {
      sum += sigma;
      ++count;
    }
  });
  ExplicitDynamics(test, x).run(points, probe);
  // The front passes half its height within 2.5 % of T (an element's transit) of x/c, and the
  // mean stress behind it (lumped mass rings behind a front) is ρcv within 2 %.
  EXPECT_NEAR(first_half, arrival, 0.025 * T);
  ASSERT_GT(count, 20);
  EXPECT_NEAR(sum / count, amplitude, 0.02 * amplitude);
}

TEST(ExplicitDynamics, ExternalWorkIsInternalPlusKineticEnergy) {
  const double sigma3 = 7e6, E = 3e9, nu = 0.25;
  BiaxialSettings s = bar(4, sigma3);
  s.width = 0.01;
  s.nx = 2;
  s.final_axial_strain = 2e-3;
  const BiaxialTest test(s, LoadStepping{});
  const IsotropicElasticity elastic = IsotropicElasticity::from_young_poisson(E, nu);
  LinearElasticPoints points(32, elastic, -sigma3 * Tensor2::Identity());
  ExplicitSettings x;
  x.strain_rate = 20.0;
  x.ramp_strain = 5e-4;
  x.solid_density = 2200.0;
  x.output_interval = 1e-4;
  double worst = 0.0, worst_closed_form = 0.0, kinetic = 0.0;
  RowProbe probe([&](const StepSnapshot& snap) {
    const CurveRow& r = snap.row;
    worst = std::max(
        worst, std::abs(r.external_work - r.internal_work - r.kinetic_energy) / r.external_work);
    kinetic = std::max(kinetic, r.kinetic_energy);
    // The internal work in closed form: ½ε:C:ε − σ3 (J − 1) per unit reference volume.
    double closed = 0.0;
    for (std::size_t gp = 0; gp < snap.responses.size(); ++gp) {
      const Tensor2& F = snap.deformation_gradients[gp];
      const Tensor2 eps = 0.5 * (F + F.transpose()) - Tensor2::Identity();
      const double energy = 0.5 * elastic.lambda * eps.trace() * eps.trace() +
                            elastic.mu * (eps.array() * eps.array()).sum() -
                            sigma3 * (F.determinant() - 1.0);
      closed += energy * test.problem().geometry(int(gp / 4))[gp % 4].weight;
    }
    worst_closed_form =
        std::max(worst_closed_form, std::abs(r.internal_work - closed) / std::abs(r.external_work));
  });
  ExplicitDynamics(test, x).run(points, probe);
  EXPECT_LT(worst, 1e-3);
  EXPECT_LT(worst_closed_form, 1e-3);
  EXPECT_GT(kinetic, 0.0);
}

}  // namespace
}  // namespace csm::macro
