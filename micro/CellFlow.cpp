#include "micro/CellFlow.hpp"

#include "micro/ContactForces.hpp"
#include "micro/DemStepper.hpp"
#include "micro/QuasiStaticDriver.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>

namespace csm::micro {

Eigen::Matrix2d cayley_step(const Eigen::Matrix2d& L, double h) {
  const Eigen::Matrix2d half = 0.5 * h * L;
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  return (I - half).inverse() * (I + half);
}

std::int64_t flow_steps(double dt, double h_stable) {
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(dt / h_stable)));
}

double fluctuation_kinetic_energy(const VolumeElement& ve) {
  const GrainArrays& g = ve.grains;
  const Eigen::Matrix2d& H = ve.cell;
  double energy = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const Eigen::Vector2d u = H * Eigen::Vector2d(g.vx[k], g.vy[k]);
    const double m = ve.mass(k);
    energy +=
        0.5 * m * (u.squaredNorm() + 0.5 * g.radius[k] * g.radius[k] * g.omega[k] * g.omega[k]);
  }
  return energy;
}

VeResponse advance_cell(VolumeElement& ve, const Eigen::Matrix2d& L, double dt,
                        const ContactParameters& contact, const DynamicsSettings& s,
                        NeighbourList* list) {
  const auto start = std::chrono::steady_clock::now();
  VeResponse r;
  const auto failed = [&](std::string why) {
    r.converged = false;
    r.failure = std::move(why);
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  if (!L.allFinite() || !(dt > 0.0) || !std::isfinite(dt))
    return failed("advance: the velocity gradient is not finite or dt <= 0");
  if (s.integrator != Integrator::gear)
    return failed(
        "advance: the explicit scheme needs dem.integrator gear (FIRE's time is "
        "fictitious)");
  if (const auto why = unstable_time_step(s.time_step_factor, contact, ve))
    return failed("advance: " + *why);
  const double dt_unit = time_step(ve, contact, 1.0);
  const std::int64_t n = flow_steps(dt, s.time_step_factor * dt_unit);
  if (n > s.max_steps)
    return failed("advance: dt = " + std::to_string(dt) + " s needs " + std::to_string(n) +
                  " DEM steps, beyond max_steps = " + std::to_string(s.max_steps));
  const double h = dt / static_cast<double>(n);
  const Eigen::Matrix2d Q = cayley_step(L, h);
  Eigen::Matrix2d H_end = ve.cell;
  for (std::int64_t k = 0; k < n; ++k) H_end = Q * H_end;
  if (const auto why = inadmissible_trial(ve, H_end * ve.reference_cell.inverse(), nullptr))
    return failed("advance: " + *why);
  ContactForces forces = list ? ContactForces(ve, contact, s.viscous_damping, std::move(*list))
                              : ContactForces(ve, contact, s.viscous_damping);
  forces.hold_bonds(false);
  DemStepper stepper(ve, s, h, dt_unit);
  for (std::int64_t k = 0; k < n; ++k) {
    stepper.step(ve, forces, Q * ve.cell);
    if (!forces.stress().allFinite() || !ve.cell.allFinite()) {
      r.dem_steps = k + 1;
      return failed("advance: non-finite stress or cell (DEM step " + std::to_string(k + 1) + ")");
    }
  }
  forces.store_contacts();
  if (list) *list = forces.release_list();
  fill_statistics(r, ve, forces);
  r.kinetic_energy_density = fluctuation_kinetic_energy(ve) / ve.area();
  r.dem_steps = n;
  r.converged = true;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace csm::micro
