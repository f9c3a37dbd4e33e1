#pragma once
/// The Q8 serendipity element of plane strain, total-Lagrangian, with 2x2 Gauss integration.
///
/// Stateless: shape functions and their derivatives in natural coordinates (xi, eta), the
/// reference geometry of one element at its Gauss points, and the element internal force and
/// stiffness from the Piola stresses and tangents the material points return. Node order as in
/// StructuredMesh (VTK_QUADRATIC_QUAD); Gauss points (-,-), (+,-), (+,+), (-,+) at +-1/sqrt(3).
/// Element dofs are ordered (u_x, u_y) node by node: local dof 2a + i.
#include "macro/MaterialPoints.hpp"

#include <Eigen/Core>

#include <array>

namespace csm::macro {

using ShapeValues = Eigen::Matrix<double, 8, 1>;
using ShapeGradients = Eigen::Matrix<double, 8, 2>;    ///< row a: dN_a/d(xi, eta) or d/dX
using NodalCoordinates = Eigen::Matrix<double, 8, 2>;  ///< row a: node a's (x, y) or (u_x, u_y)
using ElementVector = Eigen::Matrix<double, 16, 1>;
using ElementMatrix = Eigen::Matrix<double, 16, 16>;
/// Maps element dofs to the row-major components (11, 12, 21, 22) of grad_0 u.
using GradientOperator = Eigen::Matrix<double, 4, 16>;

/// Reference-configuration data of one Gauss point: dN/dX and the weight w * det J0.
struct GaussPointGeometry {
  ShapeGradients dN_dX;
  double weight = 0.0;
};
using ElementGeometry = std::array<GaussPointGeometry, 4>;

/// Row-major components (11, 12, 21, 22) of a 2x2 tensor, the index convention of Tangent4.
Eigen::Vector4d flatten(const Tensor2& T);

struct Q8Element {
  static constexpr int kNodes = 8;

  /// Natural coordinates of node a (corners at +-1, mid-sides at 0).
  static Eigen::Vector2d node_natural(int a);
  /// Natural coordinates of Gauss point k.
  static Eigen::Vector2d gauss_natural(int k);

  static ShapeValues shape(double xi, double eta);
  static ShapeGradients shape_gradients(double xi, double eta);

  /// dN/dX and w det J0 at the 4 Gauss points; throws std::invalid_argument if det J0 <= 0.
  static ElementGeometry geometry(const NodalCoordinates& X);

  /// B with (grad_0 u)_ij = sum_a u_ai dN_a/dX_j flattened row-major.
  static GradientOperator gradient_operator(const ShapeGradients& dN_dX);

  /// F = I + grad_0 u at one Gauss point from the nodal displacements.
  static Tensor2 deformation_gradient(const GaussPointGeometry& gp, const NodalCoordinates& u);

  /// f = sum_k B_k^T P_k w_k det J0_k.
  static ElementVector internal_force(const ElementGeometry& geometry,
                                      const std::array<Tensor2, 4>& piola);

  /// K = sum_k B_k^T A_k B_k w_k det J0_k, the material (incl. geometric) stiffness.
  static ElementMatrix stiffness(const ElementGeometry& geometry,
                                 const std::array<Tangent4, 4>& tangent);
};

}  // namespace csm::macro
