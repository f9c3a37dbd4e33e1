#include "micro/Settings.hpp"

#include "micro/Require.hpp"

namespace csm::micro {

void DynamicsSettings::validate() const {
  require_positive(time_step_factor, "dynamics time_step_factor");
  require(local_damping >= 0.0 && local_damping < 1.0,
          "dynamics local_damping must lie in [0, 1), got " + std::to_string(local_damping));
  require_non_negative(viscous_damping, "dynamics viscous_damping");
  require_positive(inertial_number, "dynamics inertial_number");
  require(min_steps_per_increment >= 1, "dynamics min_steps_per_increment must be >= 1");
  require(hold_window >= 1, "dynamics hold_window must be >= 1");
  require_positive(stress_tolerance, "dynamics stress_tolerance");
  require_positive(force_tolerance, "dynamics force_tolerance");
  require(max_steps >= 1, "dynamics max_steps must be >= 1");
  require(implicit_max_iterations >= 1, "dynamics implicit_max_iterations must be >= 1");
  require(avalanche_windows >= 0, "dynamics avalanche_windows must be >= 0");
  require_positive(implicit_substep, "dynamics implicit_substep");
}

void TangentSettings::validate() const { require_positive(perturbation, "tangent perturbation"); }

void PackingSettings::validate() const {
  require(count >= 2, "packing count must be >= 2, got " + std::to_string(count));
  require_positive(mean_radius, "packing mean_radius");
  require(radius_spread >= 0.0 && radius_spread < 1.0,
          "packing radius_spread must lie in [0, 1), got " + std::to_string(radius_spread));
  require_positive(density, "packing density");
}

void PreparationSettings::validate() const {
  require_positive(pressure, "preparation pressure");
  require_positive(target_coordination, "preparation target_coordination");
  require_positive(coordination_tolerance, "preparation coordination_tolerance");
  require_non_negative(compaction_friction, "preparation compaction_friction");
  require(initial_solid_fraction > 0.0 && initial_solid_fraction < 0.7,
          "preparation initial_solid_fraction must lie in (0, 0.7), got " +
              std::to_string(initial_solid_fraction));
}

}  // namespace csm::micro
