// SnesNewton's early stops: a solve whose best residual has stopped improving
// (NewtonSettings::stagnation_window), and an iterate that overloads a bond past the limit of
// the rupture overshoot (NewtonSettings::rupture_index_limit).
#include "macro/ResponseSummary.hpp"
#include "macro/SnesNewton.hpp"

#include <algorithm>
#include <string>

namespace csm::macro {

namespace {
/// The fraction of the best residual that m iterations must improve on to count as progress.
constexpr double kStagnation = 0.9;
}  // namespace

// The stagnation test watches the best residual ratio so far, b_k = min(r_0..r_k), over the last
// m iterations: where it has fallen by less than a tenth (b_k > 0.9·b_{k−m}) the solve is going
// round (a 2-cycle between two states, a rise, the post-peak alternations of a band VE's fold)
// and the cap would end it; the caller's remedy (a retry with avalanches, or a cut) then comes
// sooner. A projection of the rate so far to the cap was tried first and dropped: on the paper's
// element it ended the slow solves of a cascade (a best ratio halving every 8 iterations from
// 5e-3) that the cap lets converge. Any solve that improves by a tenth every m iterations, however
// slowly that gets it to the tolerance, is left to the cap.
bool SnesNewton::stops_early(const OutOfBalance& balance) {
  const int k = static_cast<int>(iterates_.size()) - 1;
  if (settings_.rupture_index_limit > 0.0) {
    const LargestRuptureIndex largest = largest_rupture_index(responses_);
    if (largest.zeta > settings_.rupture_index_limit) {
      early_reason_ = "RUPTURE_OVERSHOOT";
      early_failure_ =
          "gp " + std::to_string(largest.gp) + " has a bond at zeta " + significant(largest.zeta) +
          " > " + significant(settings_.rupture_index_limit) + " at iterate " + std::to_string(k);
      return true;
    }
  }
  const int m = settings_.stagnation_window;
  if (m <= 0 || k < m) return false;
  const auto best_up_to = [this](int j) {
    double best = iterates_[0].residual_ratio;
    for (int i = 1; i <= j; ++i)
      best = std::min(best, iterates_[static_cast<std::size_t>(i)].residual_ratio);
    return best;
  };
  const double now = best_up_to(k), then = best_up_to(k - m);
  const double target =
      balance.boundary_norm > 0.0
          ? std::max(settings_.residual_rtol, settings_.residual_atol / balance.boundary_norm)
          : settings_.residual_rtol;
  if (!(now > target) || now <= kStagnation * then) return false;
  early_reason_ = "DIVERGED_STAGNATION";
  early_failure_ = "the best residual ratio went from " + significant(then) + " to " +
                   significant(now) + " over iterations " + std::to_string(k - m) + "-" +
                   std::to_string(k) + " (the tolerance " + significant(target) +
                   "): less than a tenth better";
  return true;
}

}  // namespace csm::macro
