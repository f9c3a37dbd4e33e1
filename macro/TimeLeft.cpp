#include "macro/TimeLeft.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace csm::macro {

namespace {
// The row of the largest |q|, when the last row has fallen below it by kPeakDrop; else none.
std::ptrdiff_t passed_peak(const std::vector<CurveRow>& curve) {
  const auto peak = std::max_element(
      curve.begin(), curve.end(),
      [](const CurveRow& a, const CurveRow& b) { return std::abs(a.q) < std::abs(b.q); });
  const bool passed =
      peak + 1 != curve.end() && std::abs(curve.back().q) < (1.0 - kPeakDrop) * std::abs(peak->q);
  return passed ? peak - curve.begin() : -1;
}
}  // namespace

TimeLeft estimate_time_left(const std::vector<CurveRow>& curve, double final_axial_strain) {
  TimeLeft left;
  if (curve.empty()) return left;
  const double done = std::abs(curve.back().axial_strain);
  const double remaining = final_axial_strain - done;
  if (remaining <= 0.0) {
    left.known = true;
    return left;
  }
  double elapsed = 0.0;
  for (const CurveRow& r : curve) elapsed += r.wall_s;
  left.at_cost_so_far = done > 0.0 ? elapsed * remaining / done : 0.0;
  const std::ptrdiff_t peak = passed_peak(curve);
  const auto rows = static_cast<std::ptrdiff_t>(curve.size());
  const std::ptrdiff_t after = peak < 0 ? 0 : rows - 1 - peak;
  if (after < kRowsAfterPeak) return left;
  // The recent half of the post-peak rows; a snap-back's rows count with their net advance.
  const std::ptrdiff_t window = std::max<std::ptrdiff_t>(kRowsAfterPeak, (after + 1) / 2);
  const std::ptrdiff_t first = rows - window;
  double cost = 0.0;
  for (std::ptrdiff_t i = first; i < rows; ++i) cost += curve[static_cast<std::size_t>(i)].wall_s;
  const double advance = done - std::abs(curve[static_cast<std::size_t>(first - 1)].axial_strain);
  if (!(advance > 0.0)) return left;
  // A run short of its end has one row left at least, whatever the strain that row covers.
  left.known = true;
  left.seconds = std::max(cost / advance * remaining, cost / static_cast<double>(window));
  return left;
}

}  // namespace csm::macro
