// Collective writing of the checkpoint layout described in Checkpoint.hpp.
//
// One file over 250 lines on purpose: it is the write in the order it happens (agree on the
// schema, index the rows, reserve the bytes, write into a .tmp, publish), and every step uses
// the same few file-local helpers; split, a reader would have to follow it across files.
#include "comm/ArchiveBytes.hpp"
#include "comm/CheckpointLayout.hpp"
#include "comm/DurableFile.hpp"
#include "comm/MpiCheck.hpp"

#include <algorithm>
#include <array>
#include <system_error>

namespace csm::comm {

namespace {

/// Throws the same CheckpointError on every rank if any rank has an error (the first rank's
/// message), so that no rank is left alone in a collective call.
void agree(MPI_Comm comm, const std::string& local_error) {
  const int rank = rank_of(comm);
  int first = local_error.empty() ? size_of(comm) : rank;
  int first_bad = 0;
  check_mpi(MPI_Allreduce(&first, &first_bad, 1, MPI_INT, MPI_MIN, comm), "MPI_Allreduce (error)");
  if (first_bad == size_of(comm)) return;
  std::string message = local_error;
  broadcast_bytes(comm, message, first_bad);
  throw CheckpointError(message);
}

/// How long a rank whose HDF5 call failed may take to reach the agreement on the error before
/// the fuse ends the job (see h5_failure_fuse): the others may be held in a collective call.
constexpr double kStuckPeersS = 10.0;

/// The longest a healthy collective write may take: 600 s plus 1 s per MB, far above the 0.1 s
/// of a 114 kB smoke checkpoint here (10.6 s for 64 ranks oversubscribed on 2 cores) and above
/// a slow shared file system's; it only has to end a write that HDF5 will never finish.
double write_deadline(std::uintmax_t bytes) { return 600.0 + 1e-6 * static_cast<double>(bytes); }

/// Installs a fuse as h5_failure_fuse for a scope.
class FuseScope {
 public:
  explicit FuseScope(const FailureFuse& fuse) { h5_failure_fuse = &fuse; }
  ~FuseScope() { h5_failure_fuse = nullptr; }
  FuseScope(const FuseScope&) = delete;
  FuseScope& operator=(const FuseScope&) = delete;
};

/// Rows of each table in one state; the columns of a table must agree on it.
std::array<std::int64_t, 3> row_counts(const micro::FlatState& state, std::size_t gp) {
  std::array<std::int64_t, 3> rows{-1, -1, -1};
  auto see = [&](micro::StateTable table, std::size_t length, const std::string& name) {
    auto& r = rows[static_cast<std::size_t>(table)];
    if (r >= 0 && r != static_cast<std::int64_t>(length))
      throw CheckpointError("gp " + std::to_string(gp) + ": column " + table_name(table) + "/" +
                            name + " has " + std::to_string(length) + " rows, its table " +
                            std::to_string(r));
    r = static_cast<std::int64_t>(length);
  };
  for (const auto& c : state.reals) see(c.table, c.values.size(), c.name);
  for (const auto& c : state.ints) see(c.table, c.values.size(), c.name);
  for (auto& r : rows) r = std::max<std::int64_t>(r, 0);
  return rows;
}

/// The column list every state must have: that of the lowest rank holding a state.
std::string shared_schema(MPI_Comm comm, const LocalStates& states) {
  const int size = size_of(comm);
  int mine = states.empty() ? size : rank_of(comm);
  int source = 0;
  check_mpi(MPI_Allreduce(&mine, &source, 1, MPI_INT, MPI_MIN, comm), "MPI_Allreduce (schema)");
  std::string schema, error;
  try {
    if (!states.empty()) schema = schema_of(*states.front().second);
  } catch (const CheckpointError& e) {
    error = e.what();
  }
  agree(comm, error);
  if (source < size) broadcast_bytes(comm, schema, source);
  return schema;
}

/// Per table and gp, the row count (summed over ranks: each gp has one owner) and owner count.
struct GlobalIndex {
  std::array<std::vector<std::int64_t>, 3> count, offset;
};

GlobalIndex global_index(MPI_Comm comm, std::size_t n_gp, const LocalStates& states,
                         const std::string& schema) {
  std::vector<std::int64_t> local(4 * n_gp, 0);  // 3 tables of counts, then owners
  std::string error;
  try {
    for (const auto& [gp, state] : states) {
      if (gp >= n_gp)
        throw CheckpointError("gp " + std::to_string(gp) + " out of range (" +
                              std::to_string(n_gp) + " gps)");
      if (schema_of(*state) != schema)
        throw CheckpointError("gp " + std::to_string(gp) +
                              " has another column set than the others");
      const auto rows = row_counts(*state, gp);
      for (std::size_t t = 0; t < 3; ++t) local[t * n_gp + gp] = rows[t];
      local[3 * n_gp + gp] += 1;
    }
  } catch (const CheckpointError& e) {
    error = e.what();
  }
  agree(comm, error);
  std::vector<std::int64_t> global(local.size(), 0);
  check_mpi(MPI_Allreduce(local.data(), global.data(), static_cast<int>(local.size()), MPI_INT64_T,
                          MPI_SUM, comm),
            "MPI_Allreduce (index)");
  for (std::size_t gp = 0; gp < n_gp; ++gp)
    if (global[3 * n_gp + gp] != 1)
      throw CheckpointError("gp " + std::to_string(gp) + " is owned by " +
                            std::to_string(global[3 * n_gp + gp]) + " ranks, not one");
  GlobalIndex index;
  for (std::size_t t = 0; t < 3; ++t) {
    index.count[t].assign(global.begin() + static_cast<std::ptrdiff_t>(t * n_gp),
                          global.begin() + static_cast<std::ptrdiff_t>((t + 1) * n_gp));
    index.offset[t].assign(n_gp, 0);
    for (std::size_t gp = 1; gp < n_gp; ++gp)
      index.offset[t][gp] = index.offset[t][gp - 1] + index.count[t][gp - 1];
  }
  return index;
}

/// Contiguous file ranges (offset, count) of this rank's rows of one table, merged.
std::vector<std::array<hsize_t, 2>> runs_of(const LocalStates& states, const GlobalIndex& index,
                                            std::size_t table) {
  std::vector<std::array<hsize_t, 2>> runs;
  for (const auto& entry : states) {
    const auto offset = static_cast<hsize_t>(index.offset[table][entry.first]);
    const auto count = static_cast<hsize_t>(index.count[table][entry.first]);
    if (count == 0) continue;
    if (!runs.empty() && runs.back()[0] + runs.back()[1] == offset)
      runs.back()[1] += count;
    else
      runs.push_back({offset, count});
  }
  return runs;
}

/// A collective write of `values` into the `runs` of a 1D dataset (no runs: this rank writes
/// nothing but still takes part). A write that fails on one rank (a full disk) fails on every
/// rank, or the others would wait for it in the next collective call.
template <class T>
void write_runs(MPI_Comm comm, hid_t dataset, hid_t memory_type, const std::vector<T>& values,
                const std::vector<std::array<hsize_t, 2>>& runs, const std::string& what) {
  H5Handle file_space(H5Dget_space(dataset), H5Sclose, what);
  if (runs.empty()) h5_check(H5Sselect_none(file_space.get()), what);
  for (std::size_t i = 0; i < runs.size(); ++i)
    h5_check(H5Sselect_hyperslab(file_space.get(), i == 0 ? H5S_SELECT_SET : H5S_SELECT_OR,
                                 &runs[i][0], nullptr, &runs[i][1], nullptr),
             what);
  // An empty selection still needs a valid extent: a one-element space with nothing selected.
  const hsize_t length = std::max<std::size_t>(values.size(), 1);
  H5Handle memory_space(H5Screate_simple(1, &length, nullptr), H5Sclose, what);
  if (values.empty()) h5_check(H5Sselect_none(memory_space.get()), what);
  H5Handle transfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose, what);
  h5_check(H5Pset_dxpl_mpio(transfer.get(), H5FD_MPIO_COLLECTIVE), what);
  static const T dummy{};
  std::string error;
  try {
    h5_check(H5Dwrite(dataset, memory_type, memory_space.get(), file_space.get(), transfer.get(),
                      values.empty() ? &dummy : values.data()),
             "cannot write " + what);
  } catch (const CheckpointError& e) {
    error = e.what();
  }
  agree(comm, error);
}

H5Handle create_dataset(hid_t parent, const std::string& name, hid_t file_type,
                        std::int64_t length) {
  const auto extent = static_cast<hsize_t>(length);
  H5Handle space(H5Screate_simple(1, &extent, nullptr), H5Sclose, name);
  const H5Handle layout = checksummed_layout(length);
  return H5Handle(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT,
                             layout.get(), H5P_DEFAULT),
                  H5Dclose, "cannot create dataset " + name);
}

/// An array known on every rank, written by rank 0 alone.
template <class T>
void write_by_root(MPI_Comm comm, hid_t parent, const std::string& name, hid_t file_type,
                   hid_t memory_type, const std::vector<T>& values) {
  H5Handle dataset =
      create_dataset(parent, name, file_type, static_cast<std::int64_t>(values.size()));
  if (values.empty()) return;  // every rank knows the size: nobody writes
  const bool root = rank_of(comm) == 0;
  std::vector<std::array<hsize_t, 2>> runs;
  if (root) runs.push_back({0, values.size()});
  write_runs(comm, dataset.get(), memory_type, root ? values : std::vector<T>{}, runs, name);
}

H5Handle create_group(hid_t parent, const std::string& name) {
  return H5Handle(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                  "cannot create group " + name);
}

void check_array_name(const std::string& name) {
  if (name.empty() || name == "." || name.find('/') != std::string::npos)
    throw CheckpointError("macro array name '" + name + "' is not a valid dataset name");
}

void write_macro(MPI_Comm comm, hid_t file, const MacroSection& macro) {
  H5Handle group = create_group(file, "macro");
  H5Handle reals = create_group(group.get(), "real");
  H5Handle ints = create_group(group.get(), "int");
  for (const auto& [name, values] : macro.reals) {
    check_array_name(name);
    write_by_root(comm, reals.get(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values);
  }
  for (const auto& [name, values] : macro.ints) {
    check_array_name(name);
    write_by_root(comm, ints.get(), name, H5T_STD_I64LE, H5T_NATIVE_INT64, values);
  }
}

/// Concatenates one column of this rank's states, in ascending gp order.
template <class T>
std::vector<T> gather_column(const LocalStates& states, std::size_t column,
                             std::vector<micro::StateColumn<T>> micro::FlatState::*columns) {
  std::vector<T> values;
  for (const auto& entry : states) {
    const auto& source = ((*entry.second).*columns)[column].values;
    values.insert(values.end(), source.begin(), source.end());
  }
  return values;
}

template <class T>
void write_columns(MPI_Comm comm, hid_t points, const LocalStates& states, const GlobalIndex& index,
                   const micro::FlatState& model,
                   std::vector<micro::StateColumn<T>> micro::FlatState::*columns, hid_t file_type,
                   hid_t memory_type) {
  const auto& list = model.*columns;
  for (std::size_t c = 0; c < list.size(); ++c) {
    const auto table = static_cast<std::size_t>(list[c].table);
    const std::int64_t rows =
        index.count[table].empty() ? 0 : index.offset[table].back() + index.count[table].back();
    const std::string name = std::string(table_name(list[c].table)) + "/" + list[c].name;
    H5Handle dataset = create_dataset(points, name, file_type, rows);
    if (rows == 0) continue;  // no gp has rows in this table
    write_runs(comm, dataset.get(), memory_type, gather_column(states, c, columns),
               runs_of(states, index, table), name);
  }
}

void write_points(MPI_Comm comm, hid_t file, const LocalStates& states, const GlobalIndex& index,
                  const micro::FlatState& model, const std::string& schema) {
  H5Handle points = create_group(file, "points");
  write_string_attribute(points.get(), "columns", schema);
  for (auto table : kTables) {
    H5Handle group = create_group(points.get(), table_name(table));
    const auto t = static_cast<std::size_t>(table);
    write_by_root(comm, group.get(), "row_offset", H5T_STD_I64LE, H5T_NATIVE_INT64,
                  index.offset[t]);
    write_by_root(comm, group.get(), "row_count", H5T_STD_I64LE, H5T_NATIVE_INT64, index.count[t]);
  }
  write_columns(comm, points.get(), states, index, model, &micro::FlatState::reals, H5T_IEEE_F64LE,
                H5T_NATIVE_DOUBLE);
  write_columns(comm, points.get(), states, index, model, &micro::FlatState::ints, H5T_STD_I64LE,
                H5T_NATIVE_INT64);
}

/// Rank 0 checks that the final name is free; every rank gets the verdict.
void refuse_existing(MPI_Comm comm, const std::filesystem::path& path) {
  std::string error;
  if (rank_of(comm) == 0 && std::filesystem::exists(path))
    error = "checkpoint " + path.string() + " already exists; refusing to overwrite it";
  agree(comm, error);
}

/// A model state with the shared column set, for column names and types (states may be empty
/// on this rank).
micro::FlatState model_of(const std::string& schema) {
  micro::FlatState model;
  for (const SchemaEntry& entry : parse_schema(schema, "column list"))
    if (entry.real)
      model.reals.push_back({entry.table, entry.name, {}});
    else
      model.ints.push_back({entry.table, entry.name, {}});
  return model;
}

/// What HDF5 adds per dataset, from above: object header, chunk index, checksum and the
/// aggregators' slack (a smoke checkpoint: 75 datasets, 84 kB of data, 114 kB of file).
constexpr std::uintmax_t kBytesPerDataset = 1024;

/// The size of the file in bytes, from above for small datasets.
std::uintmax_t file_bytes(const CheckpointHeader& header, const MacroSection& macro,
                          const GlobalIndex& index, const micro::FlatState& model) {
  const std::uintmax_t datasets =
      1 + 6 + macro.reals.size() + macro.ints.size() + model.reals.size() + model.ints.size();
  std::uintmax_t bytes =
      kBytesPerDataset * datasets + header.scene.size() + 6 * 8 * index.count[0].size();
  for (const auto& [name, values] : macro.reals) bytes += 8 * values.size();
  for (const auto& [name, values] : macro.ints) bytes += 8 * values.size();
  std::array<std::uintmax_t, 3> rows{};
  for (std::size_t t = 0; t < 3; ++t)
    for (std::int64_t count : index.count[t]) rows[t] += static_cast<std::uintmax_t>(count);
  for (const auto& column : model.reals) bytes += 8 * rows[static_cast<std::size_t>(column.table)];
  for (const auto& column : model.ints) bytes += 8 * rows[static_cast<std::size_t>(column.table)];
  return bytes;
}

/// Rank 0 refuses to start a checkpoint that cannot fit (or a malformed pause setting): it
/// reserves the file's bytes under the temporary name first.
std::string room_for(const std::filesystem::path& tmp, std::uintmax_t needed) {
  try {
    (void)pause_in_checkpoint();
    reserve_bytes(tmp, needed);
  } catch (const CheckpointError& e) {
    return std::string(e.what()) + "; the earlier checkpoints are untouched";
  }
  return {};
}

/// Writes the layout into `tmp`, collectively. On a failure the file is left open, not
/// closed: HDF5 1.10.8 crashes in MPI_Finalize on a file whose close has failed (on a full
/// disk the close's final truncate fails too), while an open one is closed there in vain but
/// safely.
void write_temporary(MPI_Comm comm, const std::filesystem::path& tmp,
                     const CheckpointHeader& header, const MacroSection& macro, std::size_t n_gp,
                     const LocalStates& states, const GlobalIndex& index,
                     const micro::FlatState& model, const std::string& schema) {
  H5Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "H5Pcreate");
  h5_check(H5Pset_fapl_mpio(access.get(), comm, MPI_INFO_NULL), "H5Pset_fapl_mpio");
  // The 1.10 format: its object headers and superblock carry checksums of their own (the
  // attributes and the layout are verified on opening, as the chunks are on reading), and it
  // indexes chunks without B-trees (a smoke checkpoint: 271 kB with 1.8's indexes).
  h5_check(H5Pset_libver_bounds(access.get(), H5F_LIBVER_V110, H5F_LIBVER_V110),
           "H5Pset_libver_bounds");
  const hid_t file = h5_check(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()),
                              "cannot create checkpoint " + tmp.string());
  write_int_attribute(file, "format_version", kCheckpointFormat);
  write_string_attribute(file, "git_hash", header.git_hash);
  write_int_attribute(file, "rank_count", size_of(comm));
  write_int_attribute(file, "gp_count", static_cast<std::int64_t>(n_gp));
  write_by_root(comm, file, "scene", H5T_STD_U8LE, H5T_NATIVE_UCHAR,
                std::vector<unsigned char>(header.scene.begin(), header.scene.end()));
  write_macro(comm, file, macro);
  write_points(comm, file, states, index, model, schema);
  h5_check(H5Fclose(file), "cannot close checkpoint " + tmp.string());
}

}  // namespace

void write_checkpoint(MPI_Comm comm, const std::filesystem::path& path,
                      const CheckpointHeader& header_in, const MacroSection& macro_in,
                      std::size_t n_gp, const LocalStates& states) {
  silence_hdf5();
  const int rank = rank_of(comm);
  const bool root = rank == 0;
  CheckpointHeader header = header_in;
  MacroSection macro = macro_in;
  broadcast_value(comm, header, 0, rank);
  broadcast_value(comm, macro, 0, rank);
  refuse_existing(comm, path);
  const std::string schema = shared_schema(comm, states);
  const GlobalIndex index = global_index(comm, n_gp, states, schema);
  const micro::FlatState model = model_of(schema);
  const std::uintmax_t needed = file_bytes(header, macro, index, model);
  const std::filesystem::path tmp = path.string() + ".tmp";
  agree(comm, root ? room_for(tmp, needed) : std::string());

  std::string error;
  const std::string where = "writing checkpoint " + tmp.string() + " (it needs about " +
                            std::to_string(needed) + " bytes, " +
                            std::to_string(free_bytes_beside(path)) +
                            " are free; the earlier checkpoints are untouched): ";
  Watchdog fuse(kStuckPeersS), whole(write_deadline(needed));
  const FailureFuse context{fuse, where};
  const FuseScope armed_on_failure(context);
  const WatchdogScope guard(
      whole, where + "no progress (HDF5 can hold ranks that took different paths after an error)");
  try {
    write_temporary(comm, tmp, header, macro, n_gp, states, index, model, schema);
  } catch (const CheckpointError& e) {
    error = where + e.what();
  }
  // Every rank learns of a failed write before rank 0 publishes anything; a failed write leaves
  // no half file behind to fill the disk further.
  std::error_code ignored;
  try {
    agree(comm, error);
    fuse.disarm();  // every rank has come out of the HDF5 calls
  } catch (const CheckpointError&) {
    fuse.disarm();
    if (root) std::filesystem::remove(tmp, ignored);
    throw;
  }
  if (root) {
    try {
      publish_durably(tmp, path);
    } catch (const CheckpointError& e) {
      error = e.what();
      std::filesystem::remove(tmp, ignored);
    }
  }
  agree(comm, error);
}

}  // namespace csm::comm
