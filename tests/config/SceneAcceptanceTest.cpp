// The scenes shipped in config/scenes/ load, and hold the paper's values.
#include "SceneFixtures.hpp"
#include "config/SceneFile.hpp"

#include <gtest/gtest.h>

namespace csm::config {
namespace {

using testing::repo_path;

TEST(SceneAcceptance, CompressionSceneHoldsThePapersTest) {
  const Scene s = load_scene_file(repo_path("config/scenes/fbs02-compression.yaml"));
  EXPECT_EQ(s.name, "fbs02-compression");
  EXPECT_EQ(s.specimen.nx, 5);
  EXPECT_EQ(s.specimen.ny, 10);
  EXPECT_DOUBLE_EQ(s.specimen.width, 0.011);
  EXPECT_DOUBLE_EQ(s.specimen.height, 0.022);
  EXPECT_EQ(s.loading.test, LoadingTest::compression);
  EXPECT_DOUBLE_EQ(s.loading.confining_pressure, 7.0e6);
  EXPECT_DOUBLE_EQ(s.loading.final_axial_strain, 0.07);
  EXPECT_EQ(s.grains.count, 400);
  EXPECT_DOUBLE_EQ(s.preparation.pressure, 7.0e6);
  EXPECT_DOUBLE_EQ(s.preparation.target_coordination, 3.05);
  // Table 1 in the normalisation of DESIGN.md; bond strengths and rolling lever calibrated on
  // three confinements (docs/VALIDATION.md).
  EXPECT_DOUBLE_EQ(s.contact.stiffness_level, 750.0);
  EXPECT_DOUBLE_EQ(s.contact.stiffness_ratio, 1.0);
  EXPECT_DOUBLE_EQ(s.contact.friction, 0.5);
  EXPECT_DOUBLE_EQ(s.contact.normal_strength, 3.0);
  EXPECT_DOUBLE_EQ(s.contact.shear_strength, 12.0);
  EXPECT_DOUBLE_EQ(s.contact.rolling_lever, 2.0);
  EXPECT_DOUBLE_EQ(s.contact.rupture_exponent, 2.0);
  EXPECT_EQ(s.localisation.trigger, LocalisationTrigger::weak_element);
  EXPECT_EQ(s.localisation.element, (std::array<int, 2>{0, 4}));
}

// Both follow the equilibrium contract: the condensed tangent, trials from the committed state
// with the rupture passes; compression follows the lateral expansion, extension the platen.
TEST(SceneAcceptance, ExtensionSceneDiffersInTestStrainHoldAndControl) {
  Scene extension = load_scene_file(repo_path("config/scenes/fbs02-extension.yaml"));
  const Scene compression = load_scene_file(repo_path("config/scenes/fbs02-compression.yaml"));
  EXPECT_EQ(extension.loading.test, LoadingTest::extension);
  EXPECT_DOUBLE_EQ(extension.loading.final_axial_strain, 0.02);
  EXPECT_EQ(compression.tangent.kind, TangentKind::condensed);
  EXPECT_EQ(compression.dem.trial_start, TrialStart::committed);
  EXPECT_EQ(compression.solver.max_rupture_passes, 20);
  EXPECT_EQ(compression.path.control, PathControl::lateral);
  EXPECT_EQ(compression.dem.avalanche_windows, 50);
  EXPECT_EQ(compression.dem.max_steps, 200000);
  // Extension holds its VEs 10x tighter and prescribes the platen (the scene file says why).
  EXPECT_DOUBLE_EQ(extension.dem.stress_tolerance, 1.0e-5);
  EXPECT_DOUBLE_EQ(extension.dem.force_tolerance, 1.0e-4);
  EXPECT_EQ(extension.path.control, PathControl::platen);
  extension.name = compression.name;
  extension.loading.test = compression.loading.test;
  extension.loading.final_axial_strain = compression.loading.final_axial_strain;
  extension.dem.stress_tolerance = compression.dem.stress_tolerance;
  extension.dem.force_tolerance = compression.dem.force_tolerance;
  extension.path = compression.path;
  EXPECT_EQ(extension, compression);
}

TEST(SceneAcceptance, SmokeSceneIsTiny) {
  const Scene s = load_scene_file(repo_path("config/scenes/smoke.yaml"));
  EXPECT_EQ(s.name, "smoke");
  EXPECT_EQ(s.specimen.nx, 1);
  EXPECT_EQ(s.specimen.ny, 2);
  EXPECT_EQ(s.grains.count, 60);
  EXPECT_DOUBLE_EQ(s.loading.final_axial_strain, 0.004);
  EXPECT_DOUBLE_EQ(s.solver.initial_increment, 1.0e-3);
  EXPECT_EQ(s.tangent.kind, TangentKind::numerical);
  EXPECT_EQ(s.dem.max_steps, 5000);
  EXPECT_EQ(s.checkpoint.every, 2);
  // At most 1e-3 per load step: four steps at least to the final strain.
  EXPECT_NEAR(s.loading.final_axial_strain / s.solver.initial_increment, 4.0, 1e-12);
}

}  // namespace
}  // namespace csm::config
