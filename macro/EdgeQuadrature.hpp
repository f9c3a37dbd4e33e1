#pragma once
/// The 3-node quadratic boundary edge: shape functions on s in [-1, 1] and 3-point Gauss rule.
///
/// Nodes (start, middle, end) at s = -1, 0, +1, as in StructuredMesh's QuadraticEdge. Three
/// points integrate polynomials up to degree 5 exactly, enough for every edge integral of the
/// follower pressure and the enclosed area on a quadratic edge.
#include <Eigen/Core>

#include <array>
#include <cmath>

namespace csm::macro {

/// Node positions of one edge, row n = node n's (x, y).
using EdgeCoordinates = Eigen::Matrix<double, 3, 2>;

struct EdgeQuadrature {
  static Eigen::Vector3d shape(double s) {
    return {0.5 * s * (s - 1.0), 1.0 - s * s, 0.5 * s * (s + 1.0)};
  }
  static Eigen::Vector3d shape_derivative(double s) { return {s - 0.5, -2.0 * s, s + 0.5}; }

  static std::array<double, 3> points() {
    const double g = std::sqrt(0.6);
    return {-g, 0.0, g};
  }
  static constexpr std::array<double, 3> weights() { return {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0}; }
};

}  // namespace csm::macro
