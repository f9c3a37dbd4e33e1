#pragma once
/// The out-of-balance force of a discrete state, measured against the forces on its boundary.
///
/// The acceptance test of a load step: a state is a solution only when the residual on the dofs
/// without a Dirichlet condition, R_free = f_int − f_pressure, is small against the boundary
/// forces. Those are one vector f_boundary: the pressure's nodal forces on the free dofs and
/// f_int on the Dirichlet dofs (there f_int is everything the supports and the pressure apply,
/// the reactions included). Measured against the reactions alone the test would fail whenever
/// the axial reaction passes through zero, as it does in extension; the confining pressure
/// keeps ‖f_boundary‖ away from zero.
#include <Eigen/Core>
#include <petscsys.h>

#include <vector>

namespace csm::macro {

struct OutOfBalance {
  double free_norm = 0.0;      ///< ‖R_free‖₂, N/m
  double boundary_norm = 0.0;  ///< ‖f_boundary‖₂, N/m

  /// ‖R_free‖/‖f_boundary‖; 0 for a state without any force, +inf for an unloaded one with a
  /// residual.
  [[nodiscard]] double ratio() const;
  /// ‖R_free‖ ≤ max(rtol ‖f_boundary‖, atol).
  [[nodiscard]] bool within(double rtol, double atol) const;
};

/// The measure from the internal and external (pressure) nodal forces at one state and the
/// Dirichlet dofs.
OutOfBalance out_of_balance(const Eigen::VectorXd& internal, const Eigen::VectorXd& external,
                            const std::vector<PetscInt>& dirichlet_dofs);

}  // namespace csm::macro
