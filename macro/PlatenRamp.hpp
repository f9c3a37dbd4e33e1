#pragma once
/// The platen's programme under the explicit scheme: the axial strain rate rises from 0 to ε̇ as
/// sin² over a ramp time, then stays (value type).
///
/// ε̇(t) = ε̇ sin²(πt/2t_r) for t < t_r, with t_r = 2 ε_r/ε̇ so that the ramp strains ε_r;
/// ε(t) = ε̇ (t/2 − t_r/2π · sin(πt/t_r)) there and ε_r + ε̇ (t − t_r) after. The start has no
/// jump in velocity nor in acceleration, so it launches no shock into the specimen (a velocity
/// step would, ρcv of stress). ramp_strain 0 is the velocity step (the wave test's).
#include <cmath>
#include <numbers>

namespace csm::macro {

/// The platen's axial strain magnitude, its rate and acceleration at one time (value type).
struct PlatenMotion {
  double strain = 0.0, rate = 0.0, acceleration = 0.0;
};

class PlatenRamp {
 public:
  PlatenRamp(double rate, double ramp_strain)
      : rate_(rate), ramp_time_(rate > 0.0 ? 2.0 * ramp_strain / rate : 0.0) {}

  /// Axial strain magnitude at time t.
  [[nodiscard]] double strain(double t) const {
    if (t >= ramp_time_) return rate_ * (t - 0.5 * ramp_time_);
    return rate_ * (0.5 * t - ramp_time_ / (2.0 * std::numbers::pi) *
                                  std::sin(std::numbers::pi * t / ramp_time_));
  }
  /// dε/dt at t.
  [[nodiscard]] double rate(double t) const {
    if (t >= ramp_time_) return rate_;
    const double s = std::sin(0.5 * std::numbers::pi * t / ramp_time_);
    return rate_ * s * s;
  }
  /// d²ε/dt² at t.
  [[nodiscard]] double acceleration(double t) const {
    if (t >= ramp_time_) return 0.0;
    return rate_ * 0.5 * std::numbers::pi / ramp_time_ *
           std::sin(std::numbers::pi * t / ramp_time_);
  }
  [[nodiscard]] double ramp_time() const { return ramp_time_; }
  [[nodiscard]] PlatenMotion at(double t) const { return {strain(t), rate(t), acceleration(t)}; }

 private:
  double rate_, ramp_time_;
};

}  // namespace csm::macro
