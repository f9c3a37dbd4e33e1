#include "macro/EquilibriumProblem.hpp"

#include "macro/FollowerPressure.hpp"
#include "macro/SpecimenMeasures.hpp"

#include <set>

namespace csm::macro {

namespace {
using RowMajor16 = Eigen::Matrix<double, 16, 16, Eigen::RowMajor>;
using RowMajor6 = Eigen::Matrix<double, 6, 6, Eigen::RowMajor>;
}  // namespace

EquilibriumProblem::EquilibriumProblem(const StructuredMesh& mesh) : mesh_(mesh) {
  geometry_.reserve(static_cast<std::size_t>(mesh.element_count()));
  for (int e = 0; e < mesh.element_count(); ++e) {
    NodalCoordinates X;
    for (int a = 0; a < 8; ++a) X.row(a) = mesh.node(mesh.element(e)[static_cast<std::size_t>(a)]);
    geometry_.push_back(Q8Element::geometry(X));
  }
}

NodalCoordinates EquilibriumProblem::element_values(const Eigen::VectorXd& u, int e) const {
  NodalCoordinates values;
  for (int a = 0; a < 8; ++a) {
    values.row(a) = u.segment<2>(2 * mesh_.element(e)[static_cast<std::size_t>(a)]).transpose();
  }
  return values;
}

std::vector<Tensor2> EquilibriumProblem::deformation_gradients(const Eigen::VectorXd& u) const {
  std::vector<Tensor2> F;
  F.reserve(static_cast<std::size_t>(mesh_.gauss_point_count()));
  for (int e = 0; e < mesh_.element_count(); ++e) {
    const NodalCoordinates ue = element_values(u, e);
    for (const GaussPointGeometry& gp : geometry(e)) {
      F.push_back(Q8Element::deformation_gradient(gp, ue));
    }
  }
  return F;
}

Eigen::VectorXd EquilibriumProblem::internal_force(const std::vector<PointResponse>& points) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(mesh_.dof_count());
  for (int e = 0; e < mesh_.element_count(); ++e) {
    std::array<Tensor2, 4> piola;
    for (std::size_t k = 0; k < 4; ++k)
      piola[k] = points[4 * static_cast<std::size_t>(e) + k].piola;
    const ElementVector fe = Q8Element::internal_force(geometry(e), piola);
    for (int a = 0; a < 8; ++a) {
      f.segment<2>(2 * mesh_.element(e)[static_cast<std::size_t>(a)]) += fe.segment<2>(2 * a);
    }
  }
  return f;
}

Eigen::VectorXd EquilibriumProblem::external_force(const Eigen::VectorXd& u) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(mesh_.dof_count());
  for (const PressureLoad& load : loads_) {
    for (const QuadraticEdge& edge : load.edges) {
      const EdgeVector fe =
          FollowerPressure::edge_force(load.pressure, current_edge(mesh_, edge, u));
      for (int n = 0; n < 3; ++n)
        f.segment<2>(2 * edge[static_cast<std::size_t>(n)]) += fe.segment<2>(2 * n);
    }
  }
  return f;
}

std::vector<PetscInt> EquilibriumProblem::nonzeros_per_row() const {
  std::vector<std::set<int>> neighbours(static_cast<std::size_t>(mesh_.node_count()));
  for (int e = 0; e < mesh_.element_count(); ++e) {
    for (int a : mesh_.element(e)) {
      neighbours[static_cast<std::size_t>(a)].insert(mesh_.element(e).begin(),
                                                     mesh_.element(e).end());
    }
  }
  std::vector<PetscInt> nnz(static_cast<std::size_t>(mesh_.dof_count()));
  for (std::size_t n = 0; n < neighbours.size(); ++n) {
    nnz[2 * n] = nnz[2 * n + 1] = static_cast<PetscInt>(2 * neighbours[n].size());
  }
  return nnz;
}

// The load stiffness is -d f_ext/du; R = f_int - f_ext, so it adds to the material stiffness.
PetscErrorCode EquilibriumProblem::assemble_tangent(const std::vector<PointResponse>& points,
                                                    Mat J) const {
  PetscFunctionBeginUser;
  PetscCall(MatZeroEntries(J));
  for (int e = 0; e < mesh_.element_count(); ++e) {
    std::array<Tangent4, 4> tangent;
    for (std::size_t k = 0; k < 4; ++k)
      tangent[k] = points[4 * static_cast<std::size_t>(e) + k].tangent;
    const RowMajor16 Ke = Q8Element::stiffness(geometry(e), tangent);
    std::array<PetscInt, 16> dofs;
    for (std::size_t a = 0; a < 8; ++a) {
      dofs[2 * a] = 2 * mesh_.element(e)[a];
      dofs[2 * a + 1] = 2 * mesh_.element(e)[a] + 1;
    }
    PetscCall(MatSetValues(J, 16, dofs.data(), 16, dofs.data(), Ke.data(), ADD_VALUES));
  }
  for (const PressureLoad& load : loads_) {
    const RowMajor6 Ke = FollowerPressure::edge_load_stiffness(load.pressure);
    for (const QuadraticEdge& edge : load.edges) {
      std::array<PetscInt, 6> dofs;
      for (std::size_t n = 0; n < 3; ++n) {
        dofs[2 * n] = 2 * edge[n];
        dofs[2 * n + 1] = 2 * edge[n] + 1;
      }
      PetscCall(MatSetValues(J, 6, dofs.data(), 6, dofs.data(), Ke.data(), ADD_VALUES));
    }
  }
  PetscCall(MatAssemblyBegin(J, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(J, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(0);
}

}  // namespace csm::macro
