#include "micro/GearPredictorCorrector.hpp"

#include <Eigen/LU>

#include <cmath>

#include "micro/VectorClones.hpp"

namespace csm::micro {
namespace {

// The kernels take their arrays as __restrict parameters: GCC honours restrict on parameters
// (not on local pointers), and with the arrays known distinct it vectorises the loops instead of
// giving up on the run-time alias checks of a dozen arrays (the corrector was a fifth of a step).

/// Cundall's local non-viscous damping of one force component against its velocity; sign(0) = 0
/// leaves the force as it is. A select of constants, so the loop stays branch-free.
double damped(double force, double velocity, double c) {
  const double sign = velocity == 0.0 ? 0.0 : std::copysign(1.0, velocity);
  return force - c * std::fabs(force) * sign;
}

/// The Taylor predictor of one degree of freedom over n grains.
CSM_VECTOR_CLONES
void predict_values(std::size_t n, double h, double* __restrict r, double* __restrict v,
                    double* __restrict a, const double* __restrict b) {
  const double h2 = 0.5 * h * h, h3 = h * h * h / 6.0;
  for (std::size_t k = 0; k < n; ++k) {
    r[k] += v[k] * h + a[k] * h2 + b[k] * h3;
    v[k] += a[k] * h + b[k] * h2;
    a[k] += b[k] * h;
  }
}

/// The corrector of one degree of freedom: Δa = a(F) − a_p spread over r, v, a and b.
CSM_VECTOR_CLONES
void correct_values(std::size_t n, double dt, double* __restrict r, double* __restrict v,
                    double* __restrict a, double* __restrict b,
                    const double* __restrict acceleration) {
  const double c0 = dt * dt / 12.0, c1 = 5.0 * dt / 12.0, c3 = 1.0 / dt;
  for (std::size_t k = 0; k < n; ++k) {
    const double delta = acceleration[k] - a[k];
    r[k] += c0 * delta;
    v[k] += c1 * delta;
    a[k] = acceleration[k];
    b[k] += c3 * delta;
  }
}

/// Reduced accelerations H⁻¹F/m of the damped forces (damping against the real-space
/// fluctuating velocity u = H·ṡ).
CSM_VECTOR_CLONES
void translational_accelerations(std::size_t n, const Eigen::Matrix2d& H, double c,
                                 const double* __restrict vx, const double* __restrict vy,
                                 const double* __restrict fx, const double* __restrict fy,
                                 const double* __restrict inv_mass, double* __restrict accel_x,
                                 double* __restrict accel_y) {
  const Eigen::Matrix2d G = H.inverse();
  const double H00 = H(0, 0), H01 = H(0, 1), H10 = H(1, 0), H11 = H(1, 1);
  const double G00 = G(0, 0), G01 = G(0, 1), G10 = G(1, 0), G11 = G(1, 1);
  for (std::size_t k = 0; k < n; ++k) {
    const double Fx = damped(fx[k], H00 * vx[k] + H01 * vy[k], c);
    const double Fy = damped(fy[k], H10 * vx[k] + H11 * vy[k], c);
    accel_x[k] = (G00 * Fx + G01 * Fy) * inv_mass[k];
    accel_y[k] = (G10 * Fx + G11 * Fy) * inv_mass[k];
  }
}

/// Angular accelerations T/I of the damped torques.
CSM_VECTOR_CLONES
void angular_accelerations(std::size_t n, double c, const double* __restrict omega,
                           const double* __restrict torque, const double* __restrict inv_inertia,
                           double* __restrict accel) {
  for (std::size_t k = 0; k < n; ++k) accel[k] = damped(torque[k], omega[k], c) * inv_inertia[k];
}

}  // namespace

GearPredictorCorrector::GearPredictorCorrector(const VolumeElement& ve, double dt,
                                               double local_damping)
    : dt_(dt), damping_(local_damping), inverse_(ve), accel_x_(ve.grain_count()),
      accel_y_(ve.grain_count()), accel_theta_(ve.grain_count()) {}

void GearPredictorCorrector::predict(GrainArrays& g) const {
  const std::size_t n = g.size();
  predict_values(n, dt_, g.sx.data(), g.vx.data(), g.ax.data(), g.bx.data());
  predict_values(n, dt_, g.sy.data(), g.vy.data(), g.ay.data(), g.by.data());
  predict_values(n, dt_, g.theta.data(), g.omega.data(), g.alpha.data(), g.beta.data());
}

void GearPredictorCorrector::correct(GrainArrays& g, const Eigen::Matrix2d& H,
                                     const std::vector<double>& fx, const std::vector<double>& fy,
                                     const std::vector<double>& torque) {
  const std::size_t n = g.size();
  translational_accelerations(n, H, damping_, g.vx.data(), g.vy.data(), fx.data(), fy.data(),
                              inverse_.mass.data(), accel_x_.data(), accel_y_.data());
  angular_accelerations(n, damping_, g.omega.data(), torque.data(), inverse_.inertia.data(),
                        accel_theta_.data());
  correct_values(n, dt_, g.sx.data(), g.vx.data(), g.ax.data(), g.bx.data(), accel_x_.data());
  correct_values(n, dt_, g.sy.data(), g.vy.data(), g.ay.data(), g.by.data(), accel_y_.data());
  correct_values(n, dt_, g.theta.data(), g.omega.data(), g.alpha.data(), g.beta.data(),
                 accel_theta_.data());
}

}  // namespace csm::micro
