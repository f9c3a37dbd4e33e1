#pragma once
/// The checkpoint file: every committed point state and the macro state in one HDF5 file.
///
/// Layout (format version kCheckpointFormat; version 2 is the same without checksums):
///   attributes of /       format_version, git_hash, rank_count (of the writer), gp_count
///   /scene                the resolved scene text (uint8)
///   /points/<table>/<col> one dataset per FlatState column (float64 or int64), rows of all gps
///                         concatenated in gp order; attribute "columns" of /points lists the
///                         columns in order as "real|int table name" lines
///   /points/<table>/row_offset, row_count   int64[gp_count]: where each gp's rows are
///   /macro/real/<name>, /macro/int/<name>   the caller's named arrays (the MacroState)
/// Every non-empty dataset is chunked (kChunkElements) with HDF5's Fletcher32 filter, and the
/// file uses the 1.8+ object headers, which carry checksums too: a flipped bit anywhere in the
/// data or the metadata is refused on reading, naming the dataset (and the gp being read).
/// The layout depends only on gp order, never on the rank count, so a file written on N ranks
/// is read on any other number. The point type's internals stay in its FlatState.
#include "micro/FlatState.hpp"

#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>
#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace csm::comm {

/// The layout version written: every dataset chunked with a Fletcher32 checksum per chunk.
inline constexpr std::int64_t kCheckpointFormat = 3;
/// The previous version, the same layout without checksums: still read, with a warning.
inline constexpr std::int64_t kUncheckedCheckpointFormat = 2;

class H5Handle;
struct SchemaEntry;

/// A checkpoint that cannot be written, or a file refused as damaged or mismatched.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Named arrays the macro side stores (displacements, load level, curve rows, ...).
struct MacroSection {
  std::map<std::string, std::vector<double>> reals;
  std::map<std::string, std::vector<std::int64_t>> ints;

  template <class Archive>
  void serialize(Archive& ar, unsigned /*version*/) {
    ar& reals& ints;
  }
};

/// What identifies a checkpoint besides its states.
struct CheckpointHeader {
  std::string scene;     ///< the resolved scene text
  std::string git_hash;  ///< of the writing build

  template <class Archive>
  void serialize(Archive& ar, unsigned /*version*/) {
    ar& scene& git_hash;
  }
};

/// The states one rank contributes: (gp, state) in ascending gp order.
using LocalStates = std::vector<std::pair<std::size_t, const micro::FlatState*>>;

/// Writes `path` collectively on every rank of `comm`: each rank gives the states of the gps it
/// owns (every gp of 0..n_gp-1 owned by exactly one rank); header and macro must be the same
/// on all ranks (rank 0's are written). Written to `path`.tmp and renamed after a collective
/// close, so a crash leaves no half-written checkpoint. Refuses to overwrite an existing file.
void write_checkpoint(MPI_Comm comm, const std::filesystem::path& path,
                      const CheckpointHeader& header, const MacroSection& macro, std::size_t n_gp,
                      const LocalStates& states);

/// Opens and validates a checkpoint collectively on every rank of `comm` (any rank count).
/// Every rank then reads the states it needs with `state(gp)` (independent reads).
class CheckpointReader {
 public:
  /// Throws CheckpointError if the file is unreadable, truncated, of another format version,
  /// has missing datasets, unchecksummed datasets (version 3), a failed checksum (in the
  /// datasets read whole here: scene, index, macro) or inconsistent offsets, or holds other than
  /// `expected_gp` gps (no expectation: any count, e.g. a file of prepared VEs read on
  /// MPI_COMM_SELF).
  CheckpointReader(MPI_Comm comm, const std::filesystem::path& path,
                   std::optional<std::size_t> expected_gp);
  ~CheckpointReader();
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;

  [[nodiscard]] const CheckpointHeader& header() const { return header_; }
  [[nodiscard]] const MacroSection& macro() const { return macro_; }
  [[nodiscard]] std::size_t gp_count() const { return n_gp_; }
  [[nodiscard]] int writer_ranks() const { return writer_ranks_; }

  /// The committed state of `gp`, bit-exact as written; throws CheckpointError naming the
  /// dataset and the gp if a checksum of its rows fails.
  [[nodiscard]] micro::FlatState state(std::size_t gp) const;

 private:
  /// One FlatState column on disk; `dataset` is an open hid_t.
  struct Column {
    bool real = true;
    micro::StateTable table = micro::StateTable::ve;
    std::string name;
    std::int64_t dataset = -1;
  };
  /// Where each gp's rows of one table are.
  struct Table {
    std::vector<std::int64_t> offset, count;
    std::int64_t rows = 0;
  };

  void read_header(std::optional<std::size_t> expected_gp);
  void read_columns();
  void read_macro();
  /// Refuses a table whose largest gp would not fit in memory, before any of it is read.
  void require_rows_fit(const std::vector<SchemaEntry>& entries, const std::string& where) const;
  /// Opens a dataset and, in a checksummed file, refuses it if it carries no checksum.
  [[nodiscard]] H5Handle open_verified(std::int64_t parent, const std::string& name,
                                       const std::string& prefix = "") const;

  std::filesystem::path path_;
  std::int64_t file_ = -1;  // hid_t (an int64_t), so that this header needs no HDF5
  std::size_t n_gp_ = 0;
  int writer_ranks_ = 0;
  bool checksummed_ = true;
  CheckpointHeader header_;
  MacroSection macro_;
  std::vector<Column> columns_;
  Table tables_[3];
};

}  // namespace csm::comm
