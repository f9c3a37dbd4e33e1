// The macro state in a checkpoint: the curve's equilibrium columns go through it, and a
// checkpoint written before they existed still loads, with the rows marked unknown; the explicit
// scheme's damping state goes through it, and an explicit checkpoint without it loads undamped.
#include "comm/app/MacroCheckpoint.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace csm::app {
namespace {

macro::MacroState two_steps() {
  macro::MacroState state;
  state.displacements = {0.0, -1e-5};
  state.previous_displacements = {0.0, -5e-6};
  state.axial_strain = 0.002;
  state.increment = 1e-3;
  state.step = 2;
  state.curve = {macro::CurveRow{1, 0.001, 1e6, 7.5e6, 8e6, 7e6, 1e-4, 3, 0.5, 100, 8, 2.5e-4, 1},
                 macro::CurveRow{2, 0.002, 2e6, 8e6, 9e6, 7e6, 2e-4, 1, 0.5, 90, 8, 3.5e-2, 0}};
  return state;
}

TEST(MacroCheckpoint, CarriesTheResidualRatioAndTheEquilibriumFlag) {
  std::string warning;
  const macro::MacroState back = from_macro_section(to_macro_section(two_steps()), &warning);
  EXPECT_TRUE(warning.empty()) << warning;
  ASSERT_EQ(back.curve.size(), 2u);
  EXPECT_EQ(back.curve[0].residual_ratio, 2.5e-4);
  EXPECT_EQ(back.curve[0].equilibrium, 1);
  EXPECT_EQ(back.curve[1].residual_ratio, 3.5e-2);
  EXPECT_EQ(back.curve[1].equilibrium, 0);
}

TEST(MacroCheckpoint, AnOlderCheckpointLoadsWithTheRowsMarkedUnknown) {
  comm::MacroSection section = to_macro_section(two_steps());
  section.reals.erase("curve_residual_ratio");
  section.ints.erase("curve_equilibrium");
  std::string warning;
  const macro::MacroState back = from_macro_section(section, &warning);
  ASSERT_EQ(back.curve.size(), 2u);
  for (const macro::CurveRow& row : back.curve) {
    EXPECT_TRUE(std::isnan(row.residual_ratio));
    EXPECT_EQ(row.equilibrium, 0);
  }
  EXPECT_EQ(back.curve[1].q, 2e6);
  EXPECT_NE(warning.find("2 curve rows predate the equilibrium test"), std::string::npos)
      << warning;
}

/// two_steps() as the explicit scheme's state, damped.
macro::MacroState damped_dynamics() {
  macro::MacroState state = two_steps();
  macro::DynamicState& d = state.dynamics;
  d.velocities = {0.0, -0.3};
  d.accelerations = {0.0, 12.0};
  d.internal_force = {1.0, 2.0};
  d.boundary_force = {3.0, 4.0};
  d.damping_force = {0.0, -0.25};
  d.time = 2e-5;
  d.time_step = 1e-8;
  d.density = 2200.0;
  d.external_work = 5.0;
  d.internal_work = 4.5;
  d.damping_work = 0.125;
  d.macro_steps = 2000;
  state.curve[0].damping_work = 0.0625;
  state.curve[1].damping_work = 0.125;
  return state;
}

TEST(MacroCheckpoint, CarriesTheMeshDampingsForceAndWork) {
  const macro::MacroState back = from_macro_section(to_macro_section(damped_dynamics()));
  EXPECT_EQ(back.dynamics.damping_force, (std::vector<double>{0.0, -0.25}));
  EXPECT_EQ(back.dynamics.damping_work, 0.125);
  EXPECT_EQ(back.curve[0].damping_work, 0.0625);
  EXPECT_EQ(back.curve[1].damping_work, 0.125);
  EXPECT_EQ(back.dynamics.macro_steps, 2000);
}

TEST(MacroCheckpoint, AnExplicitCheckpointWithoutTheDampingLoadsUndamped) {
  comm::MacroSection section = to_macro_section(damped_dynamics());
  section.reals.erase("dynamics_damping_force");
  section.reals.erase("dynamics_damping_work");
  section.reals.erase("curve_damping_work");
  const macro::MacroState back = from_macro_section(section);
  EXPECT_TRUE(back.dynamics.damping_force.empty());
  EXPECT_EQ(back.dynamics.damping_work, 0.0);
  EXPECT_EQ(back.curve[1].damping_work, 0.0);
  EXPECT_EQ(back.dynamics.internal_work, 4.5);
}

}  // namespace
}  // namespace csm::app
