#pragma once
/// The platen's programme over one curve row under solver.settle_rows: from rest at strain ε₀
/// and time t₀ it rises to ε̇ as sin² over the row's first quarter of strain, moves at ε̇ over
/// its middle half, and comes back to rest as cos² over its last quarter, exactly at the row's
/// strain ε₁, where it stays while the specimen settles (value type).
///
/// With g(τ) the strain of a PlatenRamp of rate ε̇ over ε_r = (ε₁ − ε₀)/4 (0 for τ ≤ 0), whose
/// rise takes t_r = 2ε_r/ε̇, the programme is ε(t) = ε₀ + g(τ) − g(τ − 2t_r), τ = t − t₀: the
/// second ramp, started where the first has reached ε̇ and moved a further ε_r at it, cancels
/// the first's rate as smoothly as the first built it, and the sum stops at ε₀ + 2ε̇t_r = ε₁
/// at τ = 3t_r. The row takes 1.5× the time of moving at ε̇ throughout; the velocity and the
/// acceleration are continuous at both ends, so stopping sends no shock ρcv into the specimen.
#include "macro/PlatenRamp.hpp"

#include <algorithm>

namespace csm::macro {

class SettledRowPlaten {
 public:
  /// rate ε̇ > 0; the row from `start_strain` at `start_time` to `end_strain` > start_strain.
  SettledRowPlaten(double rate, double start_time, double start_strain, double end_strain)
      : ramp_(rate, 0.25 * (end_strain - start_strain)),
        start_time_(start_time),
        start_strain_(start_strain),
        end_strain_(end_strain) {}

  /// The platen at time t: at rest at ε₀ before t₀, at rest at ε₁ exactly from end_time() on.
  [[nodiscard]] PlatenMotion at(double t) const {
    if (t >= end_time()) return {end_strain_, 0.0, 0.0};
    const PlatenMotion rise = rising(t - start_time_);
    const PlatenMotion fall = rising(t - start_time_ - 2.0 * ramp_.ramp_time());
    return {std::min(start_strain_ + rise.strain - fall.strain, end_strain_), rise.rate - fall.rate,
            rise.acceleration - fall.acceleration};
  }
  /// t₀ + 3t_r: when the platen reaches ε₁.
  [[nodiscard]] double end_time() const { return start_time_ + 3.0 * ramp_.ramp_time(); }

 private:
  [[nodiscard]] PlatenMotion rising(double tau) const {
    return tau <= 0.0 ? PlatenMotion{} : ramp_.at(tau);
  }

  PlatenRamp ramp_;
  double start_time_, start_strain_, end_strain_;
};

}  // namespace csm::macro
