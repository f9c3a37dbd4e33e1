#pragma once
/// Global measures of the deformed specimen: enclosed area and platen force.
#include "macro/EdgeQuadrature.hpp"
#include "macro/StructuredMesh.hpp"

#include <Eigen/Core>

#include <vector>

namespace csm::macro {

/// Current node positions x = X + u of one boundary edge.
EdgeCoordinates current_edge(const StructuredMesh& mesh, const QuadraticEdge& edge,
                             const Eigen::VectorXd& u);

/// Area enclosed by a counterclockwise loop of quadratic edges at x = X + u, from
/// A = 1/2 closed-integral (x dy - y dx), exact with the 3-point rule on quadratic edges.
double enclosed_area(const StructuredMesh& mesh, const std::vector<QuadraticEdge>& loop,
                     const Eigen::VectorXd& u);

/// Sum of a nodal vector's component (0 = x, 1 = y) over a node set, e.g. the platen force
/// from the residual (the reactions on Dirichlet dofs).
double sum_component(const Eigen::VectorXd& nodal, const std::vector<int>& nodes, int component);

}  // namespace csm::macro
