#pragma once
/// Names and small HDF5 helpers shared by the checkpoint writer and reader.
#include "comm/H5Handle.hpp"
#include "micro/MemoryBudget.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace csm::comm {

inline constexpr micro::StateTable kTables[] = {micro::StateTable::ve, micro::StateTable::grain,
                                                micro::StateTable::contact};

/// The "columns" attribute line of one column.
inline std::string schema_line(bool real, micro::StateTable table, const std::string& name) {
  return std::string(real ? "real " : "int ") + table_name(table) + ' ' + name + '\n';
}

/// The ordered column list of a state, as the "columns" attribute stores it.
std::string schema_of(const micro::FlatState& state);

/// One line of the column list.
struct SchemaEntry {
  bool real;
  micro::StateTable table;
  std::string name;
};

/// Parses a column list; `where` prefixes the message of a malformed entry.
std::vector<SchemaEntry> parse_schema(const std::string& schema, const std::string& where);

void write_string_attribute(hid_t object, const char* name, const std::string& value);
void write_int_attribute(hid_t object, const char* name, std::int64_t value);
[[nodiscard]] std::string read_string_attribute(hid_t object, const char* name,
                                                const std::string& where);
[[nodiscard]] std::int64_t read_int_attribute(hid_t object, const char* name,
                                              const std::string& where);

/// Opens `path` within `parent` or throws naming what is missing.
[[nodiscard]] H5Handle open_group(hid_t parent, const std::string& path, const std::string& where);
[[nodiscard]] H5Handle open_dataset(hid_t parent, const std::string& path,
                                    const std::string& where);

/// Elements per chunk of a checkpoint dataset: the unit of its Fletcher32 checksum. Small
/// enough that a restart reading one gp's rows decodes little besides them.
inline constexpr hsize_t kChunkElements = 8192;

/// The creation properties of a 1D dataset of `length` elements: chunked with a Fletcher32
/// checksum per chunk (HDF5 verifies it on every read), contiguous when empty (no data, no
/// checksum needed).
[[nodiscard]] H5Handle checksummed_layout(std::int64_t length);

/// Throws CheckpointError naming `what` unless a non-empty dataset carries Fletcher32 checksums.
void require_checksum(hid_t dataset, const std::string& what);

/// Number of elements of a 1D dataset.
[[nodiscard]] std::int64_t extent_of(hid_t dataset, const std::string& what);

/// Throws CheckpointError naming `what` unless `count` values of `bytes_each` fit in memory
/// (micro/MemoryBudget.hpp): a file declares its sizes, and a few bytes can declare 10⁹ rows.
inline void require_memory(std::int64_t count, std::uint64_t bytes_each, const std::string& what) {
  if (const auto why = micro::beyond_memory(static_cast<std::uint64_t>(count), bytes_each,
                                            what + " declares more values than memory holds"))
    throw CheckpointError(*why);
}

/// Reads all of a 1D dataset (independent transfer), its size checked against memory first.
template <class T>
std::vector<T> read_whole(hid_t dataset, hid_t memory_type, const std::string& what) {
  const std::int64_t extent = extent_of(dataset, what);
  require_memory(extent, sizeof(T), what);
  std::vector<T> values(static_cast<std::size_t>(extent));
  if (!values.empty())
    h5_check(H5Dread(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
             "cannot read " + what);
  return values;
}

}  // namespace csm::comm
