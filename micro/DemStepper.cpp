#include "micro/DemStepper.hpp"

#include <Eigen/LU>

#include <algorithm>

namespace csm::micro {
namespace {

/// FIRE's largest fictitious step, in units of √(m_min/kn): below the semi-implicit Euler limit
/// ω·dt < 2 of the stiffest mode bounded as for Gear.
constexpr double kFireMaxStepFactor = 0.15;

}  // namespace

DemStepper::DemStepper(const VolumeElement& ve, const DynamicsSettings& s, double dt,
                       double dt_unit) {
  // FIRE starts at the Gear step cut to its own largest step: a time_step_factor above it would
  // make the first steps unstable and break bonds before FIRE's step control reacts.
  const double fire_max = kFireMaxStepFactor * dt_unit;
  if (s.integrator == Integrator::gear)
    gear_.emplace(ve, dt, s.local_damping);
  else
    fire_.emplace(ve, std::min(dt, fire_max), fire_max);
}

void DemStepper::step(VolumeElement& ve, ContactForces& forces, const Eigen::Matrix2d& H_new) {
  const double dt = gear_ ? gear_->dt() : fire_->dt();
  const Eigen::Matrix2d L = (H_new - ve.cell) * (0.5 * (H_new + ve.cell)).inverse() / dt;
  if (gear_) {
    gear_->predict(ve.grains);
    ve.cell = H_new;
    forces.compute(L, dt);
    gear_->correct(ve.grains, ve.cell, forces.fx(), forces.fy(), forces.torque());
  } else {
    fire_->move(ve.grains);
    ve.cell = H_new;
    forces.compute(L, dt);
    fire_->accelerate(ve.grains, ve.cell, forces.fx(), forces.fy(), forces.torque());
  }
  ve.time += dt;
  ++ve.steps;
}

}  // namespace csm::micro
