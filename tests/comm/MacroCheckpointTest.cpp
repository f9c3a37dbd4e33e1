// The macro state in a checkpoint: the curve's equilibrium columns go through it, and a
// checkpoint written before they existed still loads, with the rows marked unknown.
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

}  // namespace
}  // namespace csm::app
