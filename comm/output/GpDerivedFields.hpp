#pragma once
/// The gp fields of a snapshot in the flat row-major tables that both writers store.
///
/// Built once per output step from a FieldSnapshot (which stays the caller's); each table is
/// n_gp rows with a fixed column count, so HDF5 and VTU see the same numbers.
#include "comm/output/FieldSnapshot.hpp"

#include <Eigen/Core>

namespace csm::output {

/// n x k row-major table of doubles.
using Table = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Tensors flattened (11, 12, 21, 22) and the strain measures derived from F.
struct GpDerivedFields {
  Table F;               ///< n_gp x 4
  Table cauchy;          ///< n_gp x 4
  Table green_lagrange;  ///< n_gp x 3: E11, E22, E12
  GpScalars von_mises_strain;
};

[[nodiscard]] GpDerivedFields derive_gp_fields(const GaussPointFields& gp);

}  // namespace csm::output
