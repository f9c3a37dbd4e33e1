#include "macro/SpecimenMeasures.hpp"

namespace csm::macro {

EdgeCoordinates current_edge(const StructuredMesh& mesh, const QuadraticEdge& edge,
                             const Eigen::VectorXd& u) {
  EdgeCoordinates x;
  for (int n = 0; n < 3; ++n) {
    const int id = edge[static_cast<std::size_t>(n)];
    x.row(n) = (mesh.node(id) + u.segment<2>(2 * id)).transpose();
  }
  return x;
}

double enclosed_area(const StructuredMesh& mesh, const std::vector<QuadraticEdge>& loop,
                     const Eigen::VectorXd& u) {
  const auto s = EdgeQuadrature::points();
  const auto w = EdgeQuadrature::weights();
  double area = 0.0;
  for (const QuadraticEdge& edge : loop) {
    const EdgeCoordinates x = current_edge(mesh, edge, u);
    for (std::size_t g = 0; g < 3; ++g) {
      const Eigen::Vector2d p = x.transpose() * EdgeQuadrature::shape(s[g]);
      const Eigen::Vector2d t = x.transpose() * EdgeQuadrature::shape_derivative(s[g]);
      area += 0.5 * w[g] * (p(0) * t(1) - p(1) * t(0));
    }
  }
  return area;
}

double sum_component(const Eigen::VectorXd& nodal, const std::vector<int>& nodes, int component) {
  double sum = 0.0;
  for (int n : nodes) sum += nodal(2 * n + component);
  return sum;
}

}  // namespace csm::macro
