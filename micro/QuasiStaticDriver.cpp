#include "micro/QuasiStaticDriver.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "micro/ContactForces.hpp"
#include "micro/DemStepper.hpp"
#include "micro/GearPredictorCorrector.hpp"

namespace csm::micro {
namespace {

/// Rotation angle of a 2×2 rotation-plus-stretch ΔF = R(φ)U (polar decomposition).
double polar_angle(const Eigen::Matrix2d& dF) {
  return std::atan2(dF(1, 0) - dF(0, 1), dF(0, 0) + dF(1, 1));
}

Eigen::Matrix2d rotation(double phi) {
  Eigen::Matrix2d R;
  R << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
  return R;
}

/// The cell path H(τ) = R(τφ)(I + τ(U − I))H_c, τ ∈ [0, 1].
class CellRamp {
 public:
  CellRamp(const Eigen::Matrix2d& H_start, const Eigen::Matrix2d& H_end) : H_start_(H_start) {
    const Eigen::Matrix2d dF = H_end * H_start.inverse();
    phi_ = polar_angle(dF);
    stretch_ = rotation(-phi_) * dF;
    size_ = (dF - Eigen::Matrix2d::Identity()).norm();
  }
  [[nodiscard]] Eigen::Matrix2d at(double tau) const {
    const Eigen::Matrix2d U =
        Eigen::Matrix2d::Identity() + tau * (stretch_ - Eigen::Matrix2d::Identity());
    return rotation(tau * phi_) * U * H_start_;
  }
  [[nodiscard]] double size() const { return size_; }

 private:
  Eigen::Matrix2d H_start_, stretch_;
  double phi_ = 0.0, size_ = 0.0;
};

/// Applies the stress servo to the components of F it controls.
void apply_servo(const StressControl& control, const Eigen::Matrix2d& stress,
                 Eigen::Matrix2d& F_servo) {
  for (int k = 0; k < 4; ++k) {
    if (!control.controlled[k]) continue;
    const int i = k / 2, j = k % 2;
    F_servo(i, j) += control.gain * (control.target(i, j) - stress(i, j)) * control.compliance[k];
  }
}

bool servo_settled(const StressControl* control, const Eigen::Matrix2d& stress,
                   double tolerance) {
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

/// Number of ramp steps of an increment of size |ΔF − I|.
std::int64_t ramp_steps(const VolumeElement& ve, const DynamicsSettings& s, double size,
                        double mean_stress, double dt, double kn) {
  if (s.integrator == Integrator::fire) return s.min_steps_per_increment;
  // Without contacts the stress scale falls back to a small fraction of the contact stiffness.
  const double sigma = std::max(std::fabs(mean_stress), 1.0e-4 * kn);
  const double rate = s.inertial_number * std::sqrt(sigma / ve.density) / ve.mean_radius();
  const double n = std::ceil(size / (rate * dt));
  return std::max<std::int64_t>(s.min_steps_per_increment,
                                static_cast<std::int64_t>(std::min(n, 1.0e15)));
}

VeResponse failed(VeResponse r, std::string why) {
  r.converged = false;
  r.failure = std::move(why);
  return r;
}

}  // namespace

double max_time_step_factor(const ContactParameters& contact) {
  // Gershgorin bound of the mass-normalised stiffness per contact: translations 2(kn + kt)/m,
  // rotations (2 + 2 + 2√2)·kt/m (I = m r²/2, lever r); at most 6 contacts per grain.
  const double per_contact =
      std::max(2.0 * (contact.kn + contact.kt), (4.0 + 2.0 * std::sqrt(2.0)) * contact.kt);
  return GearPredictorCorrector::kOmegaDtLimit / std::sqrt(6.0 * per_contact / contact.kn);
}

double time_step(const VolumeElement& ve, const ContactParameters& contact, double alpha) {
  return alpha * std::sqrt(ve.min_mass() / contact.kn);
}

VeResponse measure(VolumeElement& ve, const ContactParameters& contact) {
  ContactForces forces(ve, contact, 0.0);
  forces.compute(Eigen::Matrix2d::Zero(), 0.0);
  forces.store_contacts();
  VeResponse r;
  fill_statistics(r, ve, forces);
  r.converged = finite(r.cauchy);
  if (!r.converged) r.failure = "non-finite stress in the VE";
  return r;
}

VeResponse drive_to(VolumeElement& ve, const Eigen::Matrix2d& F, const ContactParameters& contact,
                    const DynamicsSettings& s, const StressControl* control) {
  const auto start = std::chrono::steady_clock::now();
  VeResponse r;
  const auto finish = [&](VeResponse out) {
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
  };
  if (!F.allFinite() || F.determinant() <= 0.0)
    return finish(failed(r, "the deformation gradient is not finite or has det F <= 0"));
  if (s.integrator == Integrator::gear && s.time_step_factor >= max_time_step_factor(contact))
    return finish(failed(r, "time_step_factor " + std::to_string(s.time_step_factor) +
                                " is at or beyond the Gear stability limit " +
                                std::to_string(max_time_step_factor(contact))));
  ContactForces forces(ve, contact, s.viscous_damping);
  forces.compute(Eigen::Matrix2d::Zero(), 0.0);
  const double dt_unit = time_step(ve, contact, 1.0);
  const double dt = s.time_step_factor * dt_unit;
  const CellRamp ramp(ve.cell, F * ve.reference_cell);
  const std::int64_t n_ramp =
      ramp_steps(ve, s, ramp.size(), 0.5 * forces.stress().trace(), dt, contact.kn);
  DemStepper stepper(ve, s, dt, dt_unit);
  Eigen::Matrix2d F_servo = ve.deformation_gradient();
  Eigen::Matrix2d window_stress = forces.stress();
  std::int64_t k = 0;
  for (; k < s.max_steps; ++k) {
    Eigen::Matrix2d H = ramp.at(std::min(1.0, static_cast<double>(k + 1) / n_ramp));
    if (control) {
      apply_servo(*control, forces.stress(), F_servo);
      Eigen::Matrix2d Fk = H * ve.reference_cell.inverse();
      for (int c = 0; c < 4; ++c)
        if (control->controlled[c]) Fk(c / 2, c % 2) = F_servo(c / 2, c % 2);
      H = Fk * ve.reference_cell;
    }
    stepper.step(ve, forces, H);
    if (!finite(forces.stress()) || !ve.cell.allFinite()) {
      r.dem_steps = k + 1;
      return finish(failed(r, "non-finite stress or cell during the DEM run (step " +
                                  std::to_string(k + 1) + ")"));
    }
    if (k + 1 < n_ramp || (k + 1 - n_ramp) % s.hold_window != 0) continue;
    const Eigen::Matrix2d& stress = forces.stress();
    const double scale = stress.norm();
    const double change = scale > 0.0 ? (stress - window_stress).norm() / scale : 0.0;
    window_stress = stress;
    if (k + 1 > n_ramp && change < s.stress_tolerance &&
        forces.unbalanced_force_ratio() < s.force_tolerance &&
        servo_settled(control, stress, s.stress_tolerance)) {
      ++k;
      r.converged = true;
      break;
    }
  }
  forces.store_contacts();
  if (s.integrator == Integrator::fire) {
    // FIRE's velocities are fictitious: the relaxed state is at rest.
    for (auto* v : {&ve.grains.vx, &ve.grains.vy, &ve.grains.ax, &ve.grains.ay, &ve.grains.bx,
                    &ve.grains.by, &ve.grains.omega, &ve.grains.alpha, &ve.grains.beta})
      std::fill(v->begin(), v->end(), 0.0);
  }
  fill_statistics(r, ve, forces);
  r.dem_steps = k;
  if (!r.converged)
    r.failure = "no equilibrium within max_steps = " + std::to_string(s.max_steps) +
                " DEM steps (ramp " + std::to_string(n_ramp) + ", unbalanced force ratio " +
                std::to_string(r.unbalanced_force_ratio) + ")";
  return finish(r);
}

}  // namespace csm::micro
