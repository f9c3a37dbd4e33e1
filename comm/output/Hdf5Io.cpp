#include "comm/output/Hdf5Io.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace csm::output::h5 {
namespace {

H5Id utf8_string_type() {
  H5Id type(H5Tcopy(H5T_C_S1), "copy of the string type");
  check(H5Tset_size(type.get(), H5T_VARIABLE), "variable string size");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "UTF-8 string");
  return type;
}

/// One chunk holding the whole dataset, with a Fletcher32 checksum that HDF5 (and h5py)
/// verify on every read; an empty dataset stores nothing and stays contiguous.
H5Id checksummed_layout(const std::vector<hsize_t>& dims) {
  H5Id layout(H5Pcreate(H5P_DATASET_CREATE), "dataset creation properties");
  if (std::find(dims.begin(), dims.end(), hsize_t{0}) != dims.end()) return layout;
  check(H5Pset_chunk(layout.get(), int(dims.size()), dims.data()), "chunked layout");
  check(H5Pset_fletcher32(layout.get()), "Fletcher32 checksum");
  return layout;
}

void write_array(hid_t location, const std::string& name, hid_t file_type, hid_t memory_type,
                 const void* data, const std::vector<hsize_t>& dims) {
  if (has_link(location, name))
    throw std::runtime_error("HDF5: dataset '" + name + "' exists already; refusing to overwrite");
  H5Id space(H5Screate_simple(int(dims.size()), dims.data(), nullptr),
             "dataspace of '" + name + "'");
  const H5Id layout = checksummed_layout(dims);
  H5Id set(H5Dcreate2(location, name.c_str(), file_type, space.get(), H5P_DEFAULT, layout.get(),
                      H5P_DEFAULT),
           "creation of dataset '" + name + "'");
  check(H5Dwrite(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
        "write of dataset '" + name + "'");
}

void write_scalar_attribute(hid_t location, const std::string& name, hid_t type,
                            const void* value) {
  H5Id space(H5Screate(H5S_SCALAR), "scalar dataspace");
  H5Id attribute(H5Acreate2(location, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                 "creation of attribute '" + name + "'");
  check(H5Awrite(attribute.get(), type, value), "write of attribute '" + name + "'");
}

}  // namespace

H5Id::H5Id(hid_t id, const std::string& what) : id_(id) {
  if (id < 0) throw std::runtime_error("HDF5: " + what + " failed");
}

H5Id::H5Id(H5Id&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)) {}

H5Id& H5Id::operator=(H5Id&& other) noexcept {
  if (this != &other) {
    close();
    id_ = std::exchange(other.id_, H5I_INVALID_HID);
  }
  return *this;
}

H5Id::~H5Id() { close(); }

void H5Id::close() noexcept {
  // H5Oclose would not close files or types; H5Idec_ref closes any kind of id.
  if (id_ >= 0) H5Idec_ref(id_);
  id_ = H5I_INVALID_HID;
}

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what + " failed");
}

bool has_link(hid_t location, const std::string& name) {
  const htri_t exists = H5Lexists(location, name.c_str(), H5P_DEFAULT);
  check(exists, "look-up of '" + name + "'");
  return exists > 0;
}

std::vector<std::string> link_names(hid_t group) {
  H5G_info_t info;
  check(H5Gget_info(group, &info), "group information");
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t length =
        H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    check(herr_t(length < 0 ? -1 : 0), "link name length");
    std::string name(std::size_t(length) + 1, '\0');
    check(herr_t(H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(),
                                    name.size(), H5P_DEFAULT) < 0
                     ? -1
                     : 0),
          "link name");
    name.resize(std::size_t(length));
    names.push_back(name);
  }
  return names;
}

void write_doubles(hid_t location, const std::string& name, const double* data,
                   const std::vector<hsize_t>& dims) {
  write_array(location, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, dims);
}

void write_int64s(hid_t location, const std::string& name, const std::int64_t* data,
                  const std::vector<hsize_t>& dims) {
  write_array(location, name, H5T_STD_I64LE, H5T_NATIVE_INT64, data, dims);
}

void write_attribute(hid_t location, const std::string& name, double value) {
  write_scalar_attribute(location, name, H5T_NATIVE_DOUBLE, &value);
}

void write_attribute(hid_t location, const std::string& name, std::int64_t value) {
  write_scalar_attribute(location, name, H5T_NATIVE_INT64, &value);
}

void write_attribute(hid_t location, const std::string& name, const std::string& value) {
  const H5Id type = utf8_string_type();
  const char* text = value.c_str();
  write_scalar_attribute(location, name, type.get(), &text);
}

std::int64_t read_int_attribute(hid_t location, const std::string& name) {
  H5Id attribute(H5Aopen(location, name.c_str(), H5P_DEFAULT), "open of attribute '" + name + "'");
  std::int64_t value = 0;
  check(H5Aread(attribute.get(), H5T_NATIVE_INT64, &value), "read of attribute '" + name + "'");
  return value;
}

std::string read_string_attribute(hid_t location, const std::string& name) {
  H5Id attribute(H5Aopen(location, name.c_str(), H5P_DEFAULT), "open of attribute '" + name + "'");
  const H5Id type = utf8_string_type();
  char* text = nullptr;
  check(H5Aread(attribute.get(), type.get(), &text), "read of attribute '" + name + "'");
  std::string value = text ? text : "";
  H5free_memory(text);
  return value;
}

}  // namespace csm::output::h5
