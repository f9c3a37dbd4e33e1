#pragma once
/// A structured nx x ny mesh of Q8 serendipity elements over a width x height rectangle.
///
/// The mesh owns its node coordinates, the element connectivity and the boundary node sets and
/// edges. Origin at the bottom-left corner, x to the right, y up (the axial direction).
/// Element e = iy*nx + ix; nodes per element in VTK_QUADRATIC_QUAD order: the 4 corners
/// counterclockwise from the bottom-left, then the mid-side nodes 4 (0-1), 5 (1-2), 6 (2-3),
/// 7 (3-0). Boundary edges are quadratic: (start, middle, end) node ids, oriented so that the
/// whole boundary is traversed counterclockwise (material on the left of each edge).
#include <Eigen/Core>

#include <array>
#include <vector>

namespace csm::macro {

using Vector2 = Eigen::Vector2d;
using ElementNodes = std::array<int, 8>;
using QuadraticEdge = std::array<int, 3>;

class StructuredMesh {
 public:
  /// Throws std::invalid_argument on a non-positive size or element count.
  StructuredMesh(double width, double height, int nx, int ny);

  [[nodiscard]] int nx() const { return nx_; }
  [[nodiscard]] int ny() const { return ny_; }
  [[nodiscard]] double width() const { return width_; }
  [[nodiscard]] double height() const { return height_; }
  [[nodiscard]] int node_count() const { return static_cast<int>(nodes_.size()); }
  [[nodiscard]] int element_count() const { return nx_ * ny_; }
  [[nodiscard]] int dof_count() const { return 2 * node_count(); }
  [[nodiscard]] int gauss_point_count() const { return 4 * element_count(); }

  [[nodiscard]] const Vector2& node(int id) const { return nodes_[static_cast<std::size_t>(id)]; }
  /// Moves a node in the reference configuration (to build distorted meshes in tests).
  void set_node(int id, const Vector2& X) { nodes_[static_cast<std::size_t>(id)] = X; }
  [[nodiscard]] const ElementNodes& element(int e) const {
    return elements_[static_cast<std::size_t>(e)];
  }
  /// Reference centroid of element e (mean of its corners), e.g. to place a weakened element.
  [[nodiscard]] Vector2 element_centroid(int e) const;
  /// Element id of the element (ix, iy).
  [[nodiscard]] int element_id(int ix, int iy) const { return iy * nx_ + ix; }

  /// Node sets of the faces, each sorted along the face (left to right, bottom to top).
  [[nodiscard]] const std::vector<int>& bottom_nodes() const { return bottom_nodes_; }
  [[nodiscard]] const std::vector<int>& top_nodes() const { return top_nodes_; }
  [[nodiscard]] const std::vector<int>& left_nodes() const { return left_nodes_; }
  [[nodiscard]] const std::vector<int>& right_nodes() const { return right_nodes_; }

  /// Every node on the boundary, sorted by id.
  [[nodiscard]] std::vector<int> boundary_nodes() const;

  /// Boundary edges of each face, counterclockwise orientation.
  [[nodiscard]] const std::vector<QuadraticEdge>& bottom_edges() const { return bottom_edges_; }
  [[nodiscard]] const std::vector<QuadraticEdge>& right_edges() const { return right_edges_; }
  [[nodiscard]] const std::vector<QuadraticEdge>& top_edges() const { return top_edges_; }
  [[nodiscard]] const std::vector<QuadraticEdge>& left_edges() const { return left_edges_; }
  /// The whole boundary as one counterclockwise loop: bottom, right, top, left.
  [[nodiscard]] std::vector<QuadraticEdge> boundary_loop() const;

 private:
  /// Node id at lattice point (i, j), 0 <= i <= 2nx, 0 <= j <= 2ny, not both odd.
  [[nodiscard]] int lattice_node(int i, int j) const;
  void build_nodes();
  void build_elements();
  void build_boundary();

  double width_;
  double height_;
  int nx_;
  int ny_;
  std::vector<int> lattice_;  ///< lattice point -> node id, -1 at element centres
  std::vector<Vector2> nodes_;
  std::vector<ElementNodes> elements_;
  std::vector<int> bottom_nodes_, top_nodes_, left_nodes_, right_nodes_;
  std::vector<QuadraticEdge> bottom_edges_, right_edges_, top_edges_, left_edges_;
};

}  // namespace csm::macro
