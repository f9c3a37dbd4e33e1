#pragma once
/// The one-VE driver of `csm ve` (and of the Python module's `VolumeElement.drive`): where the
/// VE comes from, the path file, and the loop that drives it row by row (stateless functions;
/// the caller owns the VE, advanced and committed row after row, as csm ve does).
///
/// The VE comes from the scene (its packing 0 at loading.confining_pressure, as csm run's Gauss
/// points start), from a file of VE states (`csm prepare` output or a checkpoint: state gp, with
/// the contact law stored beside it) or from a packing file used as given. Every input that
/// cannot be used throws VeInputError naming the file or the key.
#include "config/Scene.hpp"
#include "micro/MixedControl.hpp"
#include "micro/VolumePoint.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace csm::app {

/// An input of the one-VE driver that cannot be used (csm ve exits 2); the message names it.
class VeInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The VE to drive and the contact law it is driven with.
struct DrivenVolume {
  micro::VolumeElement ve;
  micro::ContactParameters contact;
};

/// The scene's packing 0 (grains.seed) at σ3, with the scene's contact law.
DrivenVolume volume_from_scene(const config::Scene& scene);
/// State `gp` of a file of VE states (csm prepare, or a checkpoint), with its settings; `what`
/// names the input in messages (e.g. "--ve").
micro::VolumePoint point_from_file(const std::string& path, std::size_t gp,
                                   const std::string& what);
/// A packing file used as given: the scene's dimensionless contact law made dimensional with
/// σ0 = preparation.pressure and ⟨a⟩ = the packing's own mean radius (DESIGN.md).
DrivenVolume volume_from_packing(const std::string& path, bool bond_touching,
                                 const config::Scene& scene);

/// PATH.csv read from a file (micro/PathFiles.hpp), or from text labelled `source`.
std::vector<micro::PathRow> read_path_file(const std::string& path);
std::vector<micro::PathRow> read_path_text(const std::string& text, const std::string& source);

/// One driven row: its response, and A = ∂P/∂F at its end when asked (and the row converged).
struct DrivenRow {
  micro::VeResponse response;
  Eigen::Matrix4d tangent = Eigen::Matrix4d::Zero();
  bool has_tangent = false;
};

/// How a drive ended: the rows driven, and whether (and why) the last one failed.
struct DriveOutcome {
  std::size_t rows = 0;
  bool failed = false;
  std::string failure;
};

/// Drives `driven` through `rows` one by one, calling `row_done(k, row)` (k 1-based) after each,
/// and stops after the first row that did not reach equilibrium (or whose tangent failed).
DriveOutcome drive_rows(DrivenVolume& driven, const std::vector<micro::PathRow>& rows,
                        const micro::DynamicsSettings& dynamics,
                        const micro::TangentSettings& tangent, bool want_tangent,
                        const std::function<void(std::size_t, const DrivenRow&)>& row_done);

}  // namespace csm::app
