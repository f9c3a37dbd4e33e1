#include "macro/LumpedMass.hpp"

#include <Eigen/Eigenvalues>

#include <array>
#include <cmath>
#include <stdexcept>

namespace csm::macro {
namespace {

/// The 3-point Gauss rule on [−1, 1].
constexpr std::array<double, 3> kPoints{-0.7745966692414834, 0.0, 0.7745966692414834};
constexpr std::array<double, 3> kWeights{5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};

NodalCoordinates reference_coordinates(const StructuredMesh& mesh, int e) {
  NodalCoordinates X;
  for (int a = 0; a < 8; ++a) X.row(a) = mesh.node(mesh.element(e)[static_cast<std::size_t>(a)]);
  return X;
}

/// ∫ N_a² dA and ∫ dA of one element (3×3 Gauss).
std::pair<Eigen::Matrix<double, 8, 1>, double> consistent_diagonal(const NodalCoordinates& X) {
  Eigen::Matrix<double, 8, 1> diagonal = Eigen::Matrix<double, 8, 1>::Zero();
  double area = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      const ShapeValues N = Q8Element::shape(kPoints[i], kPoints[j]);
      const Eigen::Matrix2d J = X.transpose() * Q8Element::shape_gradients(kPoints[i], kPoints[j]);
      const double w = kWeights[i] * kWeights[j] * J.determinant();
      diagonal += w * N.cwiseProduct(N);
      area += w;
    }
  }
  return {diagonal, area};
}

}  // namespace

Eigen::Matrix<double, 8, 1> hrz_weights(const NodalCoordinates& X) {
  const auto [diagonal, area] = consistent_diagonal(X);
  (void)area;
  return diagonal / diagonal.sum();
}

Eigen::VectorXd lumped_mass(const StructuredMesh& mesh, double density) {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(mesh.dof_count());
  for (int e = 0; e < mesh.element_count(); ++e) {
    const NodalCoordinates X = reference_coordinates(mesh, e);
    const auto [diagonal, area] = consistent_diagonal(X);
    const Eigen::Matrix<double, 8, 1> nodal = density * area * diagonal / diagonal.sum();
    for (int a = 0; a < 8; ++a) {
      const int n = mesh.element(e)[static_cast<std::size_t>(a)];
      m(2 * n) += nodal(a);
      m(2 * n + 1) += nodal(a);
    }
  }
  return m;
}

double stable_time_step(const EquilibriumProblem& problem, double density,
                        const std::vector<PointResponse>& responses) {
  const StructuredMesh& mesh = problem.mesh();
  double omega_max = 0.0;
  for (int e = 0; e < mesh.element_count(); ++e) {
    std::array<Tangent4, 4> tangent;
    for (std::size_t k = 0; k < 4; ++k) {
      const PointResponse& r = responses.at(4 * static_cast<std::size_t>(e) + k);
      if (!r.has_tangent)
        throw std::invalid_argument("stable_time_step: gp " + std::to_string(4 * e + int(k)) +
                                    " has no tangent");
      tangent[k] = r.tangent;
    }
    const ElementMatrix K = Q8Element::stiffness(problem.geometry(e), tangent);
    // The element's own lumped mass: the assembled one, larger at shared nodes, bounds nothing.
    const auto [diagonal, area] = consistent_diagonal(reference_coordinates(mesh, e));
    Eigen::Matrix<double, 16, 1> inv_sqrt_m;
    for (int a = 0; a < 8; ++a)
      inv_sqrt_m(2 * a) = inv_sqrt_m(2 * a + 1) =
          1.0 / std::sqrt(density * area * diagonal(a) / diagonal.sum());
    const ElementMatrix S =
        inv_sqrt_m.asDiagonal() * (0.5 * (K + K.transpose())) * inv_sqrt_m.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<ElementMatrix> eigen(S, Eigen::EigenvaluesOnly);
    omega_max = std::max(omega_max, std::sqrt(std::max(0.0, eigen.eigenvalues().maxCoeff())));
  }
  if (!(omega_max > 0.0))
    throw std::invalid_argument("stable_time_step: the mesh has no stiffness");
  return 2.0 / omega_max;
}

}  // namespace csm::macro
