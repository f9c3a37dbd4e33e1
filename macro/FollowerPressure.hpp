#pragma once
/// A pressure that follows the deformed boundary: the confining load of the biaxial test.
///
/// The pressure p (> 0 pushes on the material) acts on the current position of quadratic edges
/// oriented with the material on their left, so p n da = p (y', -x') ds. Its nodal force and its
/// load stiffness (the consistent linearisation, -d f_ext/dx, not symmetric) are integrated
/// with the 3-point Gauss rule. Edge dofs are ordered (x, y) node by node: local dof 2n + i.
#include "macro/EdgeQuadrature.hpp"

#include <Eigen/Core>

namespace csm::macro {

using EdgeVector = Eigen::Matrix<double, 6, 1>;
using EdgeMatrix = Eigen::Matrix<double, 6, 6>;

struct FollowerPressure {
  /// External nodal force of pressure p on the edge at current positions x.
  static EdgeVector edge_force(double pressure, const EdgeCoordinates& x);
  /// Load stiffness K = -d(edge_force)/dx. The force is linear in the nodal positions, so K
  /// does not depend on them (it still changes the Newton direction: the faces rotate).
  static EdgeMatrix edge_load_stiffness(double pressure);
};

}  // namespace csm::macro
