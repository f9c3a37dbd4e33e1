// Opening, validation and per-gp reading of the checkpoint layout described in Checkpoint.hpp.
#include "comm/CheckpointLayout.hpp"
#include "comm/MpiCheck.hpp"

#include <algorithm>
#include <iostream>

namespace csm::comm {

namespace {
/// The names of the datasets in a group, in HDF5's name order.
std::vector<std::string> member_names(hid_t group, const std::string& where) {
  std::vector<std::string> names;
  auto collect = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  h5_check(H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names),
           where + ": cannot list members");
  return names;
}
}  // namespace

CheckpointReader::CheckpointReader(MPI_Comm comm, const std::filesystem::path& path,
                                   std::optional<std::size_t> expected_gp)
    : path_(path) {
  silence_hdf5();
  const std::string where = "checkpoint " + path.string();
  if (!std::filesystem::exists(path)) throw CheckpointError(where + " does not exist");
  H5Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "H5Pcreate");
  h5_check(H5Pset_fapl_mpio(access.get(), comm, MPI_INFO_NULL), "H5Pset_fapl_mpio");
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.get());
  if (file_ < 0) throw CheckpointError(where + " cannot be opened: not an HDF5 file, or truncated");
  try {
    read_header(expected_gp);
    if (!checksummed_ && rank_of(comm) == 0)
      std::cerr << "csm: warning: " << where << " has format version " << kUncheckedCheckpointFormat
                << ", which carries no checksums: damage in it cannot be detected\n";
    read_columns();
    read_macro();
  } catch (...) {
    for (auto& column : columns_)
      if (column.dataset >= 0) H5Dclose(column.dataset);
    H5Fclose(file_);
    throw;
  }
}

CheckpointReader::~CheckpointReader() {
  for (auto& column : columns_)
    if (column.dataset >= 0) H5Dclose(column.dataset);
  H5Fclose(file_);
}

H5Handle CheckpointReader::open_verified(hid_t parent, const std::string& name,
                                         const std::string& prefix) const {
  const std::string where = "checkpoint " + path_.string();
  H5Handle dataset = open_dataset(parent, name, where);
  if (checksummed_) require_checksum(dataset.get(), where + ": " + prefix + name);
  return dataset;
}

void CheckpointReader::read_header(std::optional<std::size_t> expected_gp) {
  const std::string where = "checkpoint " + path_.string();
  const std::int64_t version = read_int_attribute(file_, "format_version", where);
  if (version != kCheckpointFormat && version != kUncheckedCheckpointFormat)
    throw CheckpointError(
        where + " has format version " + std::to_string(version) + "; this csm reads versions " +
        std::to_string(kUncheckedCheckpointFormat) + " and " + std::to_string(kCheckpointFormat));
  checksummed_ = version == kCheckpointFormat;
  const std::int64_t gp_count = read_int_attribute(file_, "gp_count", where);
  if (gp_count < 0) throw CheckpointError(where + " has a negative gp count");
  if (expected_gp && static_cast<std::size_t>(gp_count) != *expected_gp)
    throw CheckpointError(where + " holds " + std::to_string(gp_count) + " gps but the scene has " +
                          std::to_string(*expected_gp));
  n_gp_ = static_cast<std::size_t>(gp_count);
  writer_ranks_ = static_cast<int>(read_int_attribute(file_, "rank_count", where));
  header_.git_hash = read_string_attribute(file_, "git_hash", where);
  H5Handle scene = open_verified(file_, "scene");
  const auto bytes = read_whole<unsigned char>(scene.get(), H5T_NATIVE_UCHAR, where + ": scene");
  header_.scene.assign(bytes.begin(), bytes.end());
}

void CheckpointReader::read_columns() {
  const std::string where = "checkpoint " + path_.string();
  H5Handle points = open_group(file_, "points", where);
  for (auto table : kTables) {
    const std::string name = std::string("points/") + table_name(table);
    Table& t = tables_[static_cast<std::size_t>(table)];
    H5Handle offset = open_verified(file_, name + "/row_offset");
    H5Handle count = open_verified(file_, name + "/row_count");
    t.offset = read_whole<std::int64_t>(offset.get(), H5T_NATIVE_INT64,
                                        where + ": " + name + "/row_offset");
    t.count =
        read_whole<std::int64_t>(count.get(), H5T_NATIVE_INT64, where + ": " + name + "/row_count");
    if (t.offset.size() != n_gp_ || t.count.size() != n_gp_)
      throw CheckpointError(where + ": " + name + " index does not have one entry per gp");
    std::int64_t next = 0;
    for (std::size_t gp = 0; gp < n_gp_; ++gp) {
      if (t.offset[gp] != next || t.count[gp] < 0 ||
          __builtin_add_overflow(next, t.count[gp], &next))
        throw CheckpointError(where + ": inconsistent row offsets in " + name + " at gp " +
                              std::to_string(gp));
    }
    t.rows = next;
  }
  const auto entries = parse_schema(read_string_attribute(points.get(), "columns", where), where);
  require_rows_fit(entries, where);
  for (const SchemaEntry& entry : entries) {
    const std::string name = std::string("points/") + table_name(entry.table) + "/" + entry.name;
    H5Handle dataset = open_verified(file_, name);
    const std::int64_t rows = extent_of(dataset.get(), name);
    if (rows != tables_[static_cast<std::size_t>(entry.table)].rows)
      throw CheckpointError(where + ": " + name + " has " + std::to_string(rows) +
                            " rows, its index says " +
                            std::to_string(tables_[static_cast<std::size_t>(entry.table)].rows));
    columns_.push_back({entry.real, entry.table, entry.name, dataset.release()});
  }
}

void CheckpointReader::require_rows_fit(const std::vector<SchemaEntry>& entries,
                                        const std::string& where) const {
  for (auto table : kTables) {
    const Table& t = tables_[static_cast<std::size_t>(table)];
    const auto columns = static_cast<std::uint64_t>(std::count_if(
        entries.begin(), entries.end(), [&](const SchemaEntry& e) { return e.table == table; }));
    std::int64_t largest = 0;
    for (const std::int64_t count : t.count) largest = std::max(largest, count);
    // One gp's state holds all the columns of its rows at once (state()).
    require_memory(largest, 8 * std::max<std::uint64_t>(columns, 1),
                   where + ": points/" + table_name(table) + " (the rows of one gp, " +
                       std::to_string(columns) + " columns)");
  }
}

void CheckpointReader::read_macro() {
  const std::string where = "checkpoint " + path_.string();
  H5Handle reals = open_group(file_, "macro/real", where);
  for (const std::string& name : member_names(reals.get(), where)) {
    H5Handle dataset = open_verified(reals.get(), name, "macro/real/");
    macro_.reals[name] =
        read_whole<double>(dataset.get(), H5T_NATIVE_DOUBLE, where + ": macro/real/" + name);
  }
  H5Handle ints = open_group(file_, "macro/int", where);
  for (const std::string& name : member_names(ints.get(), where)) {
    H5Handle dataset = open_verified(ints.get(), name, "macro/int/");
    macro_.ints[name] =
        read_whole<std::int64_t>(dataset.get(), H5T_NATIVE_INT64, where + ": macro/int/" + name);
  }
}

namespace {
/// Reads rows [offset, offset + count) of a 1D dataset.
template <class T>
std::vector<T> read_rows(hid_t dataset, hid_t memory_type, std::int64_t offset, std::int64_t count,
                         const std::string& what) {
  std::vector<T> values(static_cast<std::size_t>(count));
  if (count == 0) return values;
  H5Handle file_space(H5Dget_space(dataset), H5Sclose, what);
  const hsize_t start = static_cast<hsize_t>(offset), length = static_cast<hsize_t>(count);
  h5_check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &start, nullptr, &length, nullptr),
           what);
  H5Handle memory_space(H5Screate_simple(1, &length, nullptr), H5Sclose, what);
  h5_check(H5Dread(dataset, memory_type, memory_space.get(), file_space.get(), H5P_DEFAULT,
                   values.data()),
           "cannot read " + what);
  return values;
}
}  // namespace

micro::FlatState CheckpointReader::state(std::size_t gp) const {
  if (gp >= n_gp_)
    throw CheckpointError("checkpoint " + path_.string() + ": gp " + std::to_string(gp) +
                          " out of range");
  micro::FlatState state;
  for (const Column& column : columns_) {
    const Table& t = tables_[static_cast<std::size_t>(column.table)];
    const std::string what = "checkpoint " + path_.string() + ": points/" +
                             table_name(column.table) + "/" + column.name + " of gp " +
                             std::to_string(gp);
    if (column.real)
      state.reals.push_back(
          {column.table, column.name,
           read_rows<double>(column.dataset, H5T_NATIVE_DOUBLE, t.offset[gp], t.count[gp], what)});
    else
      state.ints.push_back({column.table, column.name,
                            read_rows<std::int64_t>(column.dataset, H5T_NATIVE_INT64, t.offset[gp],
                                                    t.count[gp], what)});
  }
  return state;
}

}  // namespace csm::comm
