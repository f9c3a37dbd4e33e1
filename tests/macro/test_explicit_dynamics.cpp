// The explicit scheme (macro/ExplicitDynamics.hpp, macro/LumpedMass.hpp, macro/LocalDamping.hpp)
// on linear-elastic specimens: the HRZ lumping, the stable step against the assembled mesh's,
// the wave of a velocity step against its closed form, the energy balance, the mesh's mass scale
// against the time scaling it stands for, and the mesh's local damping against its closed form
// and against the quasi-static solve.
#include "macro/AnalyticalPoints.hpp"
#include "macro/BiaxialTest.hpp"
#include "macro/ExplicitDynamics.hpp"
#include "macro/LinearElasticPoints.hpp"
#include "macro/LocalDamping.hpp"
#include "macro/LumpedMass.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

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

/// The confined specimen of the energy, mass and damping tests: 10 mm × 20 mm in 2 × 4 elements.
BiaxialSettings confined_specimen(double confining, double final_strain) {
  BiaxialSettings s = bar(4, confining);
  s.width = 0.01;
  s.nx = 2;
  s.final_axial_strain = final_strain;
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
  // Damped, the limit is √(1 + α) lower: a step just under the undamped one is refused too.
  x.time_step = 0.99 * limit;
  x.local_damping = 0.5;
  EXPECT_THROW(ExplicitDynamics(test, x).run(points, none), TimeStepError);
  EXPECT_DOUBLE_EQ(damped_stable_step(limit, 0.5), limit / std::sqrt(1.5));
}

/// The extrema of a unit oscillator (m = k = 1, released from x = 1 at rest) under local
/// damping α, stepped by velocity Verlet as ExplicitDynamics steps a dof (the damping's sign
/// from the half-step velocity): |x| at each turn of the motion.
std::vector<double> damped_turns(double alpha, double dt, int turns) {
  Eigen::VectorXd x(1), v(1), a(1);
  x << 1.0;
  v << 0.0;
  a << -1.0;
  std::vector<double> extrema;
  while (static_cast<int>(extrema.size()) < turns) {
    const Eigen::VectorXd v_half = v + 0.5 * dt * a;
    x += dt * v_half;
    const Eigen::VectorXd f = -x;
    a = f + local_damping_force(f, v_half, alpha);
    const double before = v(0);
    v = v_half + 0.5 * dt * a;
    if (v(0) * before < 0.0) extrema.push_back(std::abs(x(0)));
  }
  return extrema;
}

TEST(LocalDamping, AnOscillatorLosesTheClosedFormAmplitudeEveryHalfPeriod) {
  // Driving with (1 − α)|f| and braking with (1 + α)|f|: each half period scales the amplitude
  // by √((1 − α)/(1 + α)), 1/√3 at α = 0.5, and by 1 undamped. The turns are found to a step.
  const double dt = 1e-4;
  for (const double alpha : {0.0, 0.5}) {
    const std::vector<double> turns = damped_turns(alpha, dt, 6);
    double previous = 1.0;
    for (const double amplitude : turns) {
      EXPECT_NEAR(amplitude / previous, std::sqrt((1.0 - alpha) / (1.0 + alpha)), 1e-3)
          << "alpha " << alpha;
      previous = amplitude;
    }
  }
  // The force opposes the motion with α of the unbalanced force, and none at rest.
  Eigen::VectorXd f(3), v(3);
  f << 2.0, -4.0, 1.0;
  v << -1.0, -3.0, 0.0;
  const Eigen::VectorXd d = local_damping_force(f, v, 0.25);
  EXPECT_DOUBLE_EQ(d(0), 0.5);
  EXPECT_DOUBLE_EQ(d(1), 1.0);
  EXPECT_DOUBLE_EQ(d(2), 0.0);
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
  BiaxialSettings s = confined_specimen(sigma3, 2e-3);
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

TEST(ExplicitDynamics, AQuarterOfTheMeshMassAtTwiceTheRateWalksTheSameRows) {
  // M → sM with time t → √s t leaves M d²u/dt² = f(u) unchanged, and dt follows √M: a mesh of
  // a quarter of the mass loaded twice as fast takes the same steps through the same strains,
  // with the same energies, velocities doubled; a rate-independent material cannot tell them
  // apart. The energy test's confined specimen, whose start rings.
  const double sigma3 = 7e6;
  BiaxialSettings s = confined_specimen(sigma3, 1e-3);
  const BiaxialTest test(s, LoadStepping{});
  const auto run = [&](double scale, double rate) {
    LinearElasticPoints points(32, IsotropicElasticity::from_young_poisson(3e9, 0.25),
                               -sigma3 * Tensor2::Identity());
    ExplicitSettings x;
    x.strain_rate = rate;
    x.ramp_strain = 2e-4;
    x.solid_density = 2200.0;
    x.output_interval = 1e-4;
    x.mesh_mass_scale = scale;
    std::vector<CurveRow> rows;
    RowProbe probe([&](const StepSnapshot& snap) { rows.push_back(snap.row); });
    const RunStatus status = ExplicitDynamics(test, x).run(points, probe);
    return std::pair{rows, status.state.dynamics};
  };
  const auto [full, full_end] = run(1.0, 10.0);
  const auto [light, light_end] = run(0.25, 20.0);
  EXPECT_NEAR(light_end.density, 0.25 * full_end.density, 1e-12 * full_end.density);
  EXPECT_NEAR(light_end.time_step, 0.5 * full_end.time_step, 1e-12 * full_end.time_step);
  ASSERT_EQ(light.size(), full.size());
  ASSERT_EQ(full.size(), 10u);
  double ringing = 0.0;
  for (std::size_t i = 0; i < full.size(); ++i) {
    EXPECT_EQ(light[i].newton_iterations, full[i].newton_iterations) << "row " << i;
    EXPECT_NEAR(light[i].axial_strain, full[i].axial_strain, 1e-12 * full[i].axial_strain);
    EXPECT_NEAR(light[i].q, full[i].q, 1e-9 * full[i].q) << "row " << i;
    EXPECT_NEAR(light[i].residual_ratio, full[i].residual_ratio, 1e-7 * full[i].residual_ratio);
    EXPECT_NEAR(light[i].kinetic_energy, full[i].kinetic_energy, 1e-9 * full[i].kinetic_energy);
    EXPECT_NEAR(light[i].external_work, full[i].external_work, 1e-9 * full[i].external_work);
    EXPECT_NEAR(light[i].time, 0.5 * full[i].time, 1e-12 * full[i].time);
    ringing = std::max(ringing, full[i].residual_ratio);
  }
  EXPECT_GT(ringing, 1e-4);  // the rows carry inertia: the two runs are dynamic, not at rest
}

TEST(ExplicitDynamics, LocalDampingStillsTheRingingWithoutBiasingTheQuasiStaticPath) {
  // The energy test's confined specimen, loaded ten times slower (its fundamental period is
  // 1.4e-4 of strain), whose start rings the mesh: without and with α = 0.7, against the
  // implicit solve of the same specimen at 2e-3.
  const double sigma3 = 7e6, E = 3e9, nu = 0.25, final_strain = 2e-3;
  BiaxialSettings s = confined_specimen(sigma3, final_strain);
  const IsotropicElasticity elastic = IsotropicElasticity::from_young_poisson(E, nu);
  const auto points = [&] {
    return LinearElasticPoints(32, elastic, -sigma3 * Tensor2::Identity());
  };
  LoadStepping stepping;
  stepping.initial_increment = stepping.max_increment = 1e-3;
  stepping.residual_rtol = 1e-12;
  stepping.residual_atol = 1e-7;
  BiaxialTest implicit_test(s, stepping);
  double implicit_q = 0.0;
  RowProbe last([&](const StepSnapshot& snap) { implicit_q = snap.row.q; });
  LinearElasticPoints implicit_points = points();
  ASSERT_EQ(implicit_test.run(implicit_points, last).outcome, RunOutcome::completed);

  const BiaxialTest test(s, LoadStepping{});
  struct Outcome {
    double ringing = 0.0, secant = 0.0, balance = 0.0, damping_work = 0.0;
  };
  const auto run = [&](double alpha) {
    ExplicitSettings x;
    x.strain_rate = 2.0;
    x.ramp_strain = 5e-4;
    x.solid_density = 2200.0;
    x.output_interval = 1e-4;
    x.local_damping = alpha;
    Outcome o;
    RowProbe probe([&](const StepSnapshot& snap) {
      const CurveRow& r = snap.row;
      if (r.axial_strain > 1e-3) o.ringing = std::max(o.ringing, r.residual_ratio);
      o.secant = r.q / r.axial_strain;
      o.balance = std::max(o.balance, std::abs(r.external_work - r.internal_work -
                                               r.kinetic_energy - r.damping_work) /
                                          r.external_work);
      o.damping_work = r.damping_work;
    });
    LinearElasticPoints explicit_points = points();
    ExplicitDynamics(test, x).run(explicit_points, probe);
    return o;
  };
  const Outcome undamped = run(0.0), damped = run(0.7);
  // A restart keeps the damping as the run had it: on or off, never switched.
  for (const double alpha : {0.0, 0.7}) {
    ExplicitSettings x;
    x.strain_rate = 2.0;
    x.solid_density = 2200.0;
    x.local_damping = alpha;
    RowProbe none([](const StepSnapshot&) {});
    LinearElasticPoints first = points(), again = points();
    BiaxialSettings short_run = s;
    short_run.final_axial_strain = 2e-4;
    const BiaxialTest short_test(short_run, LoadStepping{});
    const MacroState state = ExplicitDynamics(short_test, x).run(first, none).state;
    x.local_damping = alpha > 0.0 ? 0.0 : 0.7;
    EXPECT_THROW(ExplicitDynamics(test, x).run(again, none, state), std::invalid_argument);
  }
  const double implicit_secant = implicit_q / final_strain;
  EXPECT_EQ(undamped.damping_work, 0.0);
  EXPECT_GT(damped.damping_work, 0.0);
  EXPECT_LT(damped.balance, 1e-6);  // external = internal + kinetic + damping work (4.7e-10)
  // The damping takes the ringing out: the inertia of the rows after 1e-3 falls a hundredfold
  // (measured: a thousandfold), and the secant modulus stays the quasi-static solve's, within
  // 1e-5 as undamped (measured: 1.3e-7 and 2.1e-7).
  EXPECT_LT(damped.ringing, 0.01 * undamped.ringing);
  EXPECT_NEAR(damped.secant / implicit_secant, 1.0, 1e-5);
  EXPECT_NEAR(undamped.secant / implicit_secant, 1.0, 1e-5);
}

}  // namespace
}  // namespace csm::macro
