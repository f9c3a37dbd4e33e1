// ParaView files written from a synthetic snapshot: counts, series and refusal to overwrite.
#include "comm/output/VtuWriter.hpp"
#include "tests/tools/SyntheticRun.hpp"
#include "tests/tools/TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace csm::output {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class VtuWriterTest : public ::testing::Test {
 protected:
  test::SyntheticBand band;
  MeshView mesh = test::structured_q8_mesh(band);
  test::TemporaryDirectory directory;
};

TEST_F(VtuWriterTest, WritesOneMeshAndOneGaussPointFilePerStep) {
  VtuWriter writer(directory.path(), mesh, FieldsFileMode::create);
  writer.write(test::synthetic_snapshot(band, mesh, 1, 0.01, 0));
  writer.write(test::synthetic_snapshot(band, mesh, 2, 0.02, 0.001));
  const std::string pvd = read_text(directory.path() / "mesh.pvd");
  EXPECT_EQ(count(pvd, "<DataSet"), 2u);
  EXPECT_EQ(count(read_text(directory.path() / "gauss_points.pvd"), "<DataSet"), 2u);
  const std::string vtu = read_text(directory.path() / "vtu/mesh_000002.vtu");
  EXPECT_NE(vtu.find("NumberOfPoints=\"181\" NumberOfCells=\"50\""), std::string::npos);
  // Float64 arrays: points, displacement and 9 element averages; Int64: the three cell arrays.
  EXPECT_EQ(count(vtu, "type=\"Float64\""), 11u);
  EXPECT_EQ(count(vtu, "type=\"Int64\""), 3u);
  const std::string gp = read_text(directory.path() / "vtu/gauss_points_000002.vtu");
  EXPECT_NE(gp.find("NumberOfPoints=\"200\" NumberOfCells=\"200\""), std::string::npos);
}

TEST_F(VtuWriterTest, RestartKeepsTheListedStepsAndNewRunRefusesThem) {
  VtuWriter(directory.path(), mesh, FieldsFileMode::create)
      .write(test::synthetic_snapshot(band, mesh, 1, 0.01, 0));
  EXPECT_THROW(VtuWriter(directory.path(), mesh, FieldsFileMode::create), std::runtime_error);
  VtuWriter restarted(directory.path(), mesh, FieldsFileMode::append);
  EXPECT_THROW(restarted.write(test::synthetic_snapshot(band, mesh, 1, 0.01, 0)),
               std::runtime_error);
  restarted.write(test::synthetic_snapshot(band, mesh, 2, 0.02, 0.001));
  const std::string pvd = read_text(directory.path() / "mesh.pvd");
  EXPECT_EQ(count(pvd, "<DataSet"), 2u);
  EXPECT_NE(pvd.find("vtu/mesh_000001.vtu"), std::string::npos);
}

TEST_F(VtuWriterTest, RestartMovesLaterStepFilesAside) {
  {
    VtuWriter first(directory.path(), mesh, FieldsFileMode::create);
    for (int step = 1; step <= 3; ++step)
      first.write(test::synthetic_snapshot(band, mesh, step, 0.01 * step, 0));
  }
  VtuWriter restarted(directory.path(), mesh, FieldsFileMode::append, 1);
  EXPECT_EQ(count(read_text(directory.path() / "mesh.pvd"), "<DataSet"), 1u);
  EXPECT_TRUE(
      std::filesystem::exists(directory.path() / "vtu/superseded_after_000001/mesh_000003.vtu"));
  EXPECT_TRUE(std::filesystem::exists(directory.path() /
                                      "vtu/superseded_after_000001/gauss_points_000002.vtu"));
  restarted.write(test::synthetic_snapshot(band, mesh, 2, 0.02, 0.001));
  EXPECT_EQ(count(read_text(directory.path() / "gauss_points.pvd"), "<DataSet"), 2u);
}

TEST_F(VtuWriterTest, RestartMovesAsideAStepFileTheKilledRunNeverListed) {
  VtuWriter(directory.path(), mesh, FieldsFileMode::create)
      .write(test::synthetic_snapshot(band, mesh, 1, 0.01, 0));
  // A kill after step 2's .vtu files and before its .pvd entries.
  for (const char* name : {"vtu/mesh_000002.vtu", "vtu/gauss_points_000002.vtu"})
    std::ofstream(directory.path() / name) << "<VTKFile/>";
  VtuWriter restarted(directory.path(), mesh, FieldsFileMode::append, 1);
  EXPECT_TRUE(std::filesystem::exists(directory.path() /
                                      "vtu/superseded_after_000001/gauss_points_000002.vtu"));
  restarted.write(test::synthetic_snapshot(band, mesh, 2, 0.02, 0.001));
  EXPECT_EQ(count(read_text(directory.path() / "mesh.pvd"), "<DataSet"), 2u);
}

}  // namespace
}  // namespace csm::output
