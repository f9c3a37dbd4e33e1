#pragma once
/// Nearest-image geometry of a periodic cell H (columns are the cell vectors); stateless helpers.
#include <Eigen/Core>

#include <cmath>

namespace csm::micro {

/// Nearest integer of x, halves away from zero, by truncation of x ± ½ (inlined: no libm call;
/// one rounding instruction in the AVX2 clones, where SSE4.1 is there). The same value as the
/// round trip through a 64-bit integer for every |x| < 2⁶³.
inline double nearest_integer(double x) { return std::trunc(x + (x >= 0.0 ? 0.5 : -0.5)); }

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
