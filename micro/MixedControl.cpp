#include "micro/MixedControl.hpp"

#include "micro/ContactTangent.hpp"
#include "micro/GrainLu.hpp"
#include "micro/IncrementSolver.hpp"

#include <cmath>

namespace csm::micro {

std::vector<VeResponse> drive_path(VolumeElement& ve, const std::vector<PathRow>& rows,
                                   const ContactParameters& contact,
                                   const DynamicsSettings& dynamics) {
  std::vector<VeResponse> responses;
  GrainLu factors;  // the implicit increments' pivots, carried from row to row
  for (const PathRow& row : rows) {
    Eigen::Matrix2d F = ve.deformation_gradient();
    StressControl control;
    const Eigen::Matrix4d A = contact_tangent(ve, contact);
    for (int k = 0; k < 4; ++k) {
      const int i = k / 2, j = k % 2;
      if (!row.stress_controlled[k]) {
        F(i, j) = row.value[k];
        continue;
      }
      control.controlled[k] = true;
      control.target(i, j) = row.value[k];
      // Without contacts, fall back on the stiffness of one contact per unit area.
      control.compliance[k] = 1.0 / (A(k, k) > 0.0 ? A(k, k) : contact.kn);
    }
    responses.push_back(solve_increment(ve, F, contact, dynamics, factors, &control));
    if (!responses.back().cauchy.allFinite() || !ve.cell.allFinite()) break;
  }
  return responses;
}

}  // namespace csm::micro
