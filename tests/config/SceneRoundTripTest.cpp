// to_yaml writes a scene that loads back to the identical Scene, doubles bit for bit.
#include "SceneFixtures.hpp"
#include "config/SceneFile.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace csm::config {
namespace {

using testing::repo_path;

class SceneRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(SceneRoundTrip, ReloadsIdentically) {
  const Scene first = load_scene_file(repo_path(GetParam()));
  const std::string text = to_yaml(first);
  const Scene second = load_scene_text(text);
  EXPECT_EQ(second, first);
  EXPECT_EQ(to_yaml(second), text);  // the printed form is a fixed point
}

INSTANTIATE_TEST_SUITE_P(Scenes, SceneRoundTrip,
                         ::testing::Values("config/scenes/fbs02-compression.yaml",
                                           "config/scenes/fbs02-extension.yaml",
                                           "config/scenes/smoke.yaml"));

TEST(SceneRoundTripDoubles, AwkwardValuesKeepTheirBits) {
  Scene s = load_scene_text(testing::kMinimalScene);
  s.contact.friction = 0.1 + 0.2;  // 0.30000000000000004
  s.specimen.width = 1.0 / 3.0;
  s.grains.mean_radius = 4.9406564584124654e-324;  // the smallest subnormal
  s.loading.confining_pressure = std::nextafter(7.0e6, 8.0e6);
  s.grains.seed = 9007199254740993;  // 2^53 + 1: not a double
  s.name = "needs: quoting # here";
  s.preparation.cache = "true";
  EXPECT_EQ(load_scene_text(to_yaml(s)), s);
}

TEST(SceneRoundTripDoubles, EveryKeyIsWritten) {
  const std::string text = to_yaml(load_scene_text(testing::kMinimalScene));
  for (const std::string& path : scene_key_paths()) {
    const std::string leaf = path.substr(path.rfind('.') + 1);
    EXPECT_NE(text.find(leaf + ":"), std::string::npos) << path;
  }
  EXPECT_EQ(scene_key_paths().size(), 93u);  // name + 92 keys in 13 sections
}

}  // namespace
}  // namespace csm::config
