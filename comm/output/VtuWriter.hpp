#pragma once
/// VtuWriter: ParaView files of the fields, one `.vtu` pair per output step and two `.pvd` series.
///
/// Under its directory it writes `vtu/mesh_NNNNNN.vtu` (the Q8 mesh as VTK_QUADRATIC_QUAD on the
/// reference node coordinates, nodal `displacement` as point data, element averages of the gp
/// fields as cell data) and `vtu/gauss_points_NNNNNN.vtu` (one VTK_VERTEX per gp at its current
/// position, every gp field as point data), and keeps `mesh.pvd` and `gauss_points.pvd` listing
/// every step (timestep = step number). ASCII, so the files are readable without VTK. The writer
/// owns the series it has listed; the caller keeps its data. Nothing existing is overwritten
/// except the `.pvd` lists, which are replaced atomically with the old entries kept.
#include "comm/output/FieldSnapshot.hpp"
#include "comm/output/FieldsWriter.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace csm::output {

/// The writer of one run's ParaView files (see above); owns the `.pvd` lists it rewrites.
class VtuWriter {
 public:
  /// `create` refuses a directory that already holds the `.pvd` series; `append` (restart) keeps
  /// the steps listed there up to `resume_after` (the checkpoint's step) and moves the files of
  /// later steps into `vtu/superseded_after_NNNNNN[_k]/`, out of the series (negative: keep all).
  VtuWriter(std::filesystem::path directory, MeshView mesh, FieldsFileMode mode,
            std::int64_t resume_after = -1);

  /// Writes the two `.vtu` files of this step and rewrites both `.pvd` lists.
  void write(const FieldSnapshot& snapshot);

 private:
  /// One `.pvd` list: its name and its entries (the writer owns both series).
  struct Series {
    std::string name;                  ///< "mesh" or "gauss_points"
    std::vector<std::string> entries;  ///< the <DataSet .../> lines listed so far
  };

  void add_entry(Series& series, std::int64_t step, const std::string& file);
  void supersede_entries_after(std::int64_t step);
  void write_pvd(const Series& series) const;
  [[nodiscard]] std::filesystem::path pvd_path(const Series& series) const;

  std::filesystem::path directory_;
  MeshView mesh_;
  Series mesh_series_{"mesh", {}};
  Series gp_series_{"gauss_points", {}};
};

}  // namespace csm::output
