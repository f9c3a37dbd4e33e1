#include "comm/app/VeDriver.hpp"

#include "comm/Checkpoint.hpp"
#include "comm/app/SceneModels.hpp"
#include "comm/app/SceneVolumes.hpp"
#include "micro/PathFiles.hpp"
#include "micro/Preparation.hpp"

#include <fstream>
#include <optional>
#include <sstream>

namespace csm::app {
namespace {

std::ifstream open_input(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw VeInputError("cannot read '" + path + "'");
  return in;
}

std::vector<micro::PathRow> parse_path(std::istream& in, const std::string& source) {
  try {
    return micro::read_path(in, source);
  } catch (const std::invalid_argument& e) {
    throw VeInputError(e.what());
  }
}

/// A = ∂P/∂F of `ve` at the F it stands at, by the given tangent settings (a numerical tangent
/// drives copies of it); the tangent's own failure is the row's failure.
micro::VeResponse tangent_at(const DrivenVolume& driven, const micro::DynamicsSettings& dynamics,
                             const micro::TangentSettings& tangent) {
  micro::VolumePoint point(driven.ve, driven.contact, dynamics, tangent);
  return point.evaluate(driven.ve.deformation_gradient(), true);
}

}  // namespace

DrivenVolume volume_from_scene(const config::Scene& scene) {
  SceneVolumes volumes(scene);
  return {volumes.confined(0), contact_parameters(scene)};
}

micro::VolumePoint point_from_file(const std::string& path, std::size_t gp,
                                   const std::string& what) {
  try {
    const comm::CheckpointReader reader(MPI_COMM_SELF, path, std::nullopt);
    if (reader.gp_count() == 0) throw VeInputError("it holds no VE state");
    if (reader.gp_count() <= gp)
      throw VeInputError("it holds " + std::to_string(reader.gp_count()) +
                         " VE states, none numbered " + std::to_string(gp));
    return micro::VolumePoint::unflatten(reader.state(gp));
  } catch (const std::exception& e) {  // unreadable, damaged, or not VE states
    throw VeInputError(what + " '" + path + "': " + e.what());
  }
}

DrivenVolume volume_from_packing(const std::string& path, bool bond_touching,
                                 const config::Scene& scene) {
  std::ifstream in = open_input(path);
  const micro::Packing packing = micro::read_packing(in, path);
  double radius_sum = 0.0;
  for (const Eigen::Vector3d& disk : packing.disks) radius_sum += disk.z();
  config::Scene own_radius = scene;
  own_radius.grains.mean_radius = radius_sum / static_cast<double>(packing.disks.size());
  const micro::ContactParameters contact = contact_parameters(own_radius);
  return {micro::volume_element_from_packing(packing.cell, packing.disks, contact,
                                             scene.grains.density, bond_touching),
          contact};
}

std::vector<micro::PathRow> read_path_file(const std::string& path) {
  std::ifstream in = open_input(path);
  return parse_path(in, path);
}

std::vector<micro::PathRow> read_path_text(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  return parse_path(in, source);
}

DriveOutcome drive_rows(DrivenVolume& driven, const std::vector<micro::PathRow>& rows,
                        const micro::DynamicsSettings& dynamics,
                        const micro::TangentSettings& tangent, bool want_tangent,
                        const std::function<void(std::size_t, const DrivenRow&)>& row_done) {
  DriveOutcome outcome;
  for (const micro::PathRow& path_row : rows) {
    DrivenRow row;
    row.response = micro::drive_path(driven.ve, {path_row}, driven.contact, dynamics).front();
    ++outcome.rows;
    bool failed = !row.response.converged;
    std::string failure = row.response.failure;
    if (!failed && want_tangent) {
      const micro::VeResponse t = tangent_at(driven, dynamics, tangent);
      row.has_tangent = t.has_tangent;
      row.tangent = t.tangent;
      failed = !t.has_tangent && !t.converged;
      failure = t.failure;
    }
    row_done(outcome.rows, row);
    if (!failed) continue;
    outcome.failed = true;
    outcome.failure = failure;
    break;
  }
  return outcome;
}

}  // namespace csm::app
