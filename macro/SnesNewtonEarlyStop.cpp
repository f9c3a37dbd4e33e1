// SnesNewton's early stops: a solve that its recent residuals say cannot converge within the cap
// (NewtonSettings::stagnation_window), and an iterate that overloads a bond past the limit of
// the rupture overshoot (NewtonSettings::rupture_index_limit).
#include "macro/SnesNewton.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace csm::macro {

namespace {
std::string significant(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", x);
  return text;
}
}  // namespace

// The stagnation test watches the best residual ratio so far, b_k = min(r_0..r_k), over the last
// m iterations. A solve whose b has at least halved over them is making progress, and goes on
// whatever its projection: Newton's rate grows as it nears a solution, so a projection of the
// rate so far is pessimistic. One that has not (a 2-cycle, a rise, a creep slower than
// 2^(−1/m) an iteration) ends when, at that rate ρ = (b_k/b_{k−m})^(1/m), the tolerance lies
// beyond the cap: k + log(target/b_k)/log ρ > max_iterations. What the cap would end is then
// ended sooner, and the caller's remedy (a retry with avalanches, or a cut) comes sooner; a
// creep that reaches the tolerance within the cap is left alone.
bool SnesNewton::stops_early(const OutOfBalance& balance) {
  const int k = static_cast<int>(iterates_.size()) - 1;
  if (settings_.rupture_index_limit > 0.0) {
    for (std::size_t gp = 0; gp < responses_.size(); ++gp) {
      const double zeta = responses_[gp].stats.largest_rupture_index;
      if (zeta <= settings_.rupture_index_limit) continue;
      early_reason_ = "RUPTURE_OVERSHOOT";
      early_failure_ = "gp " + std::to_string(gp) + " has a bond at zeta " + significant(zeta) +
                       " > " + significant(settings_.rupture_index_limit) + " at iterate " +
                       std::to_string(k);
      return true;
    }
  }
  const int m = settings_.stagnation_window;
  if (m <= 0 || k < m) return false;
  const auto best_up_to = [this](int j) {
    double best = iterates_[0].residual_ratio;
    for (int i = 1; i <= j; ++i) best = std::min(best, iterates_[static_cast<std::size_t>(i)].residual_ratio);
    return best;
  };
  const double now = best_up_to(k), then = best_up_to(k - m);
  const double target =
      balance.boundary_norm > 0.0
          ? std::max(settings_.residual_rtol, settings_.residual_atol / balance.boundary_norm)
          : settings_.residual_rtol;
  if (!(now > target) || !(then > 0.0) || now <= 0.5 * then) return false;
  const double rate = std::pow(now / then, 1.0 / m);
  const double needed = rate < 1.0 ? std::log(target / now) / std::log(rate) : HUGE_VAL;
  if (k + needed <= settings_.max_iterations) return false;
  early_reason_ = "DIVERGED_STAGNATION";
  early_failure_ = "the best residual ratio went from " + significant(then) + " to " +
                   significant(now) + " over iterations " + std::to_string(k - m) + "-" +
                   std::to_string(k) + ": at that rate the tolerance " + significant(target) +
                   " is out of reach of max_iterations " +
                   std::to_string(settings_.max_iterations);
  return true;
}

}  // namespace csm::macro
