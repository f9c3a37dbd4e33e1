#include "comm/app/RestartChecks.hpp"

#include "comm/app/SceneModels.hpp"
#include "comm/app/SceneVolumes.hpp"
#include "macro/StructuredMesh.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace csm::app {
namespace {

void require_finite(const std::vector<double>& values, const std::string& name) {
  for (std::size_t k = 0; k < values.size(); ++k)
    if (!std::isfinite(values[k]))
      throw comm::CheckpointError("the macro array '" + name + "' holds " +
                                  std::to_string(values[k]) + " at " + std::to_string(k));
}

/// The contact law's values, by name, for the comparison with the scene's.
std::vector<std::pair<const char*, double>> law(const micro::ContactParameters& c) {
  return {{"kn", c.kn},   {"kt", c.kt}, {"kr", c.kr}, {"mu", c.mu}, {"fnc", c.fnc},
          {"ftc", c.ftc}, {"Mc", c.Mc}, {"lr", c.lr}, {"nf", c.nf}};
}

}  // namespace

std::size_t mesh_dofs(const config::SpecimenParams& specimen) {
  const auto nx = static_cast<std::size_t>(specimen.nx), ny = static_cast<std::size_t>(specimen.ny);
  return 2 * (3 * nx * ny + 2 * nx + 2 * ny + 1);
}

void check_macro_state(const macro::MacroState& state, std::size_t dofs) {
  if (state.displacements.size() != dofs)
    throw comm::CheckpointError("the macro array 'displacements' has " +
                                std::to_string(state.displacements.size()) +
                                " values; the scene's mesh has " + std::to_string(dofs) + " dofs");
  if (!state.previous_displacements.empty() && state.previous_displacements.size() != dofs)
    throw comm::CheckpointError("the macro array 'previous_displacements' has " +
                                std::to_string(state.previous_displacements.size()) +
                                " values; the scene's mesh has " + std::to_string(dofs) + " dofs");
  require_finite(state.displacements, "displacements");
  require_finite(state.previous_displacements, "previous_displacements");
  require_finite({state.axial_strain, state.increment, state.control_increment}, "load");
  for (const auto& [name, values] :
       {std::pair{"dynamics_velocities", &state.dynamics.velocities},
        std::pair{"dynamics_accelerations", &state.dynamics.accelerations}})
    require_finite(*values, name);
  if (!(state.increment > 0.0))
    throw comm::CheckpointError("the next increment (macro array 'load') is " +
                                std::to_string(state.increment) + "; it must be > 0");
  if (state.step < 0) throw comm::CheckpointError("the step count is negative");
  if (state.step > 0 && state.curve.empty())
    throw comm::CheckpointError("the curve is empty after " + std::to_string(state.step) +
                                " steps");
  if (!state.curve.empty() && state.curve.back().axial_strain != state.axial_strain)
    throw comm::CheckpointError("the last curve row is at axial strain " +
                                std::to_string(state.curve.back().axial_strain) +
                                ", the state at " + std::to_string(state.axial_strain));
}

void check_platen(const macro::MacroState& state, const config::Scene& scene) {
  if (scene.solver.scheme != config::MacroScheme::implicit) return;
  const auto& s = scene.specimen;
  const macro::StructuredMesh mesh(s.width, s.height, s.nx, s.ny);
  // BiaxialTest's Dirichlet values: the top at −ε·height, the bottom at 0, exactly as set.
  const double top = -state.axial_strain * s.height, tolerance = 1e-9 * s.height;
  for (const auto& [nodes, expected] :
       {std::pair{&mesh.top_nodes(), top}, std::pair{&mesh.bottom_nodes(), 0.0}})
    for (const int n : *nodes)
      if (!(std::abs(state.displacements[2 * n + 1] - expected) <= tolerance))
        throw comm::CheckpointError(
            "the displacement u_y = " + std::to_string(state.displacements[2 * n + 1]) +
            " m of node " + std::to_string(n) + " is not the platen's " + std::to_string(expected) +
            " m at the axial strain " + std::to_string(state.axial_strain));
}

VePoint restored_point(const comm::CheckpointReader& reader, const std::string& path,
                       std::size_t gp, const config::Scene& scene) {
  const std::string where = "checkpoint " + path + ": the VE of gp " + std::to_string(gp);
  micro::VolumePoint p;
  try {
    p = micro::VolumePoint::unflatten(reader.state(gp));
  } catch (const std::invalid_argument& e) {  // an absurd state is a damaged file: bad input
    throw comm::CheckpointError(where + ": " + e.what());
  }
  // The scene's own law (check_restart_scene compared the material): a VE whose law differs
  // was damaged, and would run another material than the one the scene and /scene name.
  const micro::ContactParameters expected =
      contact_parameters(scene, bond_strength_factor_of_gp(scene, gp));
  const auto stored = law(p.contact()), wanted = law(expected);
  for (std::size_t k = 0; k < stored.size(); ++k)
    if (!(std::abs(stored[k].second - wanted[k].second) <= 1e-12 * std::abs(wanted[k].second)))
      throw comm::CheckpointError(where + ": its contact " + stored[k].first + " = " +
                                  std::to_string(stored[k].second) + " is not the scene's " +
                                  std::to_string(wanted[k].second));
  return VePoint(micro::VolumePoint(p.committed(), p.contact(), dynamics_settings(scene),
                                    tangent_settings(scene)));
}

}  // namespace csm::app
