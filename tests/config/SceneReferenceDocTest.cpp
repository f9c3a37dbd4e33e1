// docs/scene-reference.md documents every key of the schema, in a table row of its own whose
// second cell is the key's default as the loader fills it.
#include "SceneFixtures.hpp"
#include "config/SceneFile.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace csm::config {
namespace {

std::string reference_page() {
  std::ifstream in(testing::repo_path("docs/scene-reference.md"));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A default as the page writes it or as to_yaml does: without backticks or quotes, numbers by
// value (1e-3 and 0.001 alike).
std::string normalised(std::string text) {
  text = std::regex_replace(text, std::regex("[`\"]"), "");
  try {
    std::size_t used = 0;
    const double x = std::stod(text, &used);
    if (used == text.size()) {
      std::ostringstream number;
      number << x;
      return number.str();
    }
  } catch (const std::exception&) {
  }
  return text;
}

TEST(SceneReferenceDoc, DocumentsEveryKey) {
  const std::string page = reference_page();
  ASSERT_FALSE(page.empty()) << "docs/scene-reference.md is missing";
  for (const std::string& path : scene_key_paths())
    EXPECT_NE(page.find("| `" + path + "` |"), std::string::npos) << path;
}

// The keys whose default derives from another key's value are said in words.
TEST(SceneReferenceDoc, GivesEachKeysDefaultAsTheLoaderFillsIt) {
  std::map<std::string, std::string> documented;
  std::istringstream page(reference_page());
  const std::regex row(R"(^\| `([a-z_.]+)` \| ([^|]*) \|)");
  for (std::string line; std::getline(page, line);) {
    std::smatch m;
    if (std::regex_search(line, m, row)) documented[m[1].str()] = m[2].str();
  }
  int compared = 0;
  for (const auto& [path, value] : testing::resolved(load_scene_text(testing::kMinimalScene))) {
    const std::string doc = documented[path];
    if (doc.find("**required**") != std::string::npos || path == "name" ||
        path == "preparation.pressure")
      continue;
    EXPECT_EQ(normalised(doc), normalised(value)) << path;
    ++compared;
  }
  EXPECT_GT(compared, 60);
}

}  // namespace
}  // namespace csm::config
