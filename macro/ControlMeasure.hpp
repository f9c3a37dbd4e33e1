#pragma once
/// The measure of the specimen's deformation that a path-following load step prescribes.
///
/// A linear form of the nodal displacements (LinearMeasure) with the length that turns it
/// into a control strain. Built once from the mesh and the PathFollowing settings; owns its
/// dofs and weights. See PathControl for the measures.
#include "macro/BiaxialSettings.hpp"
#include "macro/StructuredMesh.hpp"

namespace csm::macro {

struct ControlMeasure {
  LinearMeasure form;
  double length = 0.0;  ///< m: control strain = measure / length
};

/// The measure of `path.control` (lateral or gauge) on `mesh`, growing with the test: `sign`
/// is +1 in compression, −1 in extension. Throws std::invalid_argument when a gauge line holds
/// no node (node lines lie at multiples of height / (2 ny)), or for PathControl::platen.
ControlMeasure control_measure(const StructuredMesh& mesh, const PathFollowing& path, double sign);

/// The displacement of the platen as a measure: −sign·u_y of the top face's first node, whose
/// length is the height, so that its control strain is the axial strain magnitude.
ControlMeasure platen_measure(const StructuredMesh& mesh, double sign);

}  // namespace csm::macro
