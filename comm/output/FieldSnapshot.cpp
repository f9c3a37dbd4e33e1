#include "comm/output/FieldSnapshot.hpp"

#include <stdexcept>
#include <string>

namespace csm::output {
namespace {

void require_length(const char* what, Eigen::Index actual, Eigen::Index expected) {
  if (actual != expected)
    throw std::invalid_argument(std::string("field snapshot: ") + what + " has " +
                                std::to_string(actual) + " rows, expected " +
                                std::to_string(expected));
}

}  // namespace

void check_consistent(const MeshView& mesh) {
  if (mesh.nx <= 0 || mesh.ny <= 0)
    throw std::invalid_argument("mesh view: nx and ny must be positive");
  const Eigen::Index elements = Eigen::Index(mesh.nx) * mesh.ny;
  require_length("mesh elements", mesh.element_count(), elements);
  require_length("mesh nodes", mesh.node_count(),
                 (2 * mesh.nx + 1) * (2 * mesh.ny + 1) - Eigen::Index(mesh.nx) * mesh.ny);
  require_length("mesh gauss_points", mesh.gp_count(), 4 * elements);
  if (mesh.elements.size() > 0 &&
      (mesh.elements.minCoeff() < 0 || mesh.elements.maxCoeff() >= mesh.node_count()))
    throw std::invalid_argument("mesh view: element connectivity refers to a node out of range");
}

void check_consistent(const MeshView& mesh, const FieldSnapshot& s) {
  const Eigen::Index n_gp = mesh.gp_count();
  require_length("displacement", s.displacement.rows(), mesh.node_count());
  require_length("gp current coordinates", s.gp.current.rows(), n_gp);
  require_length("F", Eigen::Index(s.gp.F.size()), n_gp);
  require_length("cauchy", Eigen::Index(s.gp.cauchy.size()), n_gp);
  require_length("void_ratio", s.gp.void_ratio.size(), n_gp);
  require_length("coordination", s.gp.coordination.size(), n_gp);
  require_length("cohesive_coordination", s.gp.cohesive_coordination.size(), n_gp);
  require_length("broken_bonds", s.gp.broken_bonds.size(), n_gp);
  require_length("cost_s", s.gp.cost_s.size(), n_gp);
  if (s.step < 0 || s.step > 999999)
    throw std::invalid_argument("field snapshot: step " + std::to_string(s.step) +
                                " is outside 0..999999");
}

}  // namespace csm::output
