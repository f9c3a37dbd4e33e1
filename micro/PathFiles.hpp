#pragma once
/// Readers of the text inputs of `csm ve` (stateless functions): the mixed-control path
/// PATH.csv and the packing file PACK.csv of DESIGN.md. Errors name the source and the line.
#include "micro/MixedControl.hpp"

#include <Eigen/Core>

#include <istream>
#include <string>
#include <vector>

namespace csm::micro {

/// The range of a path's values: a component of F within ±10 (a thousand per cent of strain; a
/// bonded packing has lost every contact long before), a stress target within ±1e12 Pa (a
/// thousand GPa, far beyond any rock's strength). Beyond, a row is refused as a
/// typing error rather than driven for 10¹⁵ DEM steps or into a collapsed cell.
inline constexpr double kMaxPathGradient = 10.0;
inline constexpr double kMaxPathStress = 1.0e12;

/// PATH.csv: a header naming the four components in the order 11, 12, 21, 22, each `Fij` (total
/// deformation gradient from the reference state) or `sij` (Cauchy stress target, Pa, tension
/// positive), then one row of four numbers per increment, within the range above and with
/// det F > 0 where F is prescribed whole. Throws std::invalid_argument naming the line.
std::vector<PathRow> read_path(std::istream& in, const std::string& source);

/// A packing file: `# cell H11,H12,H21,H22` (m), a header `x,y,r`, one disk per row (m).
struct Packing {
  Eigen::Matrix2d cell = Eigen::Matrix2d::Identity();
  std::vector<Eigen::Vector3d> disks;
};
Packing read_packing(std::istream& in, const std::string& source);

}  // namespace csm::micro
