// The checkpoint layout on one rank: bit-exact round trip, and refusal of damaged files.
#include "comm/Checkpoint.hpp"
#include "tests/comm/DamagePoint.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <unistd.h>

namespace csm::comm {
namespace {

namespace fs = std::filesystem;
using testing::DamagePoint;
using testing::DamageSettings;

/// A fresh directory per test, removed afterwards.
class CheckpointFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("csm_ckpt_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = dir_ / "ckpt.h5";
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Five points with 2..6 grain rows and histories of 0..4 commits (gp 0 has an empty table).
  std::vector<micro::FlatState> states() const {
    std::vector<micro::FlatState> flat;
    for (std::size_t gp = 0; gp < 5; ++gp) {
      DamageSettings s;
      s.grains = 2 + gp;
      DamagePoint p(gp, s);
      for (std::size_t c = 0; c < gp; ++c) {
        Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
        F(0, 0) += 1e-3 * double(c + 1) / 3.0;
        (void)p.evaluate(F, false);
        p.commit();
      }
      flat.push_back(p.flatten());
    }
    // Values that a careless format would not keep: -0, a denormal, the largest double.
    flat[1].reals[0].values[0] = -0.0;
    flat[2].reals[0].values[0] = std::numeric_limits<double>::denorm_min();
    flat[3].ints[0].values[0] = std::numeric_limits<std::int64_t>::min();
    flat[4].reals[7].values[0] = std::numeric_limits<double>::max();
    return flat;
  }

  void write(const std::vector<micro::FlatState>& flat) const {
    LocalStates local;
    for (std::size_t gp = 0; gp < flat.size(); ++gp) local.emplace_back(gp, &flat[gp]);
    MacroSection macro;
    macro.reals["displacement"] = {0.5, -1.0 / 3.0, 1e-300};
    macro.reals["empty"] = {};
    macro.ints["step"] = {7};
    writeCheckpoint(MPI_COMM_SELF, path_, {"mesh: {nx: 5}\n", "abc123"}, macro, flat.size(), local);
  }

  /// Changes the file with HDF5's serial API, as a damaged or foreign file would be.
  template <class Edit>
  void tamper(Edit edit) const {
    const hid_t file = H5Fopen(path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    edit(file);
    H5Fclose(file);
  }

  void expectRefused(const std::string& fragment) const {
    try {
      CheckpointReader reader(MPI_COMM_SELF, path_, 5);
      FAIL() << "a damaged checkpoint was accepted";
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }

  fs::path dir_, path_;
};

bool sameBits(const micro::FlatState& a, const micro::FlatState& b) {
  if (a.reals.size() != b.reals.size() || a.ints.size() != b.ints.size()) return false;
  for (std::size_t c = 0; c < a.reals.size(); ++c) {
    const auto &x = a.reals[c], &y = b.reals[c];
    if (x.name != y.name || x.table != y.table || x.values.size() != y.values.size()) return false;
    if (!x.values.empty() && std::memcmp(x.values.data(), y.values.data(), 8 * x.values.size()) != 0) return false;
  }
  for (std::size_t c = 0; c < a.ints.size(); ++c)
    if (a.ints[c].name != b.ints[c].name || a.ints[c].table != b.ints[c].table || a.ints[c].values != b.ints[c].values)
      return false;
  return true;
}

TEST_F(CheckpointFile, RoundTripIsBitExact) {
  const auto flat = states();
  write(flat);
  EXPECT_FALSE(fs::exists(path_.string() + ".tmp"));
  CheckpointReader reader(MPI_COMM_SELF, path_, 5);
  EXPECT_EQ(reader.gpCount(), 5u);
  EXPECT_EQ(reader.writerRanks(), 1);
  EXPECT_EQ(reader.header().scene, "mesh: {nx: 5}\n");
  EXPECT_EQ(reader.header().git_hash, "abc123");
  EXPECT_EQ(reader.macro().ints.at("step"), std::vector<std::int64_t>{7});
  EXPECT_EQ(reader.macro().reals.at("displacement"), (std::vector<double>{0.5, -1.0 / 3.0, 1e-300}));
  EXPECT_TRUE(reader.macro().reals.at("empty").empty());
  for (std::size_t gp = 0; gp < 5; ++gp) EXPECT_TRUE(sameBits(reader.state(gp), flat[gp])) << "gp " << gp;
  // The restored point continues like the original: same committed history.
  const DamagePoint restored = DamagePoint::unflatten(reader.state(4));
  EXPECT_EQ(restored.history().size(), 4u);
}

TEST_F(CheckpointFile, PreparedStatesAreReadWithoutAnExpectedCount) {
  write(states());
  CheckpointReader reader(MPI_COMM_SELF, path_, std::nullopt);
  EXPECT_EQ(reader.gpCount(), 5u);
  EXPECT_TRUE(sameBits(reader.state(3), states()[3]));
  EXPECT_THROW((void)reader.state(5), CheckpointError);
}

TEST_F(CheckpointFile, StaleTemporaryOfACrashedWriteIsReplaced) {
  {
    std::ofstream stale(path_.string() + ".tmp");
    stale << "half a checkpoint";
  }
  const auto flat = states();
  write(flat);
  EXPECT_FALSE(fs::exists(path_.string() + ".tmp"));
  CheckpointReader reader(MPI_COMM_SELF, path_, 5);
  EXPECT_TRUE(sameBits(reader.state(2), flat[2]));
}

TEST_F(CheckpointFile, ExistingFileIsNotOverwritten) {
  write(states());
  const auto before = fs::file_size(path_);
  EXPECT_THROW(write(states()), CheckpointError);
  EXPECT_EQ(fs::file_size(path_), before);
}

TEST_F(CheckpointFile, TruncatedFileIsRefused) {
  write(states());
  fs::resize_file(path_, fs::file_size(path_) / 2);
  expectRefused("truncated");
}

TEST_F(CheckpointFile, MissingFileIsRefused) { expectRefused("does not exist"); }

TEST_F(CheckpointFile, GpCountMismatchIsRefused) {
  write(states());
  try {
    CheckpointReader reader(MPI_COMM_SELF, path_, 6);
    FAIL() << "accepted 5 gps for a scene of 6";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("holds 5 gps but the scene has 6"), std::string::npos) << e.what();
  }
}

TEST_F(CheckpointFile, WrongVersionIsRefused) {
  write(states());
  tamper([](hid_t file) {
    const hid_t attribute = H5Aopen(file, "format_version", H5P_DEFAULT);
    const std::int64_t version = 99;
    H5Awrite(attribute, H5T_NATIVE_INT64, &version);
    H5Aclose(attribute);
  });
  expectRefused("format version 99");
}

TEST_F(CheckpointFile, MissingDatasetIsRefused) {
  write(states());
  tamper([](hid_t file) { H5Ldelete(file, "points/grain/r", H5P_DEFAULT); });
  expectRefused("missing dataset 'points/grain/r'");
}

TEST_F(CheckpointFile, InconsistentOffsetsAreRefused) {
  write(states());
  tamper([](hid_t file) {
    const hid_t dataset = H5Dopen2(file, "points/contact/row_offset", H5P_DEFAULT);
    const std::int64_t offsets[5] = {0, 0, 2, 3, 6};  // gp 1 has 1 row: gp 2 must start at 1
    H5Dwrite(dataset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, offsets);
    H5Dclose(dataset);
  });
  expectRefused("inconsistent row offsets in points/contact at gp 2");
}

TEST_F(CheckpointFile, StatesWithDifferentColumnsAreRefused) {
  auto flat = states();
  flat[3].reals.pop_back();
  EXPECT_THROW(write(flat), CheckpointError);
  EXPECT_FALSE(fs::exists(path_));
}

TEST_F(CheckpointFile, ColumnNamesTheLayoutCannotCarryAreRefused) {
  auto flat = states();
  for (auto& state : flat) state.reals[0].name = "kappa/total";
  EXPECT_THROW(write(flat), CheckpointError);
  for (auto& state : flat) state.reals[0].name = "row_count";
  EXPECT_THROW(write(flat), CheckpointError);
  EXPECT_FALSE(fs::exists(path_));
}

}  // namespace
}  // namespace csm::comm
