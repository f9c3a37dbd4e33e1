// The explicit scheme's micro step (micro/CellFlow.hpp): a VE advanced under a velocity gradient
// in several calls against the same VE stepped alone, the cell's path, the step count, failures.
#include "MicroTestSupport.hpp"
#include "micro/CellFlow.hpp"
#include "micro/DemStepper.hpp"
#include "micro/QuasiStaticDriver.hpp"
#include "micro/VolumePoint.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstring>

namespace csm::micro {
namespace {

/// Axial compression with lateral extension and a spin: the gp of a shearing band.
Eigen::Matrix2d band_gradient(double rate) {
  Eigen::Matrix2d L;
  L << 0.4 * rate, 0.3 * rate, -0.1 * rate, -rate;
  return L;
}

/// The bit patterns of a 2×2 matrix, to compare bit for bit (−0 against 0 included).
std::array<std::uint64_t, 4> bits(const Eigen::Matrix2d& m) {
  std::array<std::uint64_t, 4> out{};
  std::memcpy(out.data(), m.data(), sizeof out);
  return out;
}

template <class V>
bool same_bits(const V& a, const V& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(a[0]) * a.size()) == 0;
}

bool same_state(const VolumeElement& a, const VolumeElement& b) {
  const GrainArrays &g = a.grains, &h = b.grains;
  return bits(a.cell) == bits(b.cell) && same_bits(g.sx, h.sx) && same_bits(g.sy, h.sy) &&
         same_bits(g.vx, h.vx) && same_bits(g.vy, h.vy) && same_bits(g.ax, h.ax) &&
         same_bits(g.by, h.by) && same_bits(g.theta, h.theta) && same_bits(g.omega, h.omega) &&
         same_bits(g.beta, h.beta) && same_bits(a.contacts.i, b.contacts.i) &&
         same_bits(a.contacts.j, b.contacts.j) && same_bits(a.contacts.bonded, b.contacts.bonded) &&
         same_bits(a.contacts.ft, b.contacts.ft) &&
         same_bits(a.contacts.moment, b.contacts.moment) && a.broken_bonds == b.broken_bonds &&
         a.steps == b.steps;
}

/// The scene's damping and step, bonds breaking in the dynamics.
DynamicsSettings explicit_dynamics() {
  DynamicsSettings s = testing::quasi_static();
  s.hold_ruptures = true;  // advance breaks bonds whatever this says
  return s;
}

TEST(CellFlow, AdvancesSplitOverCallsGiveTheBitsOfTheVeSteppedAlone) {
  const ContactParameters contact = testing::table1();
  const DynamicsSettings dynamics = explicit_dynamics();
  const VolumeElement& prepared = testing::prepared_ve();
  const double h_stable = time_step(prepared, contact, dynamics.time_step_factor);
  // 4000.5 stable steps per call: 4001 equal steps of a little less, three calls, 3 % of strain.
  const double dt = 4000.5 * h_stable;
  const Eigen::Matrix2d L = band_gradient(0.01 / dt);

  VolumePoint point(prepared, contact, dynamics, {});
  VeResponse last;
  for (int call = 0; call < 3; ++call) {
    last = point.advance(L, dt);
    ASSERT_TRUE(last.converged) << last.failure;
    EXPECT_EQ(last.dem_steps, 4001);
  }

  // The same VE stepped alone: one force object, one stepper, 3 × 4001 Cayley steps.
  VolumeElement alone = prepared;
  const double h = dt / 4001.0;
  const Eigen::Matrix2d Q = cayley_step(L, h);
  ContactForces forces(alone, contact, dynamics.viscous_damping);
  DemStepper stepper(alone, dynamics, h, time_step(alone, contact, 1.0));
  for (int k = 0; k < 3 * 4001; ++k) stepper.step(alone, forces, Q * alone.cell);
  forces.store_contacts();

  EXPECT_TRUE(same_state(point.committed(), alone));
  EXPECT_EQ(bits(last.cauchy), bits(forces.stress()));
  // The rupture path ran: 3 % of shortening breaks bonds of this VE inside the dynamics.
  EXPECT_GT(point.committed().broken_bonds, prepared.broken_bonds);
  EXPECT_GT(last.kinetic_energy_density, 0.0);
  EXPECT_DOUBLE_EQ(last.kinetic_energy_density, fluctuation_kinetic_energy(alone) / alone.area());
}

TEST(CellFlow, TheCellFollowsTheExponentialOfTheVelocityGradient) {
  const Eigen::Matrix2d L = band_gradient(500.0);
  const double t = 1.0e-4;
  // exp(L t) by its series (|L t| ~ 0.05: 20 terms reach round-off).
  Eigen::Matrix2d term = Eigen::Matrix2d::Identity(), exact = Eigen::Matrix2d::Identity();
  for (int k = 1; k < 20; ++k) {
    term = term * L * t / k;
    exact += term;
  }
  const int n = 1000;
  Eigen::Matrix2d H = Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d Q = cayley_step(L, t / n);
  for (int k = 0; k < n; ++k) H = Q * H;
  // Cayley is second order: error ~ n·(h|L|)³/12 = 1e-11 here.
  EXPECT_LT((H - exact).norm(), 1e-10);
  // Its midpoint rate is L itself.
  const Eigen::Matrix2d rate = (Q - Eigen::Matrix2d::Identity()) *
                               (0.5 * (Q + Eigen::Matrix2d::Identity())).inverse() / (t / n);
  EXPECT_LT((rate - L).norm(), 1e-9 * L.norm());
}

TEST(CellFlow, EqualStepsNoLongerThanTheStableStepLandOnDt) {
  EXPECT_EQ(flow_steps(3.0, 1.0), 3);
  EXPECT_EQ(flow_steps(3.0001, 1.0), 4);
  EXPECT_EQ(flow_steps(0.2, 1.0), 1);
  const ContactParameters contact = testing::table1();
  VolumePoint point(testing::prepared_ve(), contact, testing::quasi_static(), {});
  const double h = time_step(testing::prepared_ve(), contact, 0.1);
  const VeResponse r = point.advance(Eigen::Matrix2d::Zero(), 2.5 * h);
  ASSERT_TRUE(r.converged);
  EXPECT_EQ(r.dem_steps, 3);
  // The time sums round at the prepared VE's own time.
  EXPECT_NEAR(point.committed().time - testing::prepared_ve().time, 2.5 * h, 1e-9 * h);
}

TEST(CellFlow, BadGradientsStepsAndFireAreFailuresNotNaN) {
  const ContactParameters contact = testing::table1();
  VolumePoint point(testing::prepared_ve(), contact, testing::quasi_static(), {});
  EXPECT_FALSE(point.advance(Eigen::Matrix2d::Constant(std::nan("")), 1e-8).converged);
  EXPECT_FALSE(point.advance(Eigen::Matrix2d::Zero(), 0.0).converged);
  DynamicsSettings budget = testing::quasi_static();
  budget.max_steps = 10;
  VolumePoint tight(testing::prepared_ve(), contact, budget, {});
  const VeResponse r = tight.advance(Eigen::Matrix2d::Zero(), 1e-5);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.failure.find("max_steps"), std::string::npos);
  DynamicsSettings fire = testing::quasi_static();
  fire.integrator = Integrator::fire;
  VolumePoint relaxing(testing::prepared_ve(), contact, fire, {});
  EXPECT_FALSE(relaxing.advance(Eigen::Matrix2d::Zero(), 1e-8).converged);
}

}  // namespace
}  // namespace csm::micro
