#pragma once
/// Nearest-image geometry of a periodic cell H (columns are the cell vectors); stateless helpers.
#include <Eigen/Core>

#include <cmath>

// nearest_integer() below rounds by an addition that reassociating compilers would fold away.
#if defined(__FAST_MATH__)
#error "micro/PeriodicCell.hpp: csm's micro library must not be compiled with -ffast-math"
#endif

namespace csm::micro {

/// Nearest integer of x, halves to even, for |x| < 2⁵¹: x + 1.5·2⁵² has no fraction bits, so
/// the addition rounds x to an integer in the default rounding mode, and the subtraction is
/// exact. Two additions on every x86-64 (std::nearbyint is a libm call without SSE4.1,
/// std::trunc(x ± ½) four instructions). A choice between halves is a choice between two images
/// equally far, which no pair within a list's cutoff ever meets. The compiler must not
/// reassociate floating point (no -ffast-math), which would fold the two additions away.
inline double nearest_integer(double x) {
  constexpr double kShifter = 6755399441055744.0;  // 1.5·2⁵²
  return (x + kShifter) - kShifter;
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
