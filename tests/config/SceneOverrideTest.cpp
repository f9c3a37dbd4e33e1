// --set key.path=value: overrides go through the same validation as the file, and name themselves.
#include "SceneFixtures.hpp"
#include "config/SceneError.hpp"
#include "config/SceneFile.hpp"

#include <gtest/gtest.h>

namespace csm::config {
namespace {

using testing::kMinimalScene;

Scene with(const Overrides& overrides) { return load_scene_text(kMinimalScene, overrides); }

TEST(SceneOverride, ReplacesAGivenKey) { EXPECT_EQ(with({"specimen.nx=3"}).specimen.nx, 3); }

TEST(SceneOverride, CreatesAMissingSection) {
  const Scene s = with({"contact.friction=0.25", "dem.integrator=fire"});
  EXPECT_EQ(s.contact.friction, 0.25);
  EXPECT_EQ(s.dem.integrator, Integrator::fire);
}

TEST(SceneOverride, TakesFlowValuesAndTopLevelKeys) {
  const Scene s = with({"localisation.element=[1, 3]", "name=renamed"});
  EXPECT_EQ(s.localisation.element, (std::array<int, 2>{1, 3}));
  EXPECT_EQ(s.name, "renamed");
}

// The 2 x 4 mesh with the block of its upper two rows of elements weakened.
TEST(SceneOverride, WeakensTheBlockOfElementsOnly) {
  const Scene s = with({"localisation.trigger=weak_element", "localisation.element=[0, 2]",
                        "localisation.block=[2, 2]"});
  int weakened = 0;
  for (int iy = 0; iy < s.specimen.ny; ++iy)
    for (int ix = 0; ix < s.specimen.nx; ++ix)
      if (s.localisation.weakens(ix, iy)) weakened += 1 << (iy * s.specimen.nx + ix);
  EXPECT_EQ(weakened, 0b11110000);
  EXPECT_FALSE(with({"localisation.element=[0, 2]"}).localisation.weakens(0, 2));
}

TEST(SceneOverride, FeedsTheDerivedDefaults) {
  EXPECT_EQ(with({"loading.confining_pressure=2e6"}).preparation.pressure, 2.0e6);
}

TEST(SceneOverride, ValueMayContainEquals) {
  EXPECT_EQ(with({"preparation.cache=a=b.h5"}).preparation.cache, "a=b.h5");
}

/// The error an override raises.
SceneError rejection(const Overrides& overrides) {
  try {
    with(overrides);
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted " << overrides.front();
  return SceneError("", 0, "", "");
}

TEST(SceneOverride, OutOfRangeNamesTheArgument) {
  const SceneError e = rejection({"contact.friction=12"});
  EXPECT_EQ(e.key(), "contact.friction");
  EXPECT_EQ(e.source(), "--set contact.friction=12");
  EXPECT_EQ(e.line(), 0);
  EXPECT_STREQ(e.what(), "--set contact.friction=12: contact.friction: must be in [0, 10], got 12");
}

TEST(SceneOverride, WrongTypeIsRejected) {
  EXPECT_EQ(rejection({"grains.count=many"}).key(), "grains.count");
  EXPECT_EQ(rejection({"grains.count=2.5"}).key(), "grains.count");
}

TEST(SceneOverride, UnknownKeyIsNamedWithAHint) {
  const SceneError e = rejection({"contact.frction=0.3"});
  EXPECT_EQ(e.key(), "contact.frction");
  EXPECT_NE(std::string(e.what()).find("did you mean contact.friction?"), std::string::npos);
  EXPECT_EQ(rejection({"nosuch.key=1"}).key(), "nosuch.key");
}

TEST(SceneOverride, SectionIsNotAKey) { EXPECT_EQ(rejection({"contact=1"}).key(), "contact"); }

TEST(SceneOverride, SameKeyTwiceIsRejected) {
  EXPECT_EQ(rejection({"contact.friction=0.3", "contact.friction=0.4"}).key(), "contact.friction");
}

TEST(SceneOverride, MissingEqualsIsRejected) {
  EXPECT_EQ(rejection({"contact.friction"}).source(), "--set contact.friction");
  EXPECT_EQ(rejection({"=3"}).source(), "--set =3");
}

TEST(SceneOverride, InvalidYamlValueIsRejected) {
  EXPECT_EQ(rejection({"localisation.element=[1, 2"}).key(), "localisation.element");
}

TEST(SceneOverride, CrossKeyErrorBlamesTheOverride) {
  const SceneError e = rejection({"solver.min_increment=0.002"});
  EXPECT_EQ(e.key(), "solver.min_increment");
  EXPECT_EQ(e.source(), "--set solver.min_increment=0.002");
}

TEST(SceneOverride, SectionThatIsNotAMapIsRejected) {
  try {
    load_scene_text(kMinimalScene + "contact: 1\n", {"contact.friction=0.3"});
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key(), "contact");
    EXPECT_EQ(e.line(), 10);
  }
}

}  // namespace
}  // namespace csm::config
