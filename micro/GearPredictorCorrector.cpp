#include "micro/GearPredictorCorrector.hpp"

#include "micro/VectorClones.hpp"

#include <Eigen/LU>

#include <cmath>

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

/// The corrector's coefficients for Δa = a(F) − a_p: r += c0·Δa, v += c1·Δa, b += c3·Δa.
struct CorrectorCoefficients {
  explicit CorrectorCoefficients(double dt)
      : c0(dt * dt / 12.0), c1(5.0 * dt / 12.0), c3(1.0 / dt) {}
  double c0, c1, c3;
};

/// The corrector of one degree of freedom of one grain, from its acceleration a(F).
inline void correct_value(const CorrectorCoefficients& c, double acceleration, double& r, double& v,
                          double& a, double& b) {
  const double delta = acceleration - a;
  r += c.c0 * delta;
  v += c.c1 * delta;
  a = acceleration;
  b += c.c3 * delta;
}

/// The corrector of the translations at the reduced accelerations H⁻¹F/m of the damped forces
/// (damping against the real-space fluctuating velocity u = H·ṡ of the prediction), in one
/// pass: each grain's acceleration is used where it is computed.
CSM_VECTOR_CLONES
void correct_translations(std::size_t n, const Eigen::Matrix2d& H, double c, double dt,
                          double* __restrict sx, double* __restrict vx, double* __restrict ax,
                          double* __restrict bx, double* __restrict sy, double* __restrict vy,
                          double* __restrict ay, double* __restrict by, const double* __restrict fx,
                          const double* __restrict fy, const double* __restrict inv_mass) {
  const Eigen::Matrix2d G = H.inverse();
  const double H00 = H(0, 0), H01 = H(0, 1), H10 = H(1, 0), H11 = H(1, 1);
  const double G00 = G(0, 0), G01 = G(0, 1), G10 = G(1, 0), G11 = G(1, 1);
  const CorrectorCoefficients coefficients(dt);
  for (std::size_t k = 0; k < n; ++k) {
    const double Fx = damped(fx[k], H00 * vx[k] + H01 * vy[k], c);
    const double Fy = damped(fy[k], H10 * vx[k] + H11 * vy[k], c);
    correct_value(coefficients, (G00 * Fx + G01 * Fy) * inv_mass[k], sx[k], vx[k], ax[k], bx[k]);
    correct_value(coefficients, (G10 * Fx + G11 * Fy) * inv_mass[k], sy[k], vy[k], ay[k], by[k]);
  }
}

/// The corrector of the rotations at the angular accelerations T/I of the damped torques.
CSM_VECTOR_CLONES
void correct_rotations(std::size_t n, double c, double dt, double* __restrict theta,
                       double* __restrict omega, double* __restrict alpha, double* __restrict beta,
                       const double* __restrict torque, const double* __restrict inv_inertia) {
  const CorrectorCoefficients coefficients(dt);
  for (std::size_t k = 0; k < n; ++k)
    correct_value(coefficients, damped(torque[k], omega[k], c) * inv_inertia[k], theta[k], omega[k],
                  alpha[k], beta[k]);
}

}  // namespace

GearPredictorCorrector::GearPredictorCorrector(const VolumeElement& ve, double dt,
                                               double local_damping)
    : dt_(dt), damping_(local_damping), inverse_(ve) {}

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
  correct_translations(n, H, damping_, dt_, g.sx.data(), g.vx.data(), g.ax.data(), g.bx.data(),
                       g.sy.data(), g.vy.data(), g.ay.data(), g.by.data(), fx.data(), fy.data(),
                       inverse_.mass.data());
  correct_rotations(n, damping_, dt_, g.theta.data(), g.omega.data(), g.alpha.data(), g.beta.data(),
                    torque.data(), inverse_.inertia.data());
}

}  // namespace csm::micro
