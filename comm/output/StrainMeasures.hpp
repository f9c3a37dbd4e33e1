#pragma once
/// Strain measures derived from a gp's deformation gradient for output (plane strain).
#include <Eigen/Core>

namespace csm::output {

/// Green-Lagrange strain E = (F^T F - I)/2 of a plane deformation gradient.
[[nodiscard]] Eigen::Matrix2d green_lagrange(const Eigen::Matrix2d& F);

/// Equivalent (von Mises) strain sqrt(2/3 e':e') of a plane strain E with E33 = 0, where e' is
/// the deviator of the 3D tensor: the out-of-plane component of e' is -tr(E)/3, not zero.
[[nodiscard]] double von_mises_strain(const Eigen::Matrix2d& E);

}  // namespace csm::output
