#include "comm/CheckpointLayout.hpp"

#include <algorithm>
#include <sstream>

namespace csm::comm {

namespace {
void check_column_name(const std::string& name) {
  if (name.empty() || name.find_first_of("/\n") != std::string::npos || name == "row_offset" ||
      name == "row_count")
    throw CheckpointError("column name '" + name +
                          "' cannot be stored (empty, '/', newline or an index name)");
}
}  // namespace

std::string schema_of(const micro::FlatState& state) {
  for (const auto& column : state.reals) check_column_name(column.name);
  for (const auto& column : state.ints) check_column_name(column.name);
  std::string schema;
  for (const auto& column : state.reals) schema += schema_line(true, column.table, column.name);
  for (const auto& column : state.ints) schema += schema_line(false, column.table, column.name);
  return schema;
}

std::vector<SchemaEntry> parse_schema(const std::string& schema, const std::string& where) {
  std::vector<SchemaEntry> entries;
  std::istringstream lines(schema);
  std::string line;
  while (std::getline(lines, line)) {
    // "kind table name": the name is the rest of the line.
    const std::size_t a = line.find(' ');
    const std::size_t b = a == std::string::npos ? a : line.find(' ', a + 1);
    if (b == std::string::npos)
      throw CheckpointError(where + ": malformed column entry '" + line + "'");
    const std::string kind = line.substr(0, a), table = line.substr(a + 1, b - a - 1);
    SchemaEntry entry{kind == "real", micro::StateTable::ve, line.substr(b + 1)};
    bool known = false;
    for (auto candidate : kTables)
      if (table == table_name(candidate)) {
        entry.table = candidate;
        known = true;
      }
    if ((kind != "real" && kind != "int") || !known || entry.name.empty())
      throw CheckpointError(where + ": malformed column entry '" + line + "'");
    entries.push_back(entry);
  }
  return entries;
}

void write_string_attribute(hid_t object, const char* name, const std::string& value) {
  H5Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "H5Tcopy");
  h5_check(H5Tset_size(type.get(), value.size() + 1), "H5Tset_size");
  H5Handle space(H5Screate(H5S_SCALAR), H5Sclose, "H5Screate");
  H5Handle attribute(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                     H5Aclose, std::string("cannot create attribute ") + name);
  h5_check(H5Awrite(attribute.get(), type.get(), value.c_str()),
           std::string("cannot write attribute ") + name);
}

void write_int_attribute(hid_t object, const char* name, std::int64_t value) {
  H5Handle space(H5Screate(H5S_SCALAR), H5Sclose, "H5Screate");
  H5Handle attribute(H5Acreate2(object, name, H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                     H5Aclose, std::string("cannot create attribute ") + name);
  h5_check(H5Awrite(attribute.get(), H5T_NATIVE_INT64, &value),
           std::string("cannot write attribute ") + name);
}

namespace {
H5Handle open_attribute(hid_t object, const char* name, const std::string& where) {
  if (H5Aexists(object, name) <= 0)
    throw CheckpointError(where + ": missing attribute '" + name + "'");
  return H5Handle(H5Aopen(object, name, H5P_DEFAULT), H5Aclose,
                  where + ": cannot open attribute " + name);
}
}  // namespace

std::string read_string_attribute(hid_t object, const char* name, const std::string& where) {
  H5Handle attribute = open_attribute(object, name, where);
  H5Handle file_type(H5Aget_type(attribute.get()), H5Tclose, where + ": attribute type");
  if (H5Tget_class(file_type.get()) != H5T_STRING)
    throw CheckpointError(where + ": attribute '" + std::string(name) + "' is not a string");
  const std::size_t size = H5Tget_size(file_type.get());
  H5Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "H5Tcopy");
  h5_check(H5Tset_size(type.get(), size), "H5Tset_size");
  std::string value(size, '\0');
  h5_check(H5Aread(attribute.get(), type.get(), value.data()),
           where + ": cannot read attribute " + name);
  value.resize(value.find('\0') == std::string::npos ? size : value.find('\0'));
  return value;
}

std::int64_t read_int_attribute(hid_t object, const char* name, const std::string& where) {
  H5Handle attribute = open_attribute(object, name, where);
  std::int64_t value = 0;
  h5_check(H5Aread(attribute.get(), H5T_NATIVE_INT64, &value),
           where + ": cannot read attribute " + name);
  return value;
}

H5Handle open_group(hid_t parent, const std::string& path, const std::string& where) {
  if (H5Lexists(parent, path.c_str(), H5P_DEFAULT) <= 0)
    throw CheckpointError(where + ": missing group '" + path + "'");
  return H5Handle(H5Gopen2(parent, path.c_str(), H5P_DEFAULT), H5Gclose,
                  where + ": cannot open group " + path);
}

H5Handle open_dataset(hid_t parent, const std::string& path, const std::string& where) {
  if (H5Lexists(parent, path.c_str(), H5P_DEFAULT) <= 0)
    throw CheckpointError(where + ": missing dataset '" + path + "'");
  return H5Handle(H5Dopen2(parent, path.c_str(), H5P_DEFAULT), H5Dclose,
                  where + ": cannot open dataset " + path);
}

H5Handle checksummed_layout(std::int64_t length) {
  H5Handle layout(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "H5Pcreate (dataset layout)");
  if (length == 0) return layout;
  const hsize_t chunk = std::min<hsize_t>(static_cast<hsize_t>(length), kChunkElements);
  h5_check(H5Pset_chunk(layout.get(), 1, &chunk), "H5Pset_chunk");
  h5_check(H5Pset_fletcher32(layout.get()), "H5Pset_fletcher32");
  return layout;
}

void require_checksum(hid_t dataset, const std::string& what) {
  if (extent_of(dataset, what) == 0) return;
  H5Handle layout(H5Dget_create_plist(dataset), H5Pclose, what + ": no creation properties");
  unsigned flags = 0;
  std::size_t values = 0;
  unsigned config = 0;
  if (H5Pget_filter_by_id2(layout.get(), H5Z_FILTER_FLETCHER32, &flags, &values, nullptr, 0,
                           nullptr, &config) < 0)
    throw CheckpointError(what + " carries no checksum (a version-" +
                          std::to_string(kCheckpointFormat) +
                          " checkpoint checksums every dataset)");
}

std::int64_t extent_of(hid_t dataset, const std::string& what) {
  H5Handle space(H5Dget_space(dataset), H5Sclose, what + ": no dataspace");
  if (H5Sget_simple_extent_ndims(space.get()) != 1)
    throw CheckpointError(what + " is not one-dimensional");
  hsize_t extent = 0;
  h5_check(H5Sget_simple_extent_dims(space.get(), &extent, nullptr), what + ": no extent");
  return static_cast<std::int64_t>(extent);
}

}  // namespace csm::comm
