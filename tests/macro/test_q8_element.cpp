// Q8 serendipity shape functions and the structured mesh.
#include "macro/Q8Element.hpp"
#include "macro/StructuredMesh.hpp"

#include <gtest/gtest.h>

#include <random>

namespace csm::macro {
namespace {

TEST(Q8Element, PartitionOfUnityAndZeroGradientSum) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const double xi = d(rng), eta = d(rng);
    EXPECT_NEAR(Q8Element::shape(xi, eta).sum(), 1.0, 1e-14);
    const ShapeGradients G = Q8Element::shape_gradients(xi, eta);
    EXPECT_NEAR(G.col(0).sum(), 0.0, 1e-14);
    EXPECT_NEAR(G.col(1).sum(), 0.0, 1e-14);
  }
}

TEST(Q8Element, KroneckerPropertyAtNodes) {
  for (int a = 0; a < 8; ++a) {
    const Eigen::Vector2d p = Q8Element::node_natural(a);
    const ShapeValues N = Q8Element::shape(p(0), p(1));
    for (int b = 0; b < 8; ++b) EXPECT_NEAR(N(b), a == b ? 1.0 : 0.0, 1e-15) << a << " " << b;
  }
}

TEST(Q8Element, GradientsMatchFiniteDifferences) {
  const double h = 1e-6;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double xi = d(rng), eta = d(rng);
    const ShapeGradients G = Q8Element::shape_gradients(xi, eta);
    const ShapeValues dxi =
        (Q8Element::shape(xi + h, eta) - Q8Element::shape(xi - h, eta)) / (2 * h);
    const ShapeValues deta =
        (Q8Element::shape(xi, eta + h) - Q8Element::shape(xi, eta - h)) / (2 * h);
    for (int a = 0; a < 8; ++a) {
      EXPECT_NEAR(G(a, 0), dxi(a), 1e-9);
      EXPECT_NEAR(G(a, 1), deta(a), 1e-9);
    }
  }
}

// On a rectangle a x b the Gauss weights are det J0 = ab/4 and integrate the area exactly.
TEST(Q8Element, GeometryOfARectangle) {
  const double a = 0.3, b = 0.7;
  NodalCoordinates X;
  for (int n = 0; n < 8; ++n) {
    const Eigen::Vector2d p = Q8Element::node_natural(n);
    X.row(n) << 0.5 * a * (p(0) + 1.0), 0.5 * b * (p(1) + 1.0);
  }
  const ElementGeometry g = Q8Element::geometry(X);
  for (const auto& gp : g) {
    EXPECT_NEAR(gp.weight, a * b / 4.0, 1e-15);
  }
  // A linear displacement u = H X gives F = I + H at every Gauss point.
  Tensor2 H;
  H << 0.01, -0.02, 0.03, 0.005;
  const NodalCoordinates u = X * H.transpose();
  for (const auto& gp : g) {
    EXPECT_NEAR((Q8Element::deformation_gradient(gp, u) - Tensor2::Identity() - H).norm(), 0.0,
                1e-15);
  }
  X.col(0) *= -1.0;  // mirrored: clockwise node order, det J0 < 0
  EXPECT_THROW(Q8Element::geometry(X), std::invalid_argument);
}

TEST(StructuredMesh, CountsNumberingAndFaces) {
  const StructuredMesh mesh(2.0, 3.0, 2, 3);
  EXPECT_EQ(mesh.node_count(), 5 * 7 - 2 * 3);
  EXPECT_EQ(mesh.gauss_point_count(), 24);
  // Element (1, 2): corners counterclockwise from bottom-left, then mid-sides 0-1, 1-2, 2-3, 3-0.
  const ElementNodes& n = mesh.element(mesh.element_id(1, 2));
  const std::array<Vector2, 8> expected = {Vector2(1, 2),   Vector2(2, 2),   Vector2(2, 3),
                                           Vector2(1, 3),   Vector2(1.5, 2), Vector2(2, 2.5),
                                           Vector2(1.5, 3), Vector2(1, 2.5)};
  for (std::size_t a = 0; a < 8; ++a) EXPECT_EQ((mesh.node(n[a]) - expected[a]).norm(), 0.0) << a;
  EXPECT_EQ((mesh.element_centroid(5) - Vector2(1.5, 2.5)).norm(), 0.0);
  EXPECT_EQ(mesh.bottom_nodes().size(), 5u);
  EXPECT_EQ(mesh.left_nodes().size(), 7u);
  for (int id : mesh.top_nodes()) EXPECT_EQ(mesh.node(id)(1), 3.0);
  for (int id : mesh.right_nodes()) EXPECT_EQ(mesh.node(id)(0), 2.0);
  // The boundary loop is closed and counterclockwise: each edge starts where the last ended.
  const auto loop = mesh.boundary_loop();
  ASSERT_EQ(loop.size(), 10u);
  for (std::size_t k = 0; k < loop.size(); ++k)
    EXPECT_EQ(loop[k][2], loop[(k + 1) % loop.size()][0]);
  EXPECT_EQ(mesh.boundary_nodes().size(), 2u * (5 + 7) - 4);
  EXPECT_THROW(StructuredMesh(1.0, 1.0, 0, 2), std::invalid_argument);
  EXPECT_THROW(StructuredMesh(-1.0, 1.0, 1, 2), std::invalid_argument);
}

}  // namespace
}  // namespace csm::macro
