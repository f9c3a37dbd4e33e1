#include "comm/output/VtkXml.hpp"

#include <fstream>
#include <limits>
#include <stdexcept>

namespace csm::output::vtk {

void write_array(std::ostream& out, const NamedTable& array) {
  out << "<DataArray type=\"Float64\" Name=\"" << array.name << "\" NumberOfComponents=\""
      << array.values.cols() << "\" format=\"ascii\">\n";
  out.precision(std::numeric_limits<double>::max_digits10);
  for (Eigen::Index i = 0; i < array.values.rows(); ++i) {
    for (Eigen::Index k = 0; k < array.values.cols(); ++k) out << array.values(i, k) << ' ';
    out << '\n';
  }
  out << "</DataArray>\n";
}

void write_array(std::ostream& out, const std::string& name,
                 const std::vector<std::int64_t>& values) {
  out << "<DataArray type=\"Int64\" Name=\"" << name << "\" format=\"ascii\">\n";
  for (std::int64_t v : values) out << v << ' ';
  out << "\n</DataArray>\n";
}

Table plane_to_space(const Points& points) {
  Table space = Table::Zero(points.rows(), 3);
  space.leftCols(2) = points;
  return space;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream file(temporary, std::ios::trunc);
    file << text;
    file.close();
    if (!file) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace csm::output::vtk
