#include "comm/output/VtuWriter.hpp"

#include "comm/output/VtkXml.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace csm::output {
namespace {

using vtk::NamedTable;

Table as_column(const GpScalars& values) { return Table(values); }

/// Every gp field as a table, in the order both .vtu files list them.
std::vector<NamedTable> gp_tables(const FieldSnapshot& s) {
  GpDerivedFields d = derive_gp_fields(s.gp);
  return {{"von_mises_strain", as_column(d.von_mises_strain)},
          {"green_lagrange", std::move(d.green_lagrange)},
          {"F", std::move(d.F)},
          {"cauchy", std::move(d.cauchy)},
          {"void_ratio", as_column(s.gp.void_ratio)},
          {"coordination", as_column(s.gp.coordination)},
          {"cohesive_coordination", as_column(s.gp.cohesive_coordination)},
          {"broken_bonds", as_column(s.gp.broken_bonds.cast<double>())},
          {"ve_cost", as_column(s.gp.cost_s)}};
}

/// The mean of each element's 4 gp rows (gp id = 4*element + k).
Table element_average(const Table& gp_values) {
  const Eigen::Index elements = gp_values.rows() / 4;
  Table average(elements, gp_values.cols());
  for (Eigen::Index e = 0; e < elements; ++e)
    average.row(e) = gp_values.middleRows(4 * e, 4).colwise().mean();
  return average;
}

void write_points(std::ostream& out, const Points& points) {
  out << "<Points>\n";
  vtk::write_array(out, NamedTable{"Points", vtk::plane_to_space(points)});
  out << "</Points>\n";
}

/// `<Cells>` for cells of `nodes_per_cell` consecutive entries of `connectivity`.
void write_cells(std::ostream& out, const std::vector<std::int64_t>& connectivity,
                 std::int64_t nodes_per_cell, std::int64_t cell_type) {
  const std::size_t cells = connectivity.size() / std::size_t(nodes_per_cell);
  std::vector<std::int64_t> offsets(cells), types(cells, cell_type);
  for (std::size_t c = 0; c < cells; ++c) offsets[c] = std::int64_t(c + 1) * nodes_per_cell;
  out << "<Cells>\n";
  vtk::write_array(out, "connectivity", connectivity);
  vtk::write_array(out, "offsets", offsets);
  vtk::write_array(out, "types", types);
  out << "</Cells>\n";
}

std::string vtu_document(Eigen::Index points, std::size_t cells, const std::string& body) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\""
      << points << "\" NumberOfCells=\"" << cells << "\">\n"
      << body << "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return out.str();
}

std::string mesh_vtu(const MeshView& mesh, const FieldSnapshot& s,
                     const std::vector<NamedTable>& gp_fields) {
  std::ostringstream body;
  body << "<PointData Vectors=\"displacement\">\n";
  vtk::write_array(body, NamedTable{"displacement", vtk::plane_to_space(s.displacement)});
  body << "</PointData>\n<CellData>\n";
  for (const NamedTable& field : gp_fields)
    vtk::write_array(body, NamedTable{field.name, element_average(field.values)});
  body << "</CellData>\n";
  write_points(body, mesh.nodes);
  const std::vector<std::int64_t> connectivity(mesh.elements.data(),
                                               mesh.elements.data() + mesh.elements.size());
  write_cells(body, connectivity, 8, vtk::kQuadraticQuadCell);
  return vtu_document(mesh.node_count(), std::size_t(mesh.element_count()), body.str());
}

std::string gauss_points_vtu(const MeshView& mesh, const FieldSnapshot& s,
                             const std::vector<NamedTable>& gp_fields) {
  std::ostringstream body;
  body << "<PointData>\n";
  vtk::write_array(body,
                   NamedTable{"reference_coordinates", vtk::plane_to_space(mesh.gauss_points)});
  for (const NamedTable& field : gp_fields) vtk::write_array(body, field);
  body << "</PointData>\n";
  write_points(body, s.gp.current);
  std::vector<std::int64_t> connectivity(std::size_t(mesh.gp_count()));
  for (std::size_t i = 0; i < connectivity.size(); ++i) connectivity[i] = std::int64_t(i);
  write_cells(body, connectivity, 1, vtk::kVertexCell);
  return vtu_document(mesh.gp_count(), connectivity.size(), body.str());
}

std::vector<std::string> listed_entries(const std::filesystem::path& pvd) {
  std::vector<std::string> entries;
  std::ifstream file(pvd);
  for (std::string line; std::getline(file, line);)
    if (line.find("<DataSet") != std::string::npos) entries.push_back(line);
  return entries;
}

/// The timestep and file of a <DataSet .../> line that this writer wrote.
std::pair<std::int64_t, std::string> parse_entry(const std::string& entry) {
  auto attribute = [&entry](const std::string& name) {
    const std::size_t start = entry.find(name + "=\"");
    if (start == std::string::npos)
      throw std::runtime_error("ParaView series entry without " + name + ": " + entry);
    const std::size_t from = start + name.size() + 2;
    return entry.substr(from, entry.find('"', from) - from);
  };
  return {std::stoll(attribute("timestep")), attribute("file")};
}

std::string superseded_folder(const std::filesystem::path& directory, std::int64_t step) {
  char name[48];
  std::snprintf(name, sizeof name, "vtu/superseded_after_%06lld", static_cast<long long>(step));
  std::string folder = name;
  for (int k = 1; std::filesystem::exists(directory / folder); ++k)
    folder = std::string(name) + "_" + std::to_string(k);
  return folder;
}

std::string step_file(const std::string& series, std::int64_t step) {
  char name[64];
  std::snprintf(name, sizeof name, "vtu/%s_%06lld.vtu", series.c_str(),
                static_cast<long long>(step));
  return name;
}

/// The step of `vtu/<series>_NNNNNN.vtu` from its file name; -1 for any other name.
std::int64_t step_of_file(const std::string& name, const std::string& series) {
  const std::string prefix = series + "_", suffix = ".vtu";
  if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return -1;
  const std::string digits =
      name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stoll(digits);
}

}  // namespace

VtuWriter::VtuWriter(std::filesystem::path directory, MeshView mesh, FieldsFileMode mode,
                     std::int64_t resume_after)
    : directory_(std::move(directory)), mesh_(std::move(mesh)) {
  check_consistent(mesh_);
  for (Series* series : {&mesh_series_, &gp_series_}) {
    const std::filesystem::path pvd = pvd_path(*series);
    if (!std::filesystem::exists(pvd)) continue;
    if (mode == FieldsFileMode::create)
      throw std::runtime_error("ParaView series " + pvd.string() +
                               " exists already; refusing to overwrite it (restart to append)");
    series->entries = listed_entries(pvd);
  }
  std::filesystem::create_directories(directory_ / "vtu");
  if (resume_after >= 0) supersede_entries_after(resume_after);
}

void VtuWriter::supersede_entries_after(std::int64_t step) {
  // Every step file after `step` moves aside, listed in its series or not: a kill between a
  // step's .vtu and its .pvd entry leaves the file unlisted, and the restart writes it again
  // (the fault campaign found it).
  std::vector<std::filesystem::path> later;
  for (const auto& entry : std::filesystem::directory_iterator(directory_ / "vtu")) {
    const std::string name = entry.path().filename().string();
    for (const Series* series : {&mesh_series_, &gp_series_})
      if (step_of_file(name, series->name) > step) later.push_back(entry.path());
  }
  if (!later.empty()) {
    const std::string folder = superseded_folder(directory_, step);
    std::filesystem::create_directories(directory_ / folder);
    for (const auto& file : later)
      std::filesystem::rename(file, directory_ / folder / file.filename());
  }
  for (Series* series : {&mesh_series_, &gp_series_}) {
    std::vector<std::string> kept;
    for (const std::string& entry : series->entries)
      if (parse_entry(entry).first <= step) kept.push_back(entry);
    if (kept.size() == series->entries.size()) continue;
    series->entries = std::move(kept);
    write_pvd(*series);
  }
}

std::filesystem::path VtuWriter::pvd_path(const Series& series) const {
  return directory_ / (series.name + ".pvd");
}

void VtuWriter::write(const FieldSnapshot& snapshot) {
  check_consistent(mesh_, snapshot);
  const std::string mesh_file = step_file(mesh_series_.name, snapshot.step);
  const std::string gp_file = step_file(gp_series_.name, snapshot.step);
  for (const std::string& file : {mesh_file, gp_file})
    if (std::filesystem::exists(directory_ / file))
      throw std::runtime_error("ParaView file " + (directory_ / file).string() +
                               " exists already; refusing to overwrite it");
  const std::vector<NamedTable> gp_fields = gp_tables(snapshot);
  vtk::write_file_atomically(directory_ / mesh_file, mesh_vtu(mesh_, snapshot, gp_fields));
  vtk::write_file_atomically(directory_ / gp_file, gauss_points_vtu(mesh_, snapshot, gp_fields));
  add_entry(mesh_series_, snapshot.step, mesh_file);
  add_entry(gp_series_, snapshot.step, gp_file);
}

void VtuWriter::add_entry(Series& series, std::int64_t step, const std::string& file) {
  series.entries.push_back("<DataSet timestep=\"" + std::to_string(step) +
                           "\" group=\"\" part=\"0\" file=\"" + file + "\"/>");
  write_pvd(series);
}

void VtuWriter::write_pvd(const Series& series) const {
  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n<Collection>\n";
  for (const std::string& entry : series.entries) pvd << entry << '\n';
  pvd << "</Collection>\n</VTKFile>\n";
  vtk::write_file_atomically(pvd_path(series), pvd.str());
}

}  // namespace csm::output
