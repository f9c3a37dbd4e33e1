#pragma once
/// What a restart checks in a checkpoint beyond its layout: a macro state that fits the scene's
/// mesh and can be continued, and VE states whose contact law is the scene's. Stateless.
#include "comm/Checkpoint.hpp"
#include "comm/app/VePoint.hpp"
#include "config/Scene.hpp"
#include "macro/MacroState.hpp"

#include <cstddef>
#include <string>

namespace csm::app {

/// The nodal dofs of the scene's structured nx × ny Q8 mesh: 2 (3 nx ny + 2 nx + 2 ny + 1).
[[nodiscard]] std::size_t mesh_dofs(const config::SpecimenParams& specimen);

/// Throws comm::CheckpointError (without the file's name: the caller adds it) unless the
/// displacements have one value per dof of the scene's mesh, every number is finite, the next
/// increment is > 0 and the last curve row is at the state's axial strain.
void check_macro_state(const macro::MacroState& state, std::size_t dofs);

/// Throws comm::CheckpointError unless, under the implicit scheme, the top nodes' u_y is the
/// platen's −ε·height at the state's axial strain ε and the bottom nodes' is 0, as BiaxialTest
/// sets them (`state` already passed check_macro_state for this scene's mesh).
void check_platen(const macro::MacroState& state, const config::Scene& scene);

/// The committed VE of `gp` in `reader`, with this scene's DEM and tangent settings. Throws
/// comm::CheckpointError naming the file and the gp when the state is absurd (micro's
/// unflatten checks) or its contact law is not the scene's for that gp.
[[nodiscard]] VePoint restored_point(const comm::CheckpointReader& reader, const std::string& path,
                                     std::size_t gp, const config::Scene& scene);

}  // namespace csm::app
