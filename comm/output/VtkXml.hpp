#pragma once
/// Pieces of VTK XML (ASCII) that the VtuWriter composes: named data arrays and whole files.
#include "comm/output/GpDerivedFields.hpp"

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace csm::output::vtk {

/// One named array of n tuples with table.cols() components.
struct NamedTable {
  std::string name;
  Table values;
};

/// VTK cell types used here.
inline constexpr int kVertexCell = 1;
inline constexpr int kQuadraticQuadCell = 23;

/// `<DataArray type="Float64" ...>` with the table's rows as tuples.
void write_array(std::ostream& out, const NamedTable& array);

/// `<DataArray type="Int64" ...>` of integers.
void write_array(std::ostream& out, const std::string& name,
                 const std::vector<std::int64_t>& values);

/// n x 3 points for VTK from n x 2 plane coordinates (z = 0).
[[nodiscard]] Table plane_to_space(const Points& points);

/// Writes text to `path` through a temporary file and a rename: readers never see half a file.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace csm::output::vtk
