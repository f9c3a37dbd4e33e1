#include "macro/StructuredMesh.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace csm::macro {

StructuredMesh::StructuredMesh(double width, double height, int nx, int ny)
    : width_(width), height_(height), nx_(nx), ny_(ny) {
  if (!(width > 0.0) || !(height > 0.0)) {
    throw std::invalid_argument("StructuredMesh: width and height must be > 0 (got " +
                                std::to_string(width) + " x " + std::to_string(height) + ")");
  }
  if (nx < 1 || ny < 1) {
    throw std::invalid_argument("StructuredMesh: nx and ny must be >= 1 (got " +
                                std::to_string(nx) + " x " + std::to_string(ny) + ")");
  }
  build_nodes();
  build_elements();
  build_boundary();
}

int StructuredMesh::lattice_node(int i, int j) const {
  return lattice_[static_cast<std::size_t>(j * (2 * nx_ + 1) + i)];
}

// Nodes live on the (2nx+1) x (2ny+1) lattice of corner and mid-side positions; the lattice
// points with both indices odd are element centres, which serendipity elements do not have.
void StructuredMesh::build_nodes() {
  lattice_.assign(static_cast<std::size_t>((2 * nx_ + 1) * (2 * ny_ + 1)), -1);
  for (int j = 0; j <= 2 * ny_; ++j) {
    for (int i = 0; i <= 2 * nx_; ++i) {
      if (i % 2 == 1 && j % 2 == 1) continue;
      lattice_[static_cast<std::size_t>(j * (2 * nx_ + 1) + i)] = static_cast<int>(nodes_.size());
      nodes_.emplace_back(0.5 * width_ * i / nx_, 0.5 * height_ * j / ny_);
    }
  }
}

void StructuredMesh::build_elements() {
  elements_.reserve(static_cast<std::size_t>(nx_ * ny_));
  for (int iy = 0; iy < ny_; ++iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      const int i = 2 * ix;
      const int j = 2 * iy;
      elements_.push_back({lattice_node(i, j), lattice_node(i + 2, j), lattice_node(i + 2, j + 2),
                           lattice_node(i, j + 2), lattice_node(i + 1, j),
                           lattice_node(i + 2, j + 1), lattice_node(i + 1, j + 2),
                           lattice_node(i, j + 1)});
    }
  }
}

void StructuredMesh::build_boundary() {
  const int imax = 2 * nx_;
  const int jmax = 2 * ny_;
  for (int i = 0; i <= imax; ++i) {
    bottom_nodes_.push_back(lattice_node(i, 0));
    top_nodes_.push_back(lattice_node(i, jmax));
  }
  for (int j = 0; j <= jmax; ++j) {
    left_nodes_.push_back(lattice_node(0, j));
    right_nodes_.push_back(lattice_node(imax, j));
  }
  for (int ix = 0; ix < nx_; ++ix) {
    const int i = 2 * ix;
    bottom_edges_.push_back({lattice_node(i, 0), lattice_node(i + 1, 0), lattice_node(i + 2, 0)});
  }
  for (int iy = 0; iy < ny_; ++iy) {
    const int j = 2 * iy;
    right_edges_.push_back(
        {lattice_node(imax, j), lattice_node(imax, j + 1), lattice_node(imax, j + 2)});
  }
  for (int ix = nx_ - 1; ix >= 0; --ix) {
    const int i = 2 * ix;
    top_edges_.push_back(
        {lattice_node(i + 2, jmax), lattice_node(i + 1, jmax), lattice_node(i, jmax)});
  }
  for (int iy = ny_ - 1; iy >= 0; --iy) {
    const int j = 2 * iy;
    left_edges_.push_back({lattice_node(0, j + 2), lattice_node(0, j + 1), lattice_node(0, j)});
  }
}

Vector2 StructuredMesh::element_centroid(int e) const {
  const ElementNodes& n = element(e);
  return 0.25 * (node(n[0]) + node(n[1]) + node(n[2]) + node(n[3]));
}

std::vector<int> StructuredMesh::boundary_nodes() const {
  std::vector<int> nodes(bottom_nodes_);
  for (const auto* face : {&top_nodes_, &left_nodes_, &right_nodes_}) {
    nodes.insert(nodes.end(), face->begin(), face->end());
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

std::vector<QuadraticEdge> StructuredMesh::boundary_loop() const {
  std::vector<QuadraticEdge> loop(bottom_edges_);
  loop.insert(loop.end(), right_edges_.begin(), right_edges_.end());
  loop.insert(loop.end(), top_edges_.begin(), top_edges_.end());
  loop.insert(loop.end(), left_edges_.begin(), left_edges_.end());
  return loop;
}

}  // namespace csm::macro
