// fields.h5 written from a synthetic snapshot and read back with the HDF5 C API.
#include "comm/output/FieldsWriter.hpp"
#include "comm/output/StrainMeasures.hpp"
#include "tests/tools/SyntheticRun.hpp"
#include "tests/tools/TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <vector>

namespace csm::output {
namespace {

using test::SyntheticBand;

/// A dataset's shape and its values as doubles (integer datasets are converted by HDF5).
struct ReadBack {
  std::vector<hsize_t> dims;
  std::vector<double> values;
};

ReadBack read_dataset(hid_t file, const std::string& path) {
  h5::H5Id set(H5Dopen2(file, path.c_str(), H5P_DEFAULT), "open of " + path);
  h5::H5Id space(H5Dget_space(set.get()), "space of " + path);
  ReadBack out;
  out.dims.resize(std::size_t(H5Sget_simple_extent_ndims(space.get())));
  H5Sget_simple_extent_dims(space.get(), out.dims.data(), nullptr);
  hsize_t count = 1;
  for (hsize_t d : out.dims) count *= d;
  out.values.resize(count);
  h5::check(H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.values.data()),
            "read of " + path);
  return out;
}

double read_double_attribute(hid_t location, const std::string& name) {
  h5::H5Id attribute(H5Aopen(location, name.c_str(), H5P_DEFAULT), "open of " + name);
  double value = 0;
  h5::check(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value), "read of " + name);
  return value;
}

class FieldsWriterTest : public ::testing::Test {
 protected:
  SyntheticBand band;
  MeshView mesh = test::structured_q8_mesh(band);
  test::TemporaryDirectory directory;
  std::filesystem::path path = directory.path() / "fields.h5";
};

TEST_F(FieldsWriterTest, MeshAndStepReadBackWithShapesAndValues) {
  const FieldSnapshot s = test::synthetic_snapshot(band, mesh, 7, 0.02, 0.001);
  FieldsWriter(path, mesh, FieldsFileMode::create).write(s);

  h5::H5Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open");
  EXPECT_EQ(h5::read_string_attribute(file.get(), "format"), "csm-fields");
  EXPECT_EQ(h5::read_int_attribute(file.get(), "version"), 2);
  h5::H5Id mesh_group(H5Gopen2(file.get(), "mesh", H5P_DEFAULT), "open of /mesh");
  EXPECT_EQ(h5::read_int_attribute(mesh_group.get(), "nx"), 5);
  EXPECT_EQ(h5::read_int_attribute(mesh_group.get(), "ny"), 10);

  const ReadBack nodes = read_dataset(file.get(), "/mesh/nodes");
  ASSERT_EQ(nodes.dims, (std::vector<hsize_t>{181, 2}));  // 11*21 - 5*10 nodes
  const ReadBack elements = read_dataset(file.get(), "/mesh/elements");
  ASSERT_EQ(elements.dims, (std::vector<hsize_t>{50, 8}));
  // Element 0's corner 2 (top right) is the node at (0.01, 0.01).
  const auto corner = std::size_t(elements.values[2]);
  EXPECT_DOUBLE_EQ(nodes.values[2 * corner], 0.01);
  EXPECT_DOUBLE_EQ(nodes.values[2 * corner + 1], 0.01);
  EXPECT_EQ(read_dataset(file.get(), "/mesh/gauss_points").dims, (std::vector<hsize_t>{200, 2}));

  h5::H5Id step(H5Gopen2(file.get(), "steps/000007", H5P_DEFAULT), "open of the step");
  EXPECT_EQ(h5::read_int_attribute(step.get(), "step"), 7);
  EXPECT_DOUBLE_EQ(read_double_attribute(step.get(), "axial_strain"), 0.02);
  EXPECT_DOUBLE_EQ(read_double_attribute(step.get(), "q"), 7e7);

  const ReadBack F = read_dataset(file.get(), "/steps/000007/F");
  ASSERT_EQ(F.dims, (std::vector<hsize_t>{200, 4}));
  const ReadBack E = read_dataset(file.get(), "/steps/000007/green_lagrange");
  ASSERT_EQ(E.dims, (std::vector<hsize_t>{200, 3}));
  const ReadBack vm = read_dataset(file.get(), "/steps/000007/von_mises_strain");
  ASSERT_EQ(vm.dims, (std::vector<hsize_t>{200}));
  for (std::size_t gp : {0u, 57u, 199u}) {
    const Eigen::Matrix2d& Fg = s.gp.F[gp];
    EXPECT_DOUBLE_EQ(F.values[4 * gp + 1], Fg(0, 1));  // row-major 11, 12, 21, 22
    EXPECT_DOUBLE_EQ(F.values[4 * gp + 2], Fg(1, 0));
    const Eigen::Matrix2d Eg = green_lagrange(Fg);
    EXPECT_DOUBLE_EQ(E.values[3 * gp + 1], Eg(1, 1));
    EXPECT_DOUBLE_EQ(E.values[3 * gp + 2], Eg(0, 1));
    EXPECT_DOUBLE_EQ(vm.values[gp], von_mises_strain(Eg));
  }
  const ReadBack bonds = read_dataset(file.get(), "/steps/000007/broken_bonds");
  EXPECT_EQ(bonds.values[57], double(s.gp.broken_bonds(57)));
  const ReadBack u = read_dataset(file.get(), "/steps/000007/displacement");
  ASSERT_EQ(u.dims, (std::vector<hsize_t>{181, 2}));
  EXPECT_DOUBLE_EQ(u.values[2 * 180 + 1], s.displacement(180, 1));
  for (const char* name : {"gp_coordinates", "cauchy", "void_ratio", "coordination",
                           "cohesive_coordination", "ve_cost"})
    EXPECT_EQ(read_dataset(file.get(), std::string("/steps/000007/") + name).dims.front(), 200u)
        << name;
}

// The boundary conditions a reader needs to recompute the force balance (check_equilibrium):
// written into a new file, kept as they are by a restart that appends.
TEST_F(FieldsWriterTest, LoadingIsWrittenOnceIntoANewFile) {
  FieldsWriter(path, mesh, FieldsFileMode::create, -1, LoadingView{"extension", "rough", 7e6});
  FieldsWriter(path, mesh, FieldsFileMode::append, 0, LoadingView{"compression", "smooth", 2e6});
  h5::H5Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open");
  h5::H5Id loading(H5Gopen2(file.get(), "loading", H5P_DEFAULT), "open of /loading");
  EXPECT_EQ(h5::read_string_attribute(loading.get(), "test"), "extension");
  EXPECT_EQ(h5::read_string_attribute(loading.get(), "platen"), "rough");
  EXPECT_EQ(read_double_attribute(loading.get(), "confining_pressure"), 7e6);
  const std::filesystem::path bare = directory.path() / "bare.h5";
  FieldsWriter(bare, mesh, FieldsFileMode::create);
  h5::H5Id without(H5Fopen(bare.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open");
  EXPECT_FALSE(h5::has_link(without.get(), "loading"));
}

TEST_F(FieldsWriterTest, EveryDatasetCarriesAChecksum) {
  FieldsWriter(path, mesh, FieldsFileMode::create)
      .write(test::synthetic_snapshot(band, mesh, 7, 0.02, 0.001));
  h5::H5Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open");
  std::vector<std::string> names;
  auto collect = [](hid_t, const char* name, const H5O_info_t* info, void* data) -> herr_t {
    if (info->type == H5O_TYPE_DATASET)
      static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  H5Ovisit(file.get(), H5_INDEX_NAME, H5_ITER_INC, collect, &names);
  ASSERT_GE(names.size(), 14u);  // 3 of the mesh, 11 of the step
  for (const std::string& name : names) {
    h5::H5Id set(H5Dopen2(file.get(), name.c_str(), H5P_DEFAULT), "open of " + name);
    h5::H5Id layout(H5Dget_create_plist(set.get()), "layout of " + name);
    unsigned flags = 0, config = 0;
    std::size_t values = 0;
    EXPECT_GE(H5Pget_filter_by_id2(layout.get(), H5Z_FILTER_FLETCHER32, &flags, &values, nullptr, 0,
                                   nullptr, &config),
              0)
        << name;
  }
}

TEST_F(FieldsWriterTest, RefusesToOverwriteAnExistingFile) {
  std::ofstream(path) << "earlier results";
  EXPECT_THROW(FieldsWriter(path, mesh, FieldsFileMode::create), std::runtime_error);
  std::ifstream kept(path);
  std::string text;
  std::getline(kept, text);
  EXPECT_EQ(text, "earlier results");
}

TEST_F(FieldsWriterTest, AppendKeepsEarlierStepsAndRefusesARepeatedStep) {
  FieldsWriter(path, mesh, FieldsFileMode::create)
      .write(test::synthetic_snapshot(band, mesh, 1, 0.01, 0));
  FieldsWriter restarted(path, mesh, FieldsFileMode::append);
  restarted.write(test::synthetic_snapshot(band, mesh, 2, 0.02, 0.001));
  EXPECT_THROW(restarted.write(test::synthetic_snapshot(band, mesh, 2, 0.02, 0.001)),
               std::runtime_error);
  h5::H5Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open");
  EXPECT_TRUE(h5::has_link(file.get(), "/steps/000001"));
  EXPECT_TRUE(h5::has_link(file.get(), "/steps/000002"));
}

TEST_F(FieldsWriterTest, RestartMovesLaterStepsAsideInsteadOfOverwriting) {
  {
    FieldsWriter first(path, mesh, FieldsFileMode::create);
    for (int step = 1; step <= 3; ++step)
      first.write(test::synthetic_snapshot(band, mesh, step, 0.01 * step, 0));
  }
  // Restart from the checkpoint of step 1: steps 2 and 3 are written again.
  FieldsWriter restarted(path, mesh, FieldsFileMode::append, 1);
  restarted.write(test::synthetic_snapshot(band, mesh, 2, 0.02, 0.001));
  h5::H5Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open");
  h5::H5Id steps(H5Gopen2(file.get(), "steps", H5P_DEFAULT), "open of /steps");
  EXPECT_EQ(h5::link_names(steps.get()), (std::vector<std::string>{"000001", "000002"}));
  h5::H5Id aside(H5Gopen2(file.get(), "superseded/after_000001", H5P_DEFAULT), "open");
  EXPECT_EQ(h5::link_names(aside.get()), (std::vector<std::string>{"000002", "000003"}));
  EXPECT_DOUBLE_EQ(read_dataset(file.get(), "/superseded/after_000001/000003/F").values[0], 1.0);
}

TEST_F(FieldsWriterTest, AppendRefusesAnotherMesh) {
  FieldsWriter(path, mesh, FieldsFileMode::create);
  SyntheticBand other = band;
  other.nx = 4;
  EXPECT_THROW(FieldsWriter(path, test::structured_q8_mesh(other), FieldsFileMode::append),
               std::runtime_error);
}

TEST_F(FieldsWriterTest, RejectsASnapshotOfTheWrongSize) {
  FieldsWriter writer(path, mesh, FieldsFileMode::create);
  FieldSnapshot s = test::synthetic_snapshot(band, mesh, 1, 0.01, 0);
  s.gp.void_ratio.resize(199);
  try {
    writer.write(s);
    FAIL() << "a short void_ratio was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("void_ratio"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace csm::output
