// docs/scene-reference.md documents every key of the schema, in a table row of its own.
#include "SceneFixtures.hpp"
#include "config/SceneFile.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace csm::config {
namespace {

TEST(SceneReferenceDoc, DocumentsEveryKey) {
  std::ifstream in(testing::repo_path("docs/scene-reference.md"));
  ASSERT_TRUE(in) << "docs/scene-reference.md is missing";
  std::ostringstream text;
  text << in.rdbuf();
  for (const std::string& path : scene_key_paths())
    EXPECT_NE(text.str().find("| `" + path + "` |"), std::string::npos) << path;
}

}  // namespace
}  // namespace csm::config
