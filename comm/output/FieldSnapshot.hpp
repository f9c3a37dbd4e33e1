#pragma once
/// The plain data that the field writers take: the mesh once, then one snapshot per output step.
///
/// The caller (the macro driver on rank 0) owns and fills these structs; the writers only read
/// them. Conventions (fixed by the team): node coordinates in the reference configuration with
/// the origin bottom-left, x right, y up; Q8 connectivity in VTK_QUADRATIC_QUAD order (corners
/// counterclockwise from bottom-left, then mid-sides 0-1, 1-2, 2-3, 3-0), 0-based; four Gauss
/// points (gps) per element, gp id = 4*element + k; tensors 2x2 with Cauchy stress tension
/// positive (Pa).
#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace csm::output {

/// n x 2 coordinates or vectors, row-major so that a row is one point (and HDF5 sees n x 2).
using Points = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
/// n_el x 8 node ids of Q8 elements, 0-based.
using Connectivity = Eigen::Matrix<std::int64_t, Eigen::Dynamic, 8, Eigen::RowMajor>;
/// One scalar per gp.
using GpScalars = Eigen::VectorXd;
/// One integer per gp.
using GpCounts = Eigen::Matrix<std::int64_t, Eigen::Dynamic, 1>;

/// The structured nx x ny Q8 mesh of the specimen, written once per fields file.
struct MeshView {
  int nx = 0;
  int ny = 0;
  Points nodes;  ///< reference node coordinates (m)
  Connectivity elements;
  Points gauss_points;  ///< reference gp coordinates (m), 4 per element

  [[nodiscard]] Eigen::Index node_count() const { return nodes.rows(); }
  [[nodiscard]] Eigen::Index element_count() const { return elements.rows(); }
  [[nodiscard]] Eigen::Index gp_count() const { return gauss_points.rows(); }
};

/// The boundary conditions of the biaxial test that the fields alone do not tell, written once
/// per fields file so that a reader can recompute the nodal force balance of each step.
struct LoadingView {
  std::string test;                 ///< "compression" | "extension"
  std::string platen;               ///< "smooth" | "rough"
  double confining_pressure = 0.0;  ///< σ3 on the lateral faces (follower load), Pa
};

/// The per-gp state of one output step, in gp-id order.
struct GaussPointFields {
  Points current;                       ///< current gp coordinates (m)
  std::vector<Eigen::Matrix2d> F;       ///< deformation gradient
  std::vector<Eigen::Matrix2d> cauchy;  ///< Cauchy stress, tension positive (Pa)
  GpScalars void_ratio;
  GpScalars coordination;           ///< Z, contacts per grain
  GpScalars cohesive_coordination;  ///< Zc, bonded contacts per grain
  GpCounts broken_bonds;
  GpScalars cost_s;  ///< wall time of the gp's VE in this step (s)

  /// Sizes the per-gp arrays (current, the scalars, the counts) for n gps; F and cauchy are
  /// filled by push_back.
  void resize(Eigen::Index n) {
    current.resize(n, 2);
    void_ratio.resize(n);
    coordination.resize(n);
    cohesive_coordination.resize(n);
    broken_bonds.resize(n);
    cost_s.resize(n);
  }
};

/// One output step: the load level, the nodal displacements and the gp fields.
struct FieldSnapshot {
  std::int64_t step = 0;
  double axial_strain = 0.0;  ///< fraction, compression positive (as in curve.csv)
  double q = 0.0;             ///< sigma1 - sigma3 (Pa), compression positive
  double p = 0.0;             ///< mean stress (Pa), compression positive
  Points displacement;        ///< nodal displacements (m)
  GaussPointFields gp;
};

/// Throws std::invalid_argument naming the first array whose length does not fit the mesh.
void check_consistent(const MeshView& mesh, const FieldSnapshot& snapshot);

/// Throws std::invalid_argument when the mesh arrays disagree with nx, ny or each other.
void check_consistent(const MeshView& mesh);

}  // namespace csm::output
