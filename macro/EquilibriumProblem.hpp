#pragma once
/// The discrete equilibrium of a Q8 mesh: internal forces, follower pressures, tangent assembly.
///
/// Owns the reference geometry of every element (dN/dX, w det J0 per gp) and the pressure
/// loads; borrows the mesh, which must outlive it. Residual R(u) = f_int(P(F(u))) - f_ext(u);
/// the tangent dR/du = K_material(A) + K_load goes into a SeqAIJ matrix whose nonzero pattern
/// is exactly the node-to-node connectivity of the mesh (pressure edges lie inside elements).
/// Global dof of node n, component i: 2n + i.
#include "macro/MaterialPoints.hpp"
#include "macro/Q8Element.hpp"
#include "macro/StructuredMesh.hpp"

#include <Eigen/Core>
#include <petscmat.h>

#include <vector>

namespace csm::macro {

/// A pressure on a set of boundary edges (oriented with the material on their left).
struct PressureLoad {
  std::vector<QuadraticEdge> edges;
  double pressure = 0.0;  ///< Pa, > 0 pushes on the material
};

class EquilibriumProblem {
 public:
  /// Throws std::invalid_argument if an element of the mesh is inverted.
  explicit EquilibriumProblem(const StructuredMesh& mesh);

  void add_pressure(PressureLoad load) { loads_.push_back(std::move(load)); }

  [[nodiscard]] const StructuredMesh& mesh() const { return mesh_; }
  [[nodiscard]] const ElementGeometry& geometry(int e) const {
    return geometry_[static_cast<std::size_t>(e)];
  }

  /// F = I + grad_0 u at every gp, gp id = 4 e + k.
  [[nodiscard]] std::vector<Tensor2> deformation_gradients(const Eigen::VectorXd& u) const;
  [[nodiscard]] Eigen::VectorXd internal_force(const std::vector<PointResponse>& points) const;
  /// Nodal forces of the pressure loads on the deformed boundary x = X + u.
  [[nodiscard]] Eigen::VectorXd external_force(const Eigen::VectorXd& u) const;
  [[nodiscard]] Eigen::VectorXd residual(const Eigen::VectorXd& u,
                                         const std::vector<PointResponse>& points) const {
    return internal_force(points) - external_force(u);
  }

  /// Nonzeros per dof row: 2 x the number of nodes sharing an element with the row's node.
  [[nodiscard]] std::vector<PetscInt> nonzeros_per_row() const;
  /// Zeroes J, adds K_material + K_load from the gps' tangents, assembles J.
  PetscErrorCode assemble_tangent(const std::vector<PointResponse>& points, Mat J) const;

 private:
  [[nodiscard]] NodalCoordinates element_values(const Eigen::VectorXd& u, int e) const;

  const StructuredMesh& mesh_;
  std::vector<ElementGeometry> geometry_;
  std::vector<PressureLoad> loads_;
};

}  // namespace csm::macro
