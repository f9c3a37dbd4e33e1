// The memory a scene's run needs at least (comm/app/SceneMemory.hpp), with the paper's scene and
// a mesh no machine holds: the bytes, the refusal and its message.
#include "comm/app/SceneMemory.hpp"
#include "config/SceneFile.hpp"

#include <gtest/gtest.h>

namespace csm::app {
namespace {

config::Scene paper_scene() {
  return config::load_scene_file(std::string(CSM_SOURCE_DIR) +
                                 "/config/scenes/fbs02-compression.yaml");
}

TEST(SceneMemory, ThePaperSceneNeedsTwentyThreeMegabytesOnOneRank) {
  const config::Scene scene = paper_scene();
  ASSERT_EQ(scene.specimen.nx * scene.specimen.ny, 50);
  ASSERT_EQ(scene.grains.count, 400);
  // 200 gps x (400 x 280 B + 1000 B) + 50 elements x 1000 B.
  EXPECT_DOUBLE_EQ(scene_bytes(scene, 1), 200.0 * 113000.0 + 50000.0);
  // On 4 ranks rank 0 keeps 50 of the 200 gps, and the whole macro problem.
  EXPECT_DOUBLE_EQ(scene_bytes(scene, 4), 50.0 * 113000.0 + 50000.0);
  EXPECT_FALSE(scene_beyond_memory(scene, 1, {1ULL << 30, true}));
}

TEST(SceneMemory, AMillionByMillionMeshIsRefusedWithTheLimitAndTheRemedy) {
  config::Scene scene = paper_scene();
  scene.specimen.nx = scene.specimen.ny = 1000000;
  // 4e12 gps x 113 kB + 1e12 elements x 1 kB = 4.53e17 B.
  EXPECT_DOUBLE_EQ(scene_bytes(scene, 1), 4.0e12 * 113000.0 + 1.0e15);
  const auto why = scene_beyond_memory(scene, 1, {16ULL << 30, false});
  ASSERT_TRUE(why);
  EXPECT_EQ(*why,
            "specimen.nx x specimen.ny = 1000000 x 1000000 elements of grains.count = 400 grains "
            "a VE on 1 rank need at least 453 PB on rank 0 (280 B a grain, 1 kB a Gauss point and "
            "an element), more than the 17.2 GB of this machine's physical memory; use fewer "
            "elements or grains, or more ranks");
  const auto limited = scene_beyond_memory(scene, 8, {1ULL << 30, true});
  ASSERT_TRUE(limited);
  EXPECT_NE(limited->find("on 8 ranks"), std::string::npos);
  EXPECT_NE(limited->find("1.07 GB of the address-space limit (raise it with ulimit -v)"),
            std::string::npos);
}

}  // namespace
}  // namespace csm::app
