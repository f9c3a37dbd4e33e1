// The Gear predictor-corrector on an undamped two-disk oscillator (a bonded normal spring):
// period 2π√(m_eff/kn) and amplitude conserved.
#include "MicroTestSupport.hpp"
#include "micro/GearPredictorCorrector.hpp"
#include "micro/QuasiStaticDriver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace csm::micro {
namespace {

using testing::kRadius;

TEST(GearPredictorCorrector, UndampedTwoDiskOscillatorKeepsPeriodAndAmplitude) {
  const ContactParameters p = testing::table1();
  VolumeElement ve = testing::two_disks(2.0 * kRadius);
  testing::bond_touching(ve, p);
  const double m = ve.mass(0), omega = std::sqrt(2.0 * p.kn / m);  // m_eff = m/2
  const double period = 2.0 * std::numbers::pi / omega;
  const double V = 0.25 * omega * p.fnc / p.kn;  // amplitude 2V/ω: half the bond strength
  const double W = ve.cell(0, 0);
  ve.grains.vx[0] = -V / W;
  ve.grains.vx[1] = V / W;
  const double dt = time_step(ve, p, 0.1);
  GearPredictorCorrector gear(ve, dt, 0.0);
  ContactForces forces(ve, p, 0.0);
  const auto gap = [&] { return (ve.grains.sx[1] - ve.grains.sx[0]) * W - 2.0 * kRadius; };
  const auto rate = [&] { return (ve.grains.vx[1] - ve.grains.vx[0]) * W; };
  const double amplitude0 = 2.0 * V / omega;
  double last_gap = gap(), first_crossing = -1.0, last_crossing = -1.0;
  int crossings = 0;
  double worst_amplitude_error = 0.0;
  for (int k = 1; k <= static_cast<int>(20.5 * period / dt); ++k) {
    gear.predict(ve.grains);
    forces.compute(Eigen::Matrix2d::Zero(), dt);
    gear.correct(ve.grains, ve.cell, forces.fx(), forces.fy(), forces.torque());
    const double u = gap(), amplitude = std::hypot(u, rate() / omega);
    worst_amplitude_error = std::max(worst_amplitude_error, std::fabs(amplitude / amplitude0 - 1));
    if (last_gap < 0.0 && u >= 0.0) {  // upward zero crossing, linearly interpolated
      const double t = (k - 1 + last_gap / (last_gap - u)) * dt;
      if (crossings == 0) first_crossing = t;
      last_crossing = t;
      ++crossings;
    }
    last_gap = u;
  }
  ASSERT_EQ(crossings, 20);
  EXPECT_NEAR((last_crossing - first_crossing) / 19.0, period, 1e-4 * period);
  EXPECT_LT(worst_amplitude_error, 2e-3);
  EXPECT_EQ(ve.broken_bonds, 0);
}

TEST(GearPredictorCorrector, ViscousContactDampingDecaysAtItsDampingRatio) {
  // Relative motion of two equal disks: m_eff = m/2, stiffness kn, dashpot 2β√(m_eff·kn): the
  // amplitude decays as exp(−βω t), ω = √(kn/m_eff), by exp(−2πβ/√(1 − β²)) per damped period.
  const ContactParameters p = testing::table1();
  const double beta = 0.05;
  VolumeElement ve = testing::two_disks(2.0 * kRadius);
  testing::bond_touching(ve, p);
  const double m = ve.mass(0), omega = std::sqrt(2.0 * p.kn / m);
  const double V = 0.25 * omega * p.fnc / p.kn, W = ve.cell(0, 0);
  ve.grains.vx[0] = -V / W;
  ve.grains.vx[1] = V / W;
  const double dt = time_step(ve, p, 0.05);
  GearPredictorCorrector gear(ve, dt, 0.0);
  ContactForces forces(ve, p, beta);
  const double t_end = 5.0 * 2.0 * std::numbers::pi / (omega * std::sqrt(1.0 - beta * beta));
  for (int k = 0; k < static_cast<int>(t_end / dt); ++k) {
    gear.predict(ve.grains);
    forces.compute(Eigen::Matrix2d::Zero(), dt);
    gear.correct(ve.grains, ve.cell, forces.fx(), forces.fy(), forces.torque());
  }
  const double t = static_cast<int>(t_end / dt) * dt;
  const double u = (ve.grains.sx[1] - ve.grains.sx[0]) * W - 2.0 * kRadius;
  const double udot = (ve.grains.vx[1] - ve.grains.vx[0]) * W;
  // Energy-based amplitude of the damped oscillator relative to its initial 2V/ω.
  const double amplitude =
      std::sqrt(u * u + std::pow((udot + beta * omega * u) / omega, 2) / (1.0 - beta * beta));
  EXPECT_NEAR(amplitude / (2.0 * V / omega * std::sqrt(1.0 / (1.0 - beta * beta))),
              std::exp(-beta * omega * t), 2e-3);
}

TEST(GearPredictorCorrector, TimeStepAtTheStabilityLimitIsRefused) {
  const ContactParameters p = testing::table1();
  VolumeElement ve = testing::two_disks(2.0 * kRadius);
  DynamicsSettings s = testing::quasi_static();
  s.time_step_factor = max_time_step_factor(p, ve);
  const VeResponse r = drive_to(ve, Eigen::Matrix2d::Identity(), p, s);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.failure.find("stability limit"), std::string::npos) << r.failure;
  // kt = kn: the rotational Gershgorin bound rules, √2/√(6·(4 + 2√2 + 4kr/(kn r²))) with the
  // rolling springs on disks of radius r.
  const double rolling = 4.0 * p.kr / (p.kn * kRadius * kRadius);
  EXPECT_NEAR(max_time_step_factor(p, ve),
              std::sqrt(2.0) / std::sqrt(6.0 * (4.0 + 2.0 * std::sqrt(2.0) + rolling)), 1e-12);
}

}  // namespace
}  // namespace csm::micro
