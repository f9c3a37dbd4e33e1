#include "micro/GearPredictorCorrector.hpp"

#include <Eigen/LU>

#include <cmath>

namespace csm::micro {
namespace {

/// Cundall's local non-viscous damping of one force component against its velocity.
double damped(double force, double velocity, double c) {
  if (velocity == 0.0) return force;
  return force - c * std::fabs(force) * (velocity > 0.0 ? 1.0 : -1.0);
}

}  // namespace

GearPredictorCorrector::GearPredictorCorrector(const VolumeElement& ve, double dt,
                                               double local_damping)
    : dt_(dt), damping_(local_damping), inverse_(ve) {}

void GearPredictorCorrector::predict(GrainArrays& g) const {
  const double h = dt_, h2 = 0.5 * h * h, h3 = h * h * h / 6.0;
  const auto advance = [&](std::vector<double>& r, std::vector<double>& v, std::vector<double>& a,
                           const std::vector<double>& b) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      r[k] += v[k] * h + a[k] * h2 + b[k] * h3;
      v[k] += a[k] * h + b[k] * h2;
      a[k] += b[k] * h;
    }
  };
  advance(g.sx, g.vx, g.ax, g.bx);
  advance(g.sy, g.vy, g.ay, g.by);
  advance(g.theta, g.omega, g.alpha, g.beta);
}

void GearPredictorCorrector::correct(GrainArrays& g, const Eigen::Matrix2d& H,
                                     const std::vector<double>& fx, const std::vector<double>& fy,
                                     const std::vector<double>& torque) const {
  const double c0 = dt_ * dt_ / 12.0, c1 = 5.0 * dt_ / 12.0, c3 = 1.0 / dt_;
  const Eigen::Matrix2d Hinv = H.inverse();
  const auto update = [&](double& r, double& v, double& a, double& b,
                          double acceleration) {
    const double delta = acceleration - a;
    r += c0 * delta;
    v += c1 * delta;
    a = acceleration;
    b += c3 * delta;
  };
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double ux = H(0, 0) * g.vx[k] + H(0, 1) * g.vy[k];
    const double uy = H(1, 0) * g.vx[k] + H(1, 1) * g.vy[k];
    const double Fx = damped(fx[k], ux, damping_), Fy = damped(fy[k], uy, damping_);
    const double T = damped(torque[k], g.omega[k], damping_);
    update(g.sx[k], g.vx[k], g.ax[k], g.bx[k],
           (Hinv(0, 0) * Fx + Hinv(0, 1) * Fy) * inverse_.mass[k]);
    update(g.sy[k], g.vy[k], g.ay[k], g.by[k],
           (Hinv(1, 0) * Fx + Hinv(1, 1) * Fy) * inverse_.mass[k]);
    update(g.theta[k], g.omega[k], g.alpha[k], g.beta[k], T * inverse_.inertia[k]);
  }
}

}  // namespace csm::micro
