#include "macro/ControlMeasure.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace csm::macro {

namespace {
// Adds weight/|nodes| on component `component` of every node: the mean displacement, weighted.
void add_mean(ControlMeasure& m, const std::vector<int>& nodes, int component, double weight) {
  for (const int n : nodes) {
    m.form.dofs.push_back(2 * n + component);
    m.form.weights.push_back(weight / static_cast<double>(nodes.size()));
  }
}

std::vector<int> node_line(const StructuredMesh& mesh, double y) {
  std::vector<int> nodes;
  for (int n = 0; n < mesh.node_count(); ++n) {
    if (std::abs(mesh.node(n)(1) - y) <= 1e-9 * mesh.height()) nodes.push_back(n);
  }
  if (nodes.empty()) {
    throw std::invalid_argument("path.gauge: no node line at y = " + std::to_string(y) +
                                " m (node lines lie at multiples of height / (2 ny) = " +
                                std::to_string(mesh.height() / (2.0 * mesh.ny())) + " m)");
  }
  return nodes;
}
}  // namespace

ControlMeasure control_measure(const StructuredMesh& mesh, const PathFollowing& path, double sign) {
  ControlMeasure m;
  switch (path.control) {
    case PathControl::lateral:
      add_mean(m, mesh.right_nodes(), 0, sign);
      add_mean(m, mesh.left_nodes(), 0, -sign);
      m.length = mesh.width();
      return m;
    case PathControl::gauge:
      add_mean(m, node_line(mesh, path.gauge_top), 1, -sign);
      add_mean(m, node_line(mesh, path.gauge_bottom), 1, sign);
      m.length = path.gauge_top - path.gauge_bottom;
      return m;
    case PathControl::platen:
      break;
  }
  throw std::invalid_argument("control_measure: the platen control prescribes the platen itself");
}

ControlMeasure platen_measure(const StructuredMesh& mesh, double sign) {
  ControlMeasure m;
  m.form.dofs.push_back(2 * mesh.top_nodes().front() + 1);
  m.form.weights.push_back(-sign);
  m.length = mesh.height();
  return m;
}

}  // namespace csm::macro
