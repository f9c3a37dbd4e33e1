// Assembly: exact preallocation, tangent vs finite differences of the residual, patch tests.
#include "macro/EquilibriumProblem.hpp"
#include "macro/LinearElasticPoints.hpp"
#include "macro/NeoHookeanPoints.hpp"
#include "macro/SnesNewton.hpp"

#include <gtest/gtest.h>
#include <petscmat.h>

#include <random>
#include <set>

namespace csm::macro {
namespace {

const IsotropicElasticity kElastic = IsotropicElasticity::from_young_poisson(1e9, 0.25);

/// Moves every node not on the boundary by up to `fraction` of the element size.
void distort_interior(StructuredMesh& mesh, double fraction, unsigned seed) {
  const std::vector<int> on_boundary = mesh.boundary_nodes();
  const std::set<int> boundary(on_boundary.begin(), on_boundary.end());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-fraction, fraction);
  const Vector2 size(mesh.width() / mesh.nx(), mesh.height() / mesh.ny());
  for (int n = 0; n < mesh.node_count(); ++n) {
    if (boundary.count(n) == 0)
      mesh.set_node(n, mesh.node(n) + Vector2(d(rng) * size(0), d(rng) * size(1)));
  }
}

Eigen::MatrixXd dense(Mat J, int n) {
  std::vector<PetscInt> idx(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) idx[static_cast<std::size_t>(i)] = i;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> A(n, n);
  EXPECT_EQ(MatGetValues(J, n, idx.data(), n, idx.data(), A.data()), 0);
  return A;
}

struct AssembledTangent {
  Mat J = nullptr;
  ~AssembledTangent() { MatDestroy(&J); }
};

TEST(EquilibriumProblem, PreallocationIsExact) {
  const StructuredMesh mesh(1.0, 2.0, 3, 4);
  EquilibriumProblem problem(mesh);
  problem.add_pressure({mesh.left_edges(), 1e6});
  const auto nnz = problem.nonzeros_per_row();
  // An interior corner node touches 4 elements: 21 nodes; a mid-side node touches 2: 13 nodes.
  const ElementNodes& e = mesh.element(mesh.element_id(1, 1));
  EXPECT_EQ(nnz[2 * static_cast<std::size_t>(e[0])], 2 * 21);
  EXPECT_EQ(nnz[2 * static_cast<std::size_t>(e[4])], 2 * 13);
  AssembledTangent t;
  ASSERT_EQ(
      MatCreateSeqAIJ(PETSC_COMM_SELF, mesh.dof_count(), mesh.dof_count(), 0, nnz.data(), &t.J), 0);
  ASSERT_EQ(MatSetOption(t.J, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE), 0);
  NeoHookeanPoints points(static_cast<std::size_t>(mesh.gauss_point_count()), kElastic);
  std::vector<PointResponse> responses;
  points.evaluate(problem.deformation_gradients(Eigen::VectorXd::Zero(mesh.dof_count())), true,
                  responses);
  ASSERT_EQ(problem.assemble_tangent(responses, t.J), 0);
  MatInfo info;
  ASSERT_EQ(MatGetInfo(t.J, MAT_LOCAL, &info), 0);
  double total = 0;
  for (PetscInt k : nnz) total += static_cast<double>(k);
  EXPECT_EQ(info.nz_unneeded, 0.0);
  EXPECT_EQ(info.nz_used, total);
}

// dR/du assembled (material + follower load stiffness) against central differences of R.
TEST(EquilibriumProblem, TangentMatchesFiniteDifferencesOfResidual) {
  StructuredMesh mesh(1.0, 1.5, 2, 2);
  distort_interior(mesh, 0.15, 5);
  EquilibriumProblem problem(mesh);
  const double sigma3 = 2e7;
  problem.add_pressure({mesh.left_edges(), sigma3});
  problem.add_pressure({mesh.right_edges(), sigma3});
  NeoHookeanPoints points(static_cast<std::size_t>(mesh.gauss_point_count()), kElastic,
                          -sigma3 * Tensor2::Identity());
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> d(-0.02, 0.02);
  Eigen::VectorXd u(mesh.dof_count());
  for (Eigen::Index i = 0; i < u.size(); ++i) u(i) = d(rng);
  auto residual = [&](const Eigen::VectorXd& v) {
    std::vector<PointResponse> r;
    points.evaluate(problem.deformation_gradients(v), false, r);
    return problem.residual(v, r);
  };
  std::vector<PointResponse> responses;
  points.evaluate(problem.deformation_gradients(u), true, responses);
  AssembledTangent t;
  const auto nnz = problem.nonzeros_per_row();
  ASSERT_EQ(
      MatCreateSeqAIJ(PETSC_COMM_SELF, mesh.dof_count(), mesh.dof_count(), 0, nnz.data(), &t.J), 0);
  ASSERT_EQ(problem.assemble_tangent(responses, t.J), 0);
  const Eigen::MatrixXd K = dense(t.J, mesh.dof_count());
  const double h = 1e-7;
  Eigen::MatrixXd fd(mesh.dof_count(), mesh.dof_count());
  for (int j = 0; j < mesh.dof_count(); ++j) {
    Eigen::VectorXd up = u, um = u;
    up(j) += h;
    um(j) -= h;
    fd.col(j) = (residual(up) - residual(um)) / (2 * h);
  }
  EXPECT_LT((K - fd).norm(), 1e-6 * K.norm());
  EXPECT_GT(K.norm(), kElastic.mu);
}

// The prestressed start: sigma = -sigma3 I balances the confining pressure at u = 0, and the
// top nodes carry the platen force -sigma3 * width.
TEST(EquilibriumProblem, PrestressedSpecimenIsInEquilibriumAtRest) {
  const StructuredMesh mesh(0.011, 0.022, 5, 10);
  EquilibriumProblem problem(mesh);
  const double sigma3 = 7e6;
  problem.add_pressure({mesh.left_edges(), sigma3});
  problem.add_pressure({mesh.right_edges(), sigma3});
  NeoHookeanPoints points(static_cast<std::size_t>(mesh.gauss_point_count()), kElastic,
                          -sigma3 * Tensor2::Identity());
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(mesh.dof_count());
  std::vector<PointResponse> responses;
  points.evaluate(problem.deformation_gradients(u), false, responses);
  Eigen::VectorXd r = problem.residual(u, responses);
  double platen = 0.0, bottom = 0.0;
  for (int n : mesh.top_nodes()) platen += r(2 * n + 1);
  for (int n : mesh.bottom_nodes()) bottom += r(2 * n + 1);
  EXPECT_NEAR(platen, -sigma3 * 0.011, 1e-9 * sigma3 * 0.011);
  EXPECT_NEAR(bottom, sigma3 * 0.011, 1e-9 * sigma3 * 0.011);
  for (int n : mesh.top_nodes()) r(2 * n + 1) = 0.0;
  for (int n : mesh.bottom_nodes()) r(2 * n + 1) = 0.0;
  EXPECT_LT(r.norm(), 1e-9 * sigma3 * 0.011);
}

// A linear displacement on the boundary of a distorted mesh is reproduced exactly inside,
// with the same stress at every Gauss point.
TEST(PatchTest, ConstantStrainReproducedOnDistortedMesh) {
  StructuredMesh mesh(1.0, 1.0, 3, 3);
  distort_interior(mesh, 0.2, 17);
  EquilibriumProblem problem(mesh);
  LinearElasticPoints points(static_cast<std::size_t>(mesh.gauss_point_count()), kElastic);
  Tensor2 H;
  H << 1e-3, 4e-4, -2e-4, -6e-4;
  const Eigen::Vector2d c(1e-4, -3e-4);
  DirichletConditions bc;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(mesh.dof_count());
  for (int n : mesh.boundary_nodes()) {
    const Eigen::Vector2d un = H * mesh.node(n) + c;
    for (int i = 0; i < 2; ++i) {
      bc.dofs.push_back(2 * n + i);
      bc.values.push_back(un(i));
      u(2 * n + i) = un(i);
    }
  }
  SnesNewton newton(problem, points, NewtonSettings{1e-12, 1e-9, 0.0, 5, LineSearch::basic});
  const NewtonReport report = newton.solve(bc, u);
  ASSERT_TRUE(report.converged) << report.reason;
  EXPECT_GE(report.iterations, 1);
  for (int n = 0; n < mesh.node_count(); ++n) {
    EXPECT_NEAR((u.segment<2>(2 * n) - H * mesh.node(n) - c).norm(), 0.0, 1e-14) << n;
  }
  const Tensor2 eps = 0.5 * (H + H.transpose());
  const Tensor2 sigma = kElastic.lambda * eps.trace() * Tensor2::Identity() + 2 * kElastic.mu * eps;
  for (const PointResponse& r : newton.responses())
    EXPECT_NEAR((r.cauchy - sigma).norm(), 0.0, 1e-4);
  for (const Tensor2& F : newton.deformation_gradients())
    EXPECT_NEAR((F - Tensor2::Identity() - H).norm(), 0.0, 1e-13);
  EXPECT_EQ(newton.stale_jacobians(), 0);
}

}  // namespace
}  // namespace csm::macro
