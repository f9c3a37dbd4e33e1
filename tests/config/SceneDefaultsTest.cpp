// A scene with only its REQUIRED keys gets every default of docs/scene-reference.md.
#include "SceneFixtures.hpp"
#include "config/SceneFile.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

namespace csm::config {
namespace {

using testing::kMinimalScene;

class SceneDefaults : public ::testing::Test {
 protected:
  const Scene s = load_scene_text(kMinimalScene);
};

TEST_F(SceneDefaults, NameAndDerivedPressure) {
  EXPECT_EQ(s.name, "scene");
  EXPECT_EQ(s.preparation.pressure, 7.0e6);  // loading.confining_pressure
}

TEST_F(SceneDefaults, LoadingAndLocalisation) {
  EXPECT_EQ(s.loading.platen, Platen::smooth);
  EXPECT_EQ(s.localisation.trigger, LocalisationTrigger::none);
  EXPECT_EQ(s.localisation.element, (std::array<int, 2>{0, 0}));
  EXPECT_EQ(s.localisation.block, (std::array<int, 2>{1, 1}));
  EXPECT_EQ(s.localisation.bond_strength_factor, 0.8);
}

TEST_F(SceneDefaults, GrainsAndPreparation) {
  EXPECT_EQ(s.grains.count, 400);
  EXPECT_EQ(s.grains.mean_radius, 1.3e-4);
  EXPECT_EQ(s.grains.radius_spread, 0.2);
  EXPECT_EQ(s.grains.density, 2650.0);
  EXPECT_EQ(s.grains.seed, 1);
  EXPECT_EQ(s.preparation.target_coordination, 3.05);
  EXPECT_EQ(s.preparation.coordination_tolerance, 0.1);
  EXPECT_EQ(s.preparation.compaction_friction, 0.35);
  EXPECT_TRUE(s.preparation.adjust_friction);
  EXPECT_EQ(s.preparation.initial_solid_fraction, 0.3);
  EXPECT_EQ(s.preparation.cache, "");
}

TEST_F(SceneDefaults, ContactLaw) {
  EXPECT_EQ(s.contact.stiffness_level, 750.0);
  EXPECT_EQ(s.contact.stiffness_ratio, 1.0);
  EXPECT_EQ(s.contact.friction, 0.5);
  EXPECT_EQ(s.contact.normal_strength, 6.0);
  EXPECT_EQ(s.contact.shear_strength, 6.0);
  EXPECT_EQ(s.contact.rolling_lever, 0.1);
  EXPECT_EQ(s.contact.rupture_exponent, 2.0);
}

TEST_F(SceneDefaults, DemAndTangent) {
  EXPECT_EQ(s.dem.integrator, Integrator::gear);
  EXPECT_EQ(s.dem.time_step_factor, 0.1);
  EXPECT_EQ(s.dem.local_damping, 0.7);
  EXPECT_EQ(s.dem.viscous_damping, 0.0);
  EXPECT_EQ(s.dem.inertial_number, 1.0e-3);
  EXPECT_EQ(s.dem.min_steps_per_increment, 10);
  EXPECT_EQ(s.dem.hold_window, 10);
  EXPECT_EQ(s.dem.stress_tolerance, 1.0e-4);
  EXPECT_EQ(s.dem.force_tolerance, 1.0e-3);
  EXPECT_EQ(s.dem.max_steps, 200000);
  EXPECT_EQ(s.tangent.kind, TangentKind::condensed);
  EXPECT_EQ(s.tangent.scheme, DifferenceScheme::forward);
  EXPECT_EQ(s.tangent.perturbation, 1.0e-5);
}

TEST_F(SceneDefaults, SolverParallelOutputCheckpoint) {
  EXPECT_EQ(s.solver.initial_increment, 1.0e-3);
  EXPECT_EQ(s.solver.min_increment, 1.0e-6);
  EXPECT_EQ(s.solver.max_increment, 2.5e-3);
  EXPECT_EQ(s.solver.growth_factor, 1.5);
  EXPECT_EQ(s.solver.cut_factor, 0.5);
  EXPECT_EQ(s.solver.easy_iterations, 4);
  EXPECT_EQ(s.solver.max_iterations, 30);
  EXPECT_EQ(s.solver.residual_rtol, 1.0e-3);
  EXPECT_EQ(s.solver.residual_atol, 25.0);
  EXPECT_EQ(s.solver.correction_rtol, 1.0e-3);
  EXPECT_EQ(s.solver.correction_reference, CorrectionReference::displacement);
  EXPECT_EQ(s.solver.acceptance, Acceptance::equilibrium);
  EXPECT_EQ(s.solver.line_search, LineSearch::basic);
  EXPECT_EQ(s.solver.max_rupture_passes, 20);
  EXPECT_EQ(s.solver.rupture_overshoot, 0.0);
  EXPECT_EQ(s.dem.avalanche_windows, 50);
  EXPECT_EQ(s.dem.trial_start, TrialStart::committed);
  EXPECT_EQ(s.path.control, PathControl::platen);
  EXPECT_EQ(s.parallel.rebalance_threshold, 1.2);
  EXPECT_EQ(s.parallel.watchdog_s, 3600.0);
  EXPECT_EQ(s.output.fields_every, 1);
  EXPECT_TRUE(s.output.vtk);
  EXPECT_EQ(s.checkpoint.every, 10);
}

// A key's default is what both paper scenes set, but for the keys that describe one specimen
// and material, and path.control (docs/scene-reference.md says why for each).
TEST(PaperScenes, SetTheDefaultsWhereTheyAgree) {
  const std::set<std::string> not_defaults{"name",
                                           "specimen.width",
                                           "specimen.height",
                                           "specimen.nx",
                                           "specimen.ny",
                                           "loading.confining_pressure",
                                           "loading.final_axial_strain",
                                           "localisation.trigger",
                                           "localisation.element",
                                           "preparation.pressure",
                                           "contact.normal_strength",
                                           "contact.shear_strength",
                                           "contact.rolling_lever",
                                           "path.control"};
  const auto defaults = testing::resolved(load_scene_text(kMinimalScene));
  const auto compression = testing::resolved(
      load_scene_file(testing::repo_path("config/scenes/fbs02-compression.yaml")));
  const auto extension =
      testing::resolved(load_scene_file(testing::repo_path("config/scenes/fbs02-extension.yaml")));
  ASSERT_EQ(defaults.size(), scene_key_paths().size());
  int agreeing = 0;
  for (const auto& [path, value] : compression) {
    if (not_defaults.count(path) > 0 || extension.at(path) != value) continue;
    EXPECT_EQ(defaults.at(path), value) << path;
    ++agreeing;
  }
  EXPECT_GT(agreeing, 50);
}

TEST(SceneDefaultName, IsTheFileStem) {
  const std::string path = ::testing::TempDir() + "my-study.v2.yaml";
  std::ofstream(path) << kMinimalScene;
  EXPECT_EQ(load_scene_file(path).name, "my-study.v2");
  std::remove(path.c_str());
}

TEST(SceneDefaultName, GivenPressureIsKept) {
  const Scene s = load_scene_text(kMinimalScene + "preparation:\n  pressure: 2.0e6\n");
  EXPECT_EQ(s.preparation.pressure, 2.0e6);
  EXPECT_EQ(s.loading.confining_pressure, 7.0e6);
}

TEST(SceneDefaultName, EmptySectionTakesDefaults) {
  EXPECT_EQ(load_scene_text(kMinimalScene + "contact:\n"), load_scene_text(kMinimalScene));
}

}  // namespace
}  // namespace csm::config
