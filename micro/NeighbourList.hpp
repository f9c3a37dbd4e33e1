#pragma once
/// Verlet list of candidate grain pairs of a periodic, sheared and stretched cell (owns its lists).
///
/// Pairs closer than r_i + r_j + skin are found with cell lists binned in reduced coordinates,
/// the bin count along each reduced axis chosen from the cell's real width across that axis, so
/// the 3×3 stencil stays complete however the cell shears. The list is valid until the grains'
/// fluctuations plus the cell's deformation since the build could have closed the skin:
///   2·max_g |H (s_g − s_g^build)| + ‖H H_build⁻¹ − I‖_F · cutoff > skin.
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace csm::micro {

/// The skin of the DEM's lists (ContactForces, the implicit increment): a tenth of the VE's mean
/// radius. Under slow shear the list is rebuilt about every thousand steps, and fewer candidate
/// pairs make each step cheaper (measured).
[[nodiscard]] inline double list_skin(const VolumeElement& ve) { return 0.1 * ve.mean_radius(); }

/// The largest grain radius, which sets the list's cutoff 2 r_max + skin (grains not empty).
[[nodiscard]] inline double largest_radius(const GrainArrays& grains) {
  return *std::max_element(grains.radius.begin(), grains.radius.end());
}

/// Why cell H is too narrow for a list of grains of largest radius r_max with that skin (some
/// pair within 2 r_max + skin would have two nearest images), or nothing when it is wide enough.
[[nodiscard]] std::optional<std::string> narrow_cell(const Eigen::Matrix2d& H, double r_max,
                                                     double skin);

class NeighbourList {
 public:
  /// `skin` is the extra distance beyond contact that the list covers (m).
  explicit NeighbourList(double skin) : skin_(skin) {}

  /// True when the list built last may miss a pair that now touches.
  [[nodiscard]] bool needs_rebuild(const Eigen::Matrix2d& H, const GrainArrays& grains) const;

  /// Candidate pairs (i < j), sorted, of the grains in cell H. Throws std::invalid_argument when
  /// the cell is too small for a unique nearest image of every candidate pair (narrow_cell: the
  /// solvers refuse such a trial cell first, as a failed evaluation).
  void build(const Eigen::Matrix2d& H, const GrainArrays& grains);

  [[nodiscard]] const std::vector<std::pair<std::int32_t, std::int32_t>>& pairs() const {
    return pairs_;
  }
  [[nodiscard]] std::int64_t builds() const { return builds_; }
  [[nodiscard]] double skin() const { return skin_; }

 private:
  void collect_binned(const Eigen::Matrix2d& H, const GrainArrays& grains, int n1, int n2);
  void collect_all(const Eigen::Matrix2d& H, const GrainArrays& grains);
  void add_if_close(const Eigen::Matrix2d& H, const GrainArrays& grains, int a, int b);

  double skin_;
  double cutoff_ = 0.0;  ///< 2 r_max + skin
  std::vector<std::pair<std::int32_t, std::int32_t>> pairs_;
  std::vector<double> sx_build_, sy_build_;
  Eigen::Matrix2d H_build_inverse_ = Eigen::Matrix2d::Zero();
  std::vector<std::int32_t> bin_start_, bin_grains_;
  std::int64_t builds_ = 0;
};

}  // namespace csm::micro
