#include "micro/QuasiStaticDriver.hpp"

#include "micro/CellRamp.hpp"
#include "micro/ContactForces.hpp"
#include "micro/DemStepper.hpp"
#include "micro/GearPredictorCorrector.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>

namespace csm::micro {
namespace {

/// The cell of the next step: the ramp's, with the servo-controlled components of F replaced
/// by their servo values (updated from the last stress).
Eigen::Matrix2d servo_cell(const Eigen::Matrix2d& H_ramp, const StressControl& control,
                           const Eigen::Matrix2d& stress, const Eigen::Matrix2d& H0,
                           Eigen::Matrix2d& F_servo) {
  Eigen::Matrix2d F = H_ramp * H0.inverse();
  for (int k = 0; k < 4; ++k) {
    if (!control.controlled[k]) continue;
    const int i = k / 2, j = k % 2;
    F_servo(i, j) += control.gain * (control.target(i, j) - stress(i, j)) * control.compliance[k];
    F(i, j) = F_servo(i, j);
  }
  return F * H0;
}

bool servo_settled(const StressControl* control, const Eigen::Matrix2d& stress, double tolerance) {
  if (!control) return true;
  for (int k = 0; k < 4; ++k) {
    if (!control->controlled[k]) continue;
    const int i = k / 2, j = k % 2;
    const double scale = std::max(std::fabs(control->target(i, j)), stress.norm());
    if (std::fabs(stress(i, j) - control->target(i, j)) > 10.0 * tolerance * scale) return false;
  }
  return true;
}

bool finite(const Eigen::Matrix2d& m) { return m.allFinite(); }

/// The hold test, evaluated once per window after the ramp: steady stress, balanced forces,
/// servo targets met.
class EquilibriumTest {
 public:
  /// `stress_floor`: the skeleton floor (Pa); the force floor is its contact force, the floor
  /// times the mean radius (the force of a 1e-4 overlap).
  EquilibriumTest(const DynamicsSettings& s, const StressControl* control,
                  const Eigen::Matrix2d& stress, double stress_floor, double mean_radius)
      : s_(s),
        control_(control),
        window_stress_(stress),
        stress_floor_(stress_floor),
        force_floor_(stress_floor * mean_radius) {}

  /// Called after step k (1-based) of a run whose ramp has n_ramp steps.
  bool passed(std::int64_t k, std::int64_t n_ramp, const ContactForces& forces) {
    if (k < n_ramp || (k - n_ramp) % s_.hold_window != 0) return false;
    const Eigen::Matrix2d& stress = forces.stress();
    const bool settled = stress_settled(window_stress_, stress, s_.stress_tolerance, stress_floor_);
    window_stress_ = stress;
    return k > n_ramp && settled &&
           forces.unbalanced_force_ratio(force_floor_) < s_.force_tolerance &&
           servo_settled(control_, stress, s_.stress_tolerance);
  }

 private:
  const DynamicsSettings& s_;
  const StressControl* control_;
  Eigen::Matrix2d window_stress_;
  double stress_floor_, force_floor_;
};

/// Number of ramp steps of an increment of size |ΔF − I|.
std::int64_t ramp_steps(const VolumeElement& ve, const DynamicsSettings& s, double size,
                        double mean_stress, double dt, double kn) {
  if (s.integrator == Integrator::fire) return s.min_steps_per_increment;
  // Without contacts the stress scale falls back to the skeleton floor.
  const double sigma = std::max(std::fabs(mean_stress), skeleton_stress_floor(kn));
  const double rate = s.inertial_number * std::sqrt(sigma / ve.density) / ve.mean_radius();
  const double n = std::ceil(size / (rate * dt));
  return std::max<std::int64_t>(s.min_steps_per_increment,
                                static_cast<std::int64_t>(std::min(n, 1.0e15)));
}

/// Sets the grains moving by `change` (ds, dθ per grain) over `duration`; the higher Gear
/// derivatives start at zero, as from rest.
void move_along(GrainArrays& g, const Eigen::VectorXd& change, double duration) {
  g.stop();
  for (std::size_t i = 0; i < g.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(3 * i);
    g.vx[i] = change(row) / duration;
    g.vy[i] = change(row + 1) / duration;
    g.omega[i] = change(row + 2) / duration;
  }
}

VeResponse failed(VeResponse r, std::string why) {
  r.converged = false;
  r.failure = std::move(why);
  return r;
}

}  // namespace

void fill_statistics(VeResponse& r, const VolumeElement& ve, const ContactForces& forces) {
  const Eigen::Matrix2d F = ve.deformation_gradient();
  r.deformation_gradient = F;
  r.cauchy = forces.stress();
  r.piola = F.determinant() * r.cauchy * F.inverse().transpose();
  r.void_ratio = ve.void_ratio();
  r.coordination = ve.coordination();
  r.cohesive_coordination = ve.cohesive_coordination();
  r.broken_bonds = ve.broken_bonds;
  r.unbalanced_force_ratio = forces.unbalanced_force_ratio();
}

double skeleton_stress_floor(double kn) { return 1.0e-4 * kn; }

bool stress_settled(const Eigen::Matrix2d& previous, const Eigen::Matrix2d& current,
                    double tolerance, double floor) {
  return (current - previous).norm() / std::max(current.norm(), floor) < tolerance;
}

double max_time_step_factor(const ContactParameters& contact, const VolumeElement& ve) {
  // Gershgorin bound of the mass-normalised stiffness per contact: translations 2(kn + kt)/m,
  // rotations (2 + 2 + 2√2)·kt/m (I = m r²/2, lever r) and the rolling spring's kr/I_i +
  // kr/√(I_i I_j) ≤ 4kr/(m r_min²), r_min the smallest grain's radius (whose mass is m_min, the
  // mass of dt = α√(m_min/kn)); at most 6 contacts per grain.
  const double r_min = ve.min_radius();
  const double per_contact =
      std::max(2.0 * (contact.kn + contact.kt),
               (4.0 + 2.0 * std::sqrt(2.0)) * contact.kt + 4.0 * contact.kr / (r_min * r_min));
  return GearPredictorCorrector::kOmegaDtLimit / std::sqrt(6.0 * per_contact / contact.kn);
}

std::optional<std::string> unstable_time_step(double alpha, const ContactParameters& contact,
                                              const VolumeElement& ve) {
  const double limit = max_time_step_factor(contact, ve);
  if (alpha < limit) return std::nullopt;
  return "time_step_factor " + std::to_string(alpha) +
         " is at or beyond the Gear stability limit " + std::to_string(limit);
}

double time_step(const VolumeElement& ve, const ContactParameters& contact, double alpha) {
  return alpha * std::sqrt(ve.min_mass() / contact.kn);
}

VeResponse measure(VolumeElement& ve, const ContactParameters& contact, bool hold_bonds) {
  ContactForces forces(ve, contact, 0.0);
  forces.hold_bonds(hold_bonds);
  forces.compute(Eigen::Matrix2d::Zero(), 0.0);
  forces.store_contacts();
  VeResponse r;
  fill_statistics(r, ve, forces);
  r.converged = finite(r.cauchy);
  if (!r.converged) r.failure = "non-finite stress in the VE";
  return r;
}

std::optional<std::string> inadmissible_trial(const VolumeElement& ve, const Eigen::Matrix2d& F,
                                              const StressControl* control) {
  if (!F.allFinite() || F.determinant() <= 0.0)
    return "the deformation gradient is not finite or has det F <= 0";
  if (control) return std::nullopt;
  if (const auto why = narrow_cell(F * ve.reference_cell, largest_radius(ve.grains), list_skin(ve)))
    return "the trial cell F·H0 is beyond the VE's neighbour search: " + *why;
  return std::nullopt;
}

VeResponse drive_to(VolumeElement& ve, const Eigen::Matrix2d& F, const ContactParameters& contact,
                    const DynamicsSettings& s, const StressControl* control, NeighbourList* list,
                    const Eigen::VectorXd* fluctuation) {
  const auto start = std::chrono::steady_clock::now();
  VeResponse r;
  const auto finish = [&](VeResponse out) {
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
  };
  if (const auto why = inadmissible_trial(ve, F, control)) return finish(failed(r, *why));
  if (s.integrator == Integrator::gear)
    if (const auto why = unstable_time_step(s.time_step_factor, contact, ve))
      return finish(failed(r, *why));
  ContactForces forces = list ? ContactForces(ve, contact, s.viscous_damping, std::move(*list))
                              : ContactForces(ve, contact, s.viscous_damping);
  forces.hold_bonds(s.hold_ruptures);
  forces.compute(Eigen::Matrix2d::Zero(), 0.0);
  const double dt_unit = time_step(ve, contact, 1.0);
  const double dt = s.time_step_factor * dt_unit;
  const CellRamp ramp(ve.cell, F * ve.reference_cell);
  const std::int64_t n_ramp =
      ramp_steps(ve, s, ramp.size(), 0.5 * forces.stress().trace(), dt, contact.kn);
  // An increment whose ramp alone exceeds the budget cannot reach equilibrium: say so at once
  // rather than spend max_steps on it (a Newton overshoot asks for such trials).
  if (n_ramp > s.max_steps) {
    fill_statistics(r, ve, forces);
    return finish(failed(r, "the ramp of this increment needs " + std::to_string(n_ramp) +
                                " DEM steps, beyond max_steps = " + std::to_string(s.max_steps)));
  }
  const bool predicted = fluctuation != nullptr && s.integrator == Integrator::gear;
  if (predicted) move_along(ve.grains, *fluctuation, static_cast<double>(n_ramp) * dt);
  DemStepper stepper(ve, s, dt, dt_unit);
  Eigen::Matrix2d F_servo = ve.deformation_gradient();
  EquilibriumTest equilibrium(s, control, forces.stress(), skeleton_stress_floor(contact.kn),
                              ve.mean_radius());
  std::int64_t k = 0;
  while (k < s.max_steps && !r.converged) {
    ++k;
    Eigen::Matrix2d H = ramp.at(std::min(1.0, static_cast<double>(k) / n_ramp));
    if (control) H = servo_cell(H, *control, forces.stress(), ve.reference_cell, F_servo);
    stepper.step(ve, forces, H);
    if (predicted && k == n_ramp) ve.grains.stop();
    if (!finite(forces.stress()) || !ve.cell.allFinite()) {
      r.dem_steps = k;
      return finish(failed(
          r, "non-finite stress or cell during the DEM run (step " + std::to_string(k) + ")"));
    }
    r.converged = equilibrium.passed(k, n_ramp, forces);
  }
  forces.store_contacts();
  if (list) *list = forces.release_list();
  // FIRE's velocities are fictitious: its relaxed state is left at rest.
  if (s.integrator == Integrator::fire) ve.grains.stop();
  fill_statistics(r, ve, forces);
  r.dem_steps = k;
  r.hold_steps = std::max<std::int64_t>(0, k - n_ramp);
  if (!r.converged)
    r.failure = "no equilibrium within max_steps = " + std::to_string(s.max_steps) +
                " DEM steps (ramp " + std::to_string(n_ramp) + ", unbalanced force ratio " +
                std::to_string(r.unbalanced_force_ratio) + ")";
  return finish(r);
}

}  // namespace csm::micro
