#include "micro/MixedControl.hpp"

#include "micro/ContactTangent.hpp"
#include "micro/GrainLu.hpp"
#include "micro/IncrementSolver.hpp"
#include "micro/RuptureIndices.hpp"

#include <cmath>
#include <string>

namespace csm::micro {

namespace {
/// One row from the VE's current state: its strain-controlled components set, its stress-
/// controlled ones servoed from there (the compliance of the current contact tangent).
VeResponse solve_row(VolumeElement& ve, const PathRow& row, const ContactParameters& contact,
                     const DynamicsSettings& dynamics, GrainLu& factors) {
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
  return solve_increment(ve, F, contact, dynamics, factors, &control);
}

bool finite_state(const VeResponse& r, const VolumeElement& ve) {
  return r.cauchy.allFinite() && ve.cell.allFinite();
}
}  // namespace

std::vector<VeResponse> drive_path(VolumeElement& ve, const std::vector<PathRow>& rows,
                                   const ContactParameters& contact,
                                   const DynamicsSettings& dynamics, int max_rupture_passes) {
  std::vector<VeResponse> responses;
  GrainLu factors;  // the implicit increments' pivots, carried from row to row
  const bool rupture_passes = dynamics.hold_ruptures && max_rupture_passes > 0;
  for (const PathRow& row : rows) {
    VeResponse r = solve_row(ve, row, contact, dynamics, factors);
    // The run's rupture rule at the row's end (held bonds): the overloaded bonds break where
    // they were overloaded, and the row is solved again from there, its targets unchanged.
    std::int64_t dem_steps = r.dem_steps;
    for (int pass = 0; rupture_passes && r.converged && finite_state(r, ve); ++pass) {
      const std::int64_t broken = break_overloaded_bonds(ve, contact);
      if (broken == 0) break;
      if (pass == max_rupture_passes) {
        r.converged = false;
        r.failure = std::to_string(broken) + " bonds still overloaded after " +
                    std::to_string(pass) + " rupture passes";
        break;
      }
      r = solve_row(ve, row, contact, dynamics, factors);
      dem_steps += r.dem_steps;
    }
    r.dem_steps = dem_steps;
    responses.push_back(r);
    if (!finite_state(r, ve)) break;
  }
  return responses;
}

}  // namespace csm::micro
