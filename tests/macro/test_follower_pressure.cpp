// The follower pressure on a quadratic edge: resultant and load stiffness.
#include "macro/FollowerPressure.hpp"
#include "macro/SpecimenMeasures.hpp"

#include <gtest/gtest.h>

#include <random>

namespace csm::macro {
namespace {

// On a straight edge from a to b the resultant of p is -p |b - a| n, n the outward normal.
TEST(FollowerPressure, ResultantOnAStraightEdge) {
  EdgeCoordinates x;
  x << 1.0, 0.0, 1.0, 0.5, 1.0, 1.0;  // right face, going up: outward normal +x
  const EdgeVector f = FollowerPressure::edge_force(2.0, x);
  EXPECT_NEAR(f(0) + f(2) + f(4), -2.0, 1e-14);
  EXPECT_NEAR(f(1) + f(3) + f(5), 0.0, 1e-14);
  // Consistent nodal loads of a quadratic edge: 1/6, 2/3, 1/6 of the resultant.
  EXPECT_NEAR(f(0), -2.0 / 6.0, 1e-14);
  EXPECT_NEAR(f(2), -2.0 * 2.0 / 3.0, 1e-14);
}

TEST(FollowerPressure, LoadStiffnessMatchesFiniteDifferences) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-0.1, 0.1);
  EdgeCoordinates x;
  x << 0.0, 0.0, 0.6, 0.45, 1.0, 1.1;
  for (int i = 0; i < 6; ++i) x(i / 2, i % 2) += d(rng);
  const double p = 7e6, h = 1e-7;
  const EdgeMatrix K = FollowerPressure::edge_load_stiffness(p);
  for (int j = 0; j < 6; ++j) {
    EdgeCoordinates xp = x, xm = x;
    xp(j / 2, j % 2) += h;
    xm(j / 2, j % 2) -= h;
    const EdgeVector fd =
        -(FollowerPressure::edge_force(p, xp) - FollowerPressure::edge_force(p, xm)) / (2 * h);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(K(i, j), fd(i), 1e-7 * p) << i << "," << j;
  }
  EXPECT_GT(K.norm(), p);  // not trivially zero
}

// The area of a deformed mesh from its boundary: a homogeneous stretch and a parabolic bulge.
TEST(SpecimenMeasures, EnclosedAreaOfQuadraticBoundary) {
  const StructuredMesh mesh(2.0, 1.0, 2, 1);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(mesh.dof_count());
  EXPECT_NEAR(enclosed_area(mesh, mesh.boundary_loop(), u), 2.0, 1e-14);
  for (int n = 0; n < mesh.node_count(); ++n)
    u.segment<2>(2 * n) = Eigen::Vector2d(0.1, -0.2).cwiseProduct(mesh.node(n));
  EXPECT_NEAR(enclosed_area(mesh, mesh.boundary_loop(), u), 2.2 * 0.8, 1e-14);
  // Right face bulged: its mid node moved out by d; the parabola adds 2/3 d * height.
  u.setZero();
  const double d = 0.05;
  u(2 * mesh.right_nodes()[1]) = d;
  EXPECT_NEAR(enclosed_area(mesh, mesh.boundary_loop(), u), 2.0 + 2.0 / 3.0 * d * 1.0, 1e-14);
}

}  // namespace
}  // namespace csm::macro
