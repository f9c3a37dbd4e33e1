#include "comm/app/FieldOutput.hpp"

#include "macro/Q8Element.hpp"

namespace csm::app {
namespace {

/// Σ_a N_a(ξ_k) v_a over the element's nodes: the value at gp k of a nodal field `at(node)`.
template <class NodalValue>
Eigen::Vector2d at_gauss_point(const macro::ElementNodes& nodes, int k, NodalValue at) {
  const Eigen::Vector2d xi = macro::Q8Element::gauss_natural(k);
  const macro::ShapeValues N = macro::Q8Element::shape(xi.x(), xi.y());
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  for (int a = 0; a < macro::Q8Element::kNodes; ++a) v += N(a) * at(nodes[std::size_t(a)]);
  return v;
}

output::FieldsFileMode mode_of(std::int64_t resume_after) {
  return resume_after >= 0 ? output::FieldsFileMode::append : output::FieldsFileMode::create;
}

}  // namespace

output::MeshView mesh_view(const macro::StructuredMesh& mesh) {
  output::MeshView view;
  view.nx = mesh.nx();
  view.ny = mesh.ny();
  view.nodes.resize(mesh.node_count(), 2);
  for (int n = 0; n < mesh.node_count(); ++n) view.nodes.row(n) = mesh.node(n).transpose();
  view.elements.resize(mesh.element_count(), 8);
  view.gauss_points.resize(mesh.gauss_point_count(), 2);
  for (int e = 0; e < mesh.element_count(); ++e) {
    const macro::ElementNodes& nodes = mesh.element(e);
    for (int a = 0; a < 8; ++a) view.elements(e, a) = nodes[std::size_t(a)];
    for (int k = 0; k < 4; ++k)
      view.gauss_points.row(4 * e + k) =
          at_gauss_point(nodes, k, [&](int n) { return mesh.node(n); }).transpose();
  }
  return view;
}

output::FieldSnapshot field_snapshot(const macro::StepSnapshot& s) {
  const macro::StructuredMesh& mesh = s.mesh;
  const auto u = [&](int n) {
    return Eigen::Vector2d(s.displacements(2 * n), s.displacements(2 * n + 1));
  };
  output::FieldSnapshot f;
  f.step = s.row.step;
  f.axial_strain = s.row.axial_strain;
  f.q = s.row.q;
  f.p = s.row.p;
  f.displacement.resize(mesh.node_count(), 2);
  for (int n = 0; n < mesh.node_count(); ++n) f.displacement.row(n) = u(n).transpose();
  const auto n_gp = static_cast<Eigen::Index>(s.responses.size());
  output::GaussPointFields& gp = f.gp;
  gp.resize(n_gp);
  for (int e = 0; e < mesh.element_count(); ++e)
    for (int k = 0; k < 4; ++k)
      gp.current.row(4 * e + k) = at_gauss_point(mesh.element(e), k, [&](int n) {
                                    return Eigen::Vector2d(mesh.node(n) + u(n));
                                  }).transpose();
  gp.F = s.deformation_gradients;
  for (Eigen::Index g = 0; g < n_gp; ++g) {
    const macro::PointResponse& r = s.responses[std::size_t(g)];
    gp.cauchy.push_back(r.cauchy);
    gp.void_ratio(g) = r.stats.void_ratio;
    gp.coordination(g) = r.stats.coordination;
    gp.cohesive_coordination(g) = r.stats.cohesive_coordination;
    gp.broken_bonds(g) = r.stats.broken_bonds;
    gp.cost_s(g) = r.stats.wall_s;
  }
  return f;
}

FieldOutput::FieldOutput(const std::filesystem::path& dir, const macro::StructuredMesh& mesh,
                         const output::LoadingView& loading, int every, bool vtk,
                         std::int64_t resume_after)
    : every_(every),
      fields_(dir / "fields.h5", mesh_view(mesh), mode_of(resume_after), resume_after, loading) {
  if (vtk) vtu_.emplace(dir, mesh_view(mesh), mode_of(resume_after), resume_after);
}

void FieldOutput::on_step(const macro::StepSnapshot& s) {
  if (s.row.step % every_ != 0) return;
  const output::FieldSnapshot snapshot = field_snapshot(s);
  fields_.write(snapshot);
  if (vtu_) vtu_->write(snapshot);
}

}  // namespace csm::app
