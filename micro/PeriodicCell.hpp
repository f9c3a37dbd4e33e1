#pragma once
/// Nearest-image geometry of a periodic cell H (columns are the cell vectors); stateless helpers.
#include <Eigen/Core>

#include <cmath>

namespace csm::micro {

/// Nearest integer of a moderate |x| (< 2⁶³) by truncation, inlined (no libm call).
inline double nearest_integer(double x) {
  return static_cast<double>(static_cast<long long>(x + (x >= 0.0 ? 0.5 : -0.5)));
}

/// Reduced difference s_j − s_i folded to its nearest periodic image, each component in [−½, ½].
inline void nearest_image(double& dsx, double& dsy) {
  dsx -= nearest_integer(dsx);
  dsy -= nearest_integer(dsy);
}

/// Distance between the two faces of the cell parallel to column `other` of H: A/|h_other|.
/// A bin of reduced width 1/n along the other axis is at least this/n wide in real space.
inline double cell_width_across(const Eigen::Matrix2d& H, int other) {
  return H.determinant() / H.col(other).norm();
}

/// Largest real distance for which the nearest image is unambiguous: half the narrower width.
inline double unambiguous_range(const Eigen::Matrix2d& H) {
  return 0.5 * std::min(cell_width_across(H, 0), cell_width_across(H, 1));
}

}  // namespace csm::micro
