// The checkpoint layout on one rank: bit-exact round trip, and refusal of damaged files.
// Over 250 lines on purpose: one fixture (a written checkpoint) and every way of damaging it;
// the byte-level helpers sit next to the tests that use them.
#include "comm/Checkpoint.hpp"
#include "tests/comm/DamagePoint.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

namespace csm::comm {
namespace {

namespace fs = std::filesystem;
using testing::DamagePoint;
using testing::DamageSettings;

/// A fresh directory per test, removed afterwards.
class CheckpointFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("csm_ckpt_" + std::to_string(::getpid()) + "_" +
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
    write_checkpoint(MPI_COMM_SELF, path_, {"mesh: {nx: 5}\n", "abc123"}, macro, flat.size(),
                     local);
  }

  /// Changes the file with HDF5's serial API, as a damaged or foreign file would be.
  template <class Edit>
  void tamper(Edit edit) const {
    const hid_t file = H5Fopen(path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    edit(file);
    H5Fclose(file);
  }

  void expect_refused(const std::string& fragment) const {
    try {
      CheckpointReader reader(MPI_COMM_SELF, path_, 5);
      FAIL() << "a damaged checkpoint was accepted";
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }

  fs::path dir_, path_;
};

bool same_bits(const micro::FlatState& a, const micro::FlatState& b) {
  if (a.reals.size() != b.reals.size() || a.ints.size() != b.ints.size()) return false;
  for (std::size_t c = 0; c < a.reals.size(); ++c) {
    const auto &x = a.reals[c], &y = b.reals[c];
    if (x.name != y.name || x.table != y.table || x.values.size() != y.values.size()) return false;
    if (!x.values.empty() &&
        std::memcmp(x.values.data(), y.values.data(), 8 * x.values.size()) != 0)
      return false;
  }
  for (std::size_t c = 0; c < a.ints.size(); ++c)
    if (a.ints[c].name != b.ints[c].name || a.ints[c].table != b.ints[c].table ||
        a.ints[c].values != b.ints[c].values)
      return false;
  return true;
}

TEST_F(CheckpointFile, RoundTripIsBitExact) {
  const auto flat = states();
  write(flat);
  EXPECT_FALSE(fs::exists(path_.string() + ".tmp"));
  CheckpointReader reader(MPI_COMM_SELF, path_, 5);
  EXPECT_EQ(reader.gp_count(), 5u);
  EXPECT_EQ(reader.writer_ranks(), 1);
  EXPECT_EQ(reader.header().scene, "mesh: {nx: 5}\n");
  EXPECT_EQ(reader.header().git_hash, "abc123");
  EXPECT_EQ(reader.macro().ints.at("step"), std::vector<std::int64_t>{7});
  EXPECT_EQ(reader.macro().reals.at("displacement"),
            (std::vector<double>{0.5, -1.0 / 3.0, 1e-300}));
  EXPECT_TRUE(reader.macro().reals.at("empty").empty());
  for (std::size_t gp = 0; gp < 5; ++gp)
    EXPECT_TRUE(same_bits(reader.state(gp), flat[gp])) << "gp " << gp;
  // The restored point continues like the original: same committed history.
  const DamagePoint restored = DamagePoint::unflatten(reader.state(4));
  EXPECT_EQ(restored.history().size(), 4u);
}

TEST_F(CheckpointFile, PreparedStatesAreReadWithoutAnExpectedCount) {
  write(states());
  CheckpointReader reader(MPI_COMM_SELF, path_, std::nullopt);
  EXPECT_EQ(reader.gp_count(), 5u);
  EXPECT_TRUE(same_bits(reader.state(3), states()[3]));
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
  EXPECT_TRUE(same_bits(reader.state(2), flat[2]));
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
  expect_refused("truncated");
}

TEST_F(CheckpointFile, MissingFileIsRefused) { expect_refused("does not exist"); }

TEST_F(CheckpointFile, GpCountMismatchIsRefused) {
  write(states());
  try {
    CheckpointReader reader(MPI_COMM_SELF, path_, 6);
    FAIL() << "accepted 5 gps for a scene of 6";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("holds 5 gps but the scene has 6"), std::string::npos)
        << e.what();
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
  expect_refused("format version 99");
}

TEST_F(CheckpointFile, MissingDatasetIsRefused) {
  write(states());
  tamper([](hid_t file) { H5Ldelete(file, "points/grain/r", H5P_DEFAULT); });
  expect_refused("missing dataset 'points/grain/r'");
}

TEST_F(CheckpointFile, InconsistentOffsetsAreRefused) {
  write(states());
  tamper([](hid_t file) {
    const hid_t dataset = H5Dopen2(file, "points/contact/row_offset", H5P_DEFAULT);
    const std::int64_t offsets[5] = {0, 0, 2, 3, 6};  // gp 1 has 1 row: gp 2 must start at 1
    H5Dwrite(dataset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, offsets);
    H5Dclose(dataset);
  });
  expect_refused("inconsistent row offsets in points/contact at gp 2");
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

/// Every dataset of an HDF5 file, by path.
std::vector<std::string> dataset_paths(hid_t file) {
  std::vector<std::string> paths;
  auto collect = [](hid_t, const char* name, const H5O_info_t* info, void* data) -> herr_t {
    if (info->type == H5O_TYPE_DATASET)
      static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  H5Ovisit(file, H5_INDEX_NAME, H5_ITER_INC, collect, &paths);
  return paths;
}

/// File offset and size of a dataset's first stored bytes: its first chunk, or its contiguous
/// data; size 0 for a dataset that stores nothing.
std::pair<haddr_t, hsize_t> raw_bytes(hid_t dataset) {
  const hid_t layout = H5Dget_create_plist(dataset);
  const bool chunked = H5Pget_layout(layout) == H5D_CHUNKED;
  H5Pclose(layout);
  if (!chunked) return {H5Dget_offset(dataset), H5Dget_storage_size(dataset)};
  const hid_t space = H5Dget_space(dataset);
  hsize_t start = 0, size = 0;
  unsigned mask = 0;
  haddr_t address = HADDR_UNDEF;
  H5Dget_chunk_info(dataset, space, 0, &start, &mask, &address, &size);
  H5Sclose(space);
  return {address, size};
}

/// Flips three bytes in the middle of the `length` bytes at `offset` of the file.
void flip_bytes(const fs::path& path, haddr_t offset, hsize_t length) {
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  const auto middle = static_cast<std::streamoff>(offset + length / 2);
  for (std::streamoff k = 0; k < 3; ++k) {
    file.seekg(middle + k);
    const char byte = static_cast<char>(file.get() ^ 0x5a);
    file.seekp(middle + k);
    file.put(byte);
  }
}

/// Opens the file and reads every gp, as a restart does.
void read_everything(const fs::path& path) {
  CheckpointReader reader(MPI_COMM_SELF, path, 5);
  for (std::size_t gp = 0; gp < reader.gp_count(); ++gp) (void)reader.state(gp);
}

TEST_F(CheckpointFile, EveryDatasetCarriesAChecksum) {
  write(states());
  tamper([](hid_t file) {
    for (const std::string& name : dataset_paths(file)) {
      const hid_t dataset = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
      const hid_t layout = H5Dget_create_plist(dataset);
      unsigned flags = 0, config = 0;
      std::size_t values = 0;
      const bool checksummed = H5Pget_filter_by_id2(layout, H5Z_FILTER_FLETCHER32, &flags, &values,
                                                    nullptr, 0, nullptr, &config) >= 0;
      EXPECT_TRUE(checksummed || H5Dget_storage_size(dataset) == 0) << name;
      H5Pclose(layout);
      H5Dclose(dataset);
    }
  });
}

TEST_F(CheckpointFile, ThreeFlippedBytesInAnyDatasetAreRefusedNamingIt) {
  write(states());
  const fs::path pristine = dir_ / "pristine.h5";
  fs::copy_file(path_, pristine);
  std::vector<std::pair<std::string, std::pair<haddr_t, hsize_t>>> targets;
  tamper([&](hid_t file) {
    for (const std::string& name : dataset_paths(file)) {
      const hid_t dataset = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
      const auto where = raw_bytes(dataset);
      if (where.second > 0) targets.emplace_back(name, where);
      H5Dclose(dataset);
    }
  });
  ASSERT_GE(targets.size(), 20u);  // scene, 6 index arrays, 12 columns, the macro arrays
  for (const auto& [name, where] : targets) {
    fs::copy_file(pristine, path_, fs::copy_options::overwrite_existing);
    flip_bytes(path_, where.first, where.second);
    try {
      read_everything(path_);
      ADD_FAILURE() << "three flipped bytes in " << name << " were accepted";
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("Fletcher32"), std::string::npos) << e.what();
    }
  }
}

/// Rewrites every dataset of the file contiguous and without checksum, as version 2 wrote them.
void drop_checksums(hid_t file) {
  for (const std::string& name : dataset_paths(file)) {
    const hid_t dataset = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
    const hid_t type = H5Dget_type(dataset), space = H5Dget_space(dataset);
    std::vector<unsigned char> bytes(H5Tget_size(type) *
                                     static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    if (!bytes.empty()) H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
    H5Dclose(dataset);
    H5Ldelete(file, name.c_str(), H5P_DEFAULT);
    const hid_t plain =
        H5Dcreate2(file, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (!bytes.empty()) H5Dwrite(plain, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
    H5Dclose(plain);
    H5Sclose(space);
    H5Tclose(type);
  }
}

void set_version(hid_t file, std::int64_t version) {
  const hid_t attribute = H5Aopen(file, "format_version", H5P_DEFAULT);
  H5Awrite(attribute, H5T_NATIVE_INT64, &version);
  H5Aclose(attribute);
}

TEST_F(CheckpointFile, VersionTwoWithoutChecksumsIsReadWithAWarning) {
  const auto flat = states();
  write(flat);
  tamper([](hid_t file) {
    drop_checksums(file);
    set_version(file, 2);
  });
  ::testing::internal::CaptureStderr();
  CheckpointReader reader(MPI_COMM_SELF, path_, 5);
  const std::string warning = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(warning.find("carries no checksums"), std::string::npos) << warning;
  for (std::size_t gp = 0; gp < 5; ++gp)
    EXPECT_TRUE(same_bits(reader.state(gp), flat[gp])) << "gp " << gp;
}

TEST_F(CheckpointFile, VersionThreeWithoutChecksumsIsRefused) {
  write(states());
  tamper(drop_checksums);
  expect_refused("carries no checksum");
}

/// Replaces dataset `name` by a chunked, checksummed one declared `length` values long that
/// stores nothing: a file of a few kB that declares gigabytes.
void declare_long(hid_t file, const char* name, hid_t type, hsize_t length) {
  H5Ldelete(file, name, H5P_DEFAULT);
  const hid_t space = H5Screate_simple(1, &length, nullptr);
  const hid_t layout = H5Pcreate(H5P_DATASET_CREATE);
  const hsize_t chunk = 8192;
  H5Pset_chunk(layout, 1, &chunk);
  H5Pset_fletcher32(layout);
  H5Dclose(H5Dcreate2(file, name, type, space, H5P_DEFAULT, layout, H5P_DEFAULT));
  H5Pclose(layout);
  H5Sclose(space);
}

TEST_F(CheckpointFile, DeclaredSizesBeyondMemoryAreRefusedBeforeReading) {
  // 10¹² doubles = 8 TB, more than any machine this runs on: refused with the numbers, not
  // allocated (std::bad_alloc) or read.
  write(states());
  tamper([](hid_t file) {
    declare_long(file, "macro/real/displacement", H5T_IEEE_F64LE, 1000000000000ULL);
  });
  expect_refused(
      "macro/real/displacement declares more values than memory holds: 1000000000000 x 8 B = 8 TB");
}

TEST_F(CheckpointFile, RowCountsThatOverflowAreRefused) {
  // gp 3 declares 2⁶² grain rows and gp 4 as many: their sum wraps a signed 64-bit integer.
  write(states());
  tamper([](hid_t file) {
    for (const char* name : {"points/grain/row_offset", "points/grain/row_count"}) {
      const hid_t dataset = H5Dopen2(file, name, H5P_DEFAULT);
      std::int64_t values[5] = {};
      H5Dread(dataset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values);
      if (std::string(name).ends_with("count"))
        values[3] = values[4] = std::int64_t{1} << 62;
      else
        values[4] = values[3] + (std::int64_t{1} << 62);
      H5Dwrite(dataset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values);
      H5Dclose(dataset);
    }
  });
  expect_refused("inconsistent row offsets in points/grain at gp 4");
}

}  // namespace
}  // namespace csm::comm
