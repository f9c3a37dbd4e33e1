#include "micro/NeighbourList.hpp"

#include "micro/PeriodicCell.hpp"
#include "micro/VectorClones.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace csm::micro {
namespace {

/// max_g |H (s_g − s_g^build)|² over n grains. The maximum is taken over the squares' bits as
/// integers, which order like the squares themselves (non-negative doubles): GCC vectorises an
/// integer maximum, not a floating-point one (it may not reorder the comparisons of NaNs).
CSM_VECTOR_CLONES
double max_squared_displacement(std::size_t n, const Eigen::Matrix2d& H,
                                const double* __restrict sx, const double* __restrict sy,
                                const double* __restrict sx_build,
                                const double* __restrict sy_build) {
  const double H00 = H(0, 0), H01 = H(0, 1), H10 = H(1, 0), H11 = H(1, 1);
  std::int64_t max_bits = 0;
  for (std::size_t g = 0; g < n; ++g) {
    const double dsx = sx[g] - sx_build[g], dsy = sy[g] - sy_build[g];
    const double dx = H00 * dsx + H01 * dsy, dy = H10 * dsx + H11 * dsy;
    max_bits = std::max(max_bits, std::bit_cast<std::int64_t>(dx * dx + dy * dy));
  }
  return std::bit_cast<double>(max_bits);
}

/// Bin index of reduced coordinate s among n bins of [0, 1), periodic.
int bin_of(double s, int n) {
  const double wrapped = s - std::floor(s);
  return std::min(static_cast<int>(wrapped * n), n - 1);
}

}  // namespace

bool NeighbourList::needs_rebuild(const Eigen::Matrix2d& H, const GrainArrays& grains) const {
  if (builds_ == 0 || sx_build_.size() != grains.size()) return true;
  const double max_sq = max_squared_displacement(
      grains.size(), H, grains.sx.data(), grains.sy.data(), sx_build_.data(), sy_build_.data());
  const double cell_change = (H * H_build_inverse_ - Eigen::Matrix2d::Identity()).norm();
  return 2.0 * std::sqrt(max_sq) + cell_change * cutoff_ > skin_;
}

std::optional<std::string> narrow_cell(const Eigen::Matrix2d& H, double r_max, double skin) {
  if (2.0 * r_max + skin < unambiguous_range(H)) return std::nullopt;
  return "the periodic cell (narrowest width " + std::to_string(2.0 * unambiguous_range(H)) +
         " m) is too small for grains of radius " + std::to_string(r_max) +
         " m: need a width above 2·(2 r_max + skin) = " +
         std::to_string(2.0 * (2.0 * r_max + skin)) + " m";
}

void NeighbourList::build(const Eigen::Matrix2d& H, const GrainArrays& grains) {
  const double r_max = largest_radius(grains);
  if (const auto why = narrow_cell(H, r_max, skin_))
    throw std::invalid_argument("NeighbourList: " + *why);
  cutoff_ = 2.0 * r_max + skin_;
  pairs_.clear();
  const int n1 = static_cast<int>(cell_width_across(H, 1) / cutoff_);
  const int n2 = static_cast<int>(cell_width_across(H, 0) / cutoff_);
  if (n1 >= 3 && n2 >= 3)
    collect_binned(H, grains, n1, n2);
  else
    collect_all(H, grains);
  std::sort(pairs_.begin(), pairs_.end());
  sx_build_ = grains.sx;
  sy_build_ = grains.sy;
  H_build_inverse_ = H.inverse();
  ++builds_;
}

void NeighbourList::add_if_close(const Eigen::Matrix2d& H, const GrainArrays& grains, int a,
                                 int b) {
  double dsx = grains.sx[b] - grains.sx[a], dsy = grains.sy[b] - grains.sy[a];
  nearest_image(dsx, dsy);
  const double lx = H(0, 0) * dsx + H(0, 1) * dsy, ly = H(1, 0) * dsx + H(1, 1) * dsy;
  const double reach = grains.radius[a] + grains.radius[b] + skin_;
  if (lx * lx + ly * ly < reach * reach) pairs_.emplace_back(std::min(a, b), std::max(a, b));
}

void NeighbourList::collect_all(const Eigen::Matrix2d& H, const GrainArrays& grains) {
  const int n = static_cast<int>(grains.size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) add_if_close(H, grains, a, b);
}

void NeighbourList::collect_binned(const Eigen::Matrix2d& H, const GrainArrays& grains, int n1,
                                   int n2) {
  // Counting sort of grains into n1 × n2 bins of the reduced unit square.
  const int n = static_cast<int>(grains.size());
  const int bins = n1 * n2;
  bin_start_.assign(bins + 1, 0);
  bin_grains_.resize(n);
  std::vector<int> bin(n);
  for (int g = 0; g < n; ++g) {
    bin[g] = bin_of(grains.sx[g], n1) * n2 + bin_of(grains.sy[g], n2);
    ++bin_start_[bin[g] + 1];
  }
  for (int b = 0; b < bins; ++b) bin_start_[b + 1] += bin_start_[b];
  std::vector<int> fill(bin_start_.begin(), bin_start_.end() - 1);
  for (int g = 0; g < n; ++g) bin_grains_[fill[bin[g]]++] = g;

  for (int b1 = 0; b1 < n1; ++b1)
    for (int b2 = 0; b2 < n2; ++b2) {
      const int home = b1 * n2 + b2;
      for (int d1 = -1; d1 <= 1; ++d1)
        for (int d2 = -1; d2 <= 1; ++d2) {
          const int other = ((b1 + d1 + n1) % n1) * n2 + (b2 + d2 + n2) % n2;
          for (int p = bin_start_[home]; p < bin_start_[home + 1]; ++p)
            for (int q = bin_start_[other]; q < bin_start_[other + 1]; ++q)
              if (bin_grains_[p] < bin_grains_[q])
                add_if_close(H, grains, bin_grains_[p], bin_grains_[q]);
        }
    }
}

}  // namespace csm::micro
