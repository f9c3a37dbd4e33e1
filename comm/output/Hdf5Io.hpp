#pragma once
/// Small checked wrappers over the HDF5 C API for the fields file: owned ids, datasets, attributes.
///
/// Every call that HDF5 reports as failed throws std::runtime_error naming what was attempted,
/// so the writer never continues on a half-written group. An H5Id owns its id and closes it.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace csm::output::h5 {

/// An owned HDF5 identifier (file, group, dataset, dataspace, attribute or type).
class H5Id {
 public:
  H5Id() = default;
  H5Id(hid_t id, const std::string& what);
  H5Id(const H5Id&) = delete;
  H5Id& operator=(const H5Id&) = delete;
  H5Id(H5Id&& other) noexcept;
  H5Id& operator=(H5Id&& other) noexcept;
  ~H5Id();

  [[nodiscard]] hid_t get() const { return id_; }

 private:
  void close() noexcept;
  hid_t id_ = H5I_INVALID_HID;
};

/// Throws std::runtime_error("HDF5: <what> failed") when status is negative.
void check(herr_t status, const std::string& what);

[[nodiscard]] bool has_link(hid_t location, const std::string& name);

/// Names of the links in a group, in name order.
[[nodiscard]] std::vector<std::string> link_names(hid_t group);

void write_doubles(hid_t location, const std::string& name, const double* data,
                   const std::vector<hsize_t>& dims);
void write_int64s(hid_t location, const std::string& name, const std::int64_t* data,
                  const std::vector<hsize_t>& dims);

void write_attribute(hid_t location, const std::string& name, double value);
void write_attribute(hid_t location, const std::string& name, std::int64_t value);
void write_attribute(hid_t location, const std::string& name, const std::string& value);

[[nodiscard]] std::int64_t read_int_attribute(hid_t location, const std::string& name);
[[nodiscard]] std::string read_string_attribute(hid_t location, const std::string& name);

}  // namespace csm::output::h5
