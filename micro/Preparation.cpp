#include "micro/Preparation.hpp"

#include "micro/ContactForces.hpp"
#include "micro/DemStepper.hpp"
#include "micro/PeriodicCell.hpp"
#include "micro/QuasiStaticDriver.hpp"
#include "micro/Require.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace csm::micro {
namespace {

/// Uniform in [0, 1) from the top 53 bits of one draw: portable, unlike std distributions.
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

constexpr int kPlacementAttempts = 100000;
/// The compaction servo: ε̇_a = −ε̇_max·clamp(gain·(σ0 − p_a)/σ0, −1, 1) on each cell axis, and
/// a symmetric shear rate ε̇_12 = −½ε̇_max·clamp(gain·σ12/σ0, −1, 1).
constexpr double kServoGain = 2.0;
/// Servo accuracy on each axis pressure and on the shear stress (of σ0) at the end.
constexpr double kPressureTolerance = 2.0e-3;
/// Compaction runs faster (10× the inertial number) while the pressure is below this fraction.
constexpr double kGasPressure = 0.1;
constexpr std::int64_t kCompactionBudget = 5000000;
constexpr int kFrictionSearchRuns = 10;
constexpr double kMaxFriction = 2.0;

bool overlaps_placed(const VolumeElement& ve, std::size_t g) {
  const auto& s = ve.grains;
  for (std::size_t o = 0; o < g; ++o) {
    double dsx = s.sx[g] - s.sx[o], dsy = s.sy[g] - s.sy[o];
    nearest_image(dsx, dsy);
    if ((ve.cell * Eigen::Vector2d(dsx, dsy)).norm() < s.radius[g] + s.radius[o]) return true;
  }
  return false;
}

/// Compacts `ve` under a stress servo to σ0 at the given friction; returns the DEM steps used.
std::int64_t compact(VolumeElement& ve, const ContactParameters& contact,
                     const DynamicsSettings& dynamics, double sigma0) {
  ContactForces forces(ve, contact, dynamics.viscous_damping);
  forces.compute(Eigen::Matrix2d::Zero(), 0.0);
  DynamicsSettings gear = dynamics;
  gear.integrator = Integrator::gear;
  const double dt_unit = time_step(ve, contact, 1.0), dt = dynamics.time_step_factor * dt_unit;
  DemStepper stepper(ve, gear, dt, dt_unit);
  const double rate_max =
      dynamics.inertial_number * std::sqrt(sigma0 / ve.density) / ve.mean_radius();
  for (std::int64_t k = 1; k <= kCompactionBudget; ++k) {
    const Eigen::Matrix2d& stress = forces.stress();
    // Axis errors drive the normal strain rates, the shear stress a symmetric shear rate: the
    // compacted stress is isotropic, σ = −σ0·I.
    const Eigen::Vector3d error((sigma0 + stress(0, 0)) / sigma0, (sigma0 + stress(1, 1)) / sigma0,
                                0.5 * (stress(0, 1) + stress(1, 0)) / sigma0);
    const double boost = -stress.trace() / 2.0 < kGasPressure * sigma0 ? 10.0 : 1.0;
    const auto rate = [&](int a) {
      return -boost * rate_max * std::clamp(kServoGain * error(a), -1.0, 1.0) * dt;
    };
    Eigen::Matrix2d stretch;
    stretch << 1.0 + rate(0), 0.5 * rate(2), 0.5 * rate(2), 1.0 + rate(1);
    stepper.step(ve, forces, stretch * ve.cell);
    if (!forces.stress().allFinite())
      throw std::runtime_error("prepare_volume_element: non-finite stress during compaction");
    if (k % dynamics.hold_window == 0 && error.cwiseAbs().maxCoeff() < kPressureTolerance &&
        forces.unbalanced_force_ratio() < dynamics.force_tolerance) {
      forces.store_contacts();
      return k;
    }
  }
  throw std::runtime_error("prepare_volume_element: compaction did not reach sigma0 within " +
                           std::to_string(kCompactionBudget) + " DEM steps");
}

/// One compaction of a copy of the gas at friction mu: the compacted VE.
VolumeElement compacted(const VolumeElement& gas, ContactParameters contact, double mu,
                        const DynamicsSettings& dynamics, double sigma0,
                        PreparationReport& report) {
  VolumeElement ve = gas;
  contact.mu = mu;
  report.dem_steps += compact(ve, contact, dynamics, sigma0);
  ++report.compactions;
  return ve;
}

/// The compaction runs Gear whatever the integrator: a step at or beyond its stability limit
/// would spend the whole compaction budget (or blow up) before any other check sees it.
void require_stable_compaction(const ContactParameters& contact, const DynamicsSettings& dynamics,
                               const VolumeElement& gas) {
  if (const auto why = unstable_time_step(dynamics.time_step_factor, contact, gas))
    throw std::invalid_argument("prepare_volume_element: " + *why + " of the compaction");
}

/// Weak bonds cannot hold a packing compacted at a friction above the contact friction: at fixed
/// cell it rearranges, breaks them and unjams (a cohesionless frictionless VE keeps no contact).
void require_pressure_kept(const VeResponse& relaxed, const VolumeElement& ve,
                           const PreparationSettings& prep, const ContactParameters& contact,
                           double compaction_friction) {
  const double pressure = -0.5 * relaxed.cauchy.trace();
  if (std::fabs(pressure - prep.pressure) <= kRelaxedPressureTolerance * prep.pressure) return;
  throw std::runtime_error(
      "prepare_volume_element: compacted at friction " + std::to_string(compaction_friction) +
      " and bonded, the VE relaxed at contact friction " + std::to_string(contact.mu) +
      " to a mean stress of " + std::to_string(pressure) +
      " Pa instead of sigma0 = " + std::to_string(prep.pressure) + " Pa (" +
      std::to_string(ve.bonded_count()) + " bonds left, Z = " + std::to_string(ve.coordination()) +
      "): its bonds cannot hold it; use stronger bonds, or compact at a friction no higher than "
      "the contact friction (adjust_friction off)");
}

/// Bisection of the compaction friction on Z(μ), which decreases with μ.
VolumeElement search_friction(const VolumeElement& gas, const PreparationSettings& prep,
                              const ContactParameters& contact, const DynamicsSettings& dynamics,
                              PreparationReport& report) {
  double mu = prep.compaction_friction;
  VolumeElement best = compacted(gas, contact, mu, dynamics, prep.pressure, report);
  double best_mu = mu;
  const auto miss = [&](const VolumeElement& ve) {
    return ve.coordination() - prep.target_coordination;
  };
  double lo = 0.0, hi = kMaxFriction;
  (miss(best) > 0.0 ? lo : hi) = mu;
  for (int run = 1; run < kFrictionSearchRuns; ++run) {
    if (std::fabs(miss(best)) <= 0.5 * prep.coordination_tolerance) break;
    mu = 0.5 * (lo + hi);
    VolumeElement trial = compacted(gas, contact, mu, dynamics, prep.pressure, report);
    (miss(trial) > 0.0 ? lo : hi) = mu;
    if (std::fabs(miss(trial)) < std::fabs(miss(best))) {
      best = std::move(trial);
      best_mu = mu;
    }
  }
  report.compaction_friction = best_mu;
  if (std::fabs(miss(best)) > prep.coordination_tolerance)
    throw std::runtime_error("prepare_volume_element: no compaction friction in [0, " +
                             std::to_string(kMaxFriction) +
                             "] reaches Z = " + std::to_string(prep.target_coordination) +
                             " within " + std::to_string(prep.coordination_tolerance) +
                             " (best Z = " + std::to_string(best.coordination()) + " at friction " +
                             std::to_string(best_mu) + ")");
  return best;
}

}  // namespace

VolumeElement random_gas(const PackingSettings& packing, double initial_solid_fraction) {
  packing.validate();
  std::mt19937_64 rng(packing.seed);
  VolumeElement ve;
  ve.density = packing.density;
  ve.grains.resize(static_cast<std::size_t>(packing.count));
  double solid = 0.0;
  for (auto& r : ve.grains.radius) {
    r = packing.mean_radius *
        (1.0 - packing.radius_spread + 2.0 * packing.radius_spread * uniform(rng));
    solid += std::numbers::pi * r * r;
  }
  const double side = std::sqrt(solid / initial_solid_fraction);
  ve.cell = side * Eigen::Matrix2d::Identity();
  for (std::size_t g = 0; g < ve.grain_count(); ++g) {
    int attempt = 0;
    do {
      require(++attempt <= kPlacementAttempts,
              "random_gas: cannot place grain " + std::to_string(g) +
                  " without overlap; lower initial_solid_fraction");
      ve.grains.sx[g] = uniform(rng);
      ve.grains.sy[g] = uniform(rng);
    } while (overlaps_placed(ve, g));
  }
  ve.reference_cell = ve.cell;
  return ve;
}

VolumeElement prepare_volume_element(const PackingSettings& packing,
                                     const PreparationSettings& preparation,
                                     const ContactParameters& contact,
                                     const DynamicsSettings& dynamics, PreparationReport* report) {
  preparation.validate();
  contact.validate();
  dynamics.validate();
  const VolumeElement gas = random_gas(packing, preparation.initial_solid_fraction);
  require_stable_compaction(contact, dynamics, gas);
  PreparationReport local;
  PreparationReport& rep = report ? *report : local;
  VolumeElement ve = preparation.adjust_friction
                         ? search_friction(gas, preparation, contact, dynamics, rep)
                         : compacted(gas, contact, preparation.compaction_friction, dynamics,
                                     preparation.pressure, rep);
  if (!preparation.adjust_friction) rep.compaction_friction = preparation.compaction_friction;
  rep.coordination = ve.coordination();
  {
    ContactForces forces(ve, contact, 0.0);
    forces.bond_touching(0.0);
    forces.compute(Eigen::Matrix2d::Zero(), 0.0);
    forces.store_contacts();
  }
  DynamicsSettings relax = dynamics;
  relax.integrator = Integrator::gear;
  ve.reference_cell = ve.cell;
  const VeResponse relaxed = drive_to(ve, Eigen::Matrix2d::Identity(), contact, relax);
  rep.dem_steps += relaxed.dem_steps;
  if (!relaxed.converged)
    throw std::runtime_error("prepare_volume_element: bonded VE did not relax: " + relaxed.failure);
  require_pressure_kept(relaxed, ve, preparation, contact, rep.compaction_friction);
  ve.set_reference_to_current();
  ve.broken_bonds = 0;
  return ve;
}

VolumeElement volume_element_from_packing(const Eigen::Matrix2d& H,
                                          const std::vector<Eigen::Vector3d>& disks,
                                          const ContactParameters& contact, double density,
                                          bool bond_touching) {
  require(H.allFinite() && H.determinant() > 0.0,
          "volume_element_from_packing: the cell matrix must have a positive determinant");
  require(disks.size() >= 2, "volume_element_from_packing: need at least two disks");
  require_positive(density, "volume_element_from_packing: density");
  VolumeElement ve;
  ve.cell = ve.reference_cell = H;
  ve.density = density;
  ve.grains.resize(disks.size());
  const Eigen::Matrix2d H_inverse = H.inverse();
  for (std::size_t g = 0; g < disks.size(); ++g) {
    require(disks[g].allFinite() && disks[g].z() > 0.0, "volume_element_from_packing: disk " +
                                                            std::to_string(g) +
                                                            " needs finite x, y and a radius > 0");
    const Eigen::Vector2d s = H_inverse * disks[g].head<2>();
    ve.grains.sx[g] = s.x();
    ve.grains.sy[g] = s.y();
    ve.grains.radius[g] = disks[g].z();
  }
  ContactForces forces(ve, contact, 0.0);
  if (bond_touching) forces.bond_touching(1.0e-6 * ve.mean_radius());
  forces.compute(Eigen::Matrix2d::Zero(), 0.0);
  forces.store_contacts();
  return ve;
}

}  // namespace csm::micro
