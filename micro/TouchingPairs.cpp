#include "micro/TouchingPairs.hpp"

#include "micro/VectorClones.hpp"

#include <cmath>

namespace csm::micro {
namespace {

/// The kinematics of TouchingPairs::kinematics over raw arrays: __restrict parameters tell GCC
/// the arrays are distinct, so it vectorises the loop without run-time alias checks.
CSM_VECTOR_CLONES
void contact_kinematics(std::size_t m, double w, double dt, const double* __restrict lx,
                        const double* __restrict ly, const double* __restrict ri,
                        const double* __restrict rj, const double* __restrict vx,
                        const double* __restrict vy, const double* __restrict omega_i,
                        const double* __restrict omega_j, double* __restrict nx,
                        double* __restrict ny, double* __restrict overlap, double* __restrict dut,
                        double* __restrict dtheta, double* __restrict vn) {
  for (std::size_t k = 0; k < m; ++k) {
    const double d = std::sqrt(lx[k] * lx[k] + ly[k] * ly[k]);
    const double n_x = lx[k] / d, n_y = ly[k] / d, t_x = -n_y, t_y = n_x;
    const double omega_n = (vx[k] * t_x + vy[k] * t_y) / d;
    const double wi = omega_i[k] + w, wj = omega_j[k] + w;
    dut[k] = (omega_n * (ri[k] + rj[k]) - wi * ri[k] - wj * rj[k]) * dt;
    dtheta[k] = (omega_j[k] - omega_i[k]) * dt;
    overlap[k] = ri[k] + rj[k] - d;
    vn[k] = vx[k] * n_x + vy[k] * n_y;
    nx[k] = n_x;
    ny[k] = n_y;
  }
}

}  // namespace

void TouchingPairs::kinematics(double w, double dt) {
  contact_kinematics(count, w, dt, lx, ly, ri, rj, vx, vy, omega_i, omega_j, nx, ny, overlap, dut,
                     dtheta, vn);
}

}  // namespace csm::micro
