#include "micro/FireRelaxation.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace csm::micro {
namespace {

// Bitzek et al.'s recommended constants.
constexpr int kMinPositiveSteps = 5;
constexpr double kGrow = 1.1, kShrink = 0.5, kAlphaStart = 0.1, kAlphaDecay = 0.99;

}  // namespace

FireRelaxation::FireRelaxation(const VolumeElement& ve, double dt_start, double dt_max)
    : dt_(dt_start), dt_max_(dt_max), alpha_(kAlphaStart), inverse_(ve) {}

void FireRelaxation::move(GrainArrays& g) const {
  for (std::size_t k = 0; k < g.size(); ++k) {
    g.sx[k] += g.vx[k] * dt_;
    g.sy[k] += g.vy[k] * dt_;
    g.theta[k] += g.omega[k] * dt_;
  }
}

void FireRelaxation::accelerate(GrainArrays& g, const Eigen::Matrix2d& H,
                                const std::vector<double>& fx, const std::vector<double>& fy,
                                const std::vector<double>& torque) {
  const Eigen::Matrix2d Hinv = H.inverse();
  double power = 0.0, v_sq = 0.0, f_sq = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    // Real-space fluctuation velocity, accelerated by the force (semi-implicit Euler).
    const double ux = H(0, 0) * g.vx[k] + H(0, 1) * g.vy[k] + dt_ * fx[k] * inverse_.mass[k];
    const double uy = H(1, 0) * g.vx[k] + H(1, 1) * g.vy[k] + dt_ * fy[k] * inverse_.mass[k];
    g.vx[k] = Hinv(0, 0) * ux + Hinv(0, 1) * uy;
    g.vy[k] = Hinv(1, 0) * ux + Hinv(1, 1) * uy;
    g.omega[k] += dt_ * torque[k] * inverse_.inertia[k];
    const double r = g.radius[k], w = g.omega[k] * r, q = torque[k] / r;
    power += fx[k] * ux + fy[k] * uy + q * w;
    v_sq += ux * ux + uy * uy + w * w;
    f_sq += fx[k] * fx[k] + fy[k] * fy[k] + q * q;
  }
  if (power <= 0.0) {
    std::fill(g.vx.begin(), g.vx.end(), 0.0);
    std::fill(g.vy.begin(), g.vy.end(), 0.0);
    std::fill(g.omega.begin(), g.omega.end(), 0.0);
    dt_ *= kShrink;
    alpha_ = kAlphaStart;
    positive_steps_ = 0;
    return;
  }
  if (f_sq > 0.0) {
    const double mix = alpha_ * std::sqrt(v_sq / f_sq);
    for (std::size_t k = 0; k < g.size(); ++k) {
      const double ux = (1.0 - alpha_) * (H(0, 0) * g.vx[k] + H(0, 1) * g.vy[k]) + mix * fx[k];
      const double uy = (1.0 - alpha_) * (H(1, 0) * g.vx[k] + H(1, 1) * g.vy[k]) + mix * fy[k];
      g.vx[k] = Hinv(0, 0) * ux + Hinv(0, 1) * uy;
      g.vy[k] = Hinv(1, 0) * ux + Hinv(1, 1) * uy;
      const double r = g.radius[k];
      g.omega[k] = (1.0 - alpha_) * g.omega[k] + mix * torque[k] / (r * r);
    }
  }
  if (++positive_steps_ > kMinPositiveSteps) {
    dt_ = std::min(dt_ * kGrow, dt_max_);
    alpha_ *= kAlphaDecay;
  }
}

}  // namespace csm::micro
