#include "comm/app/SceneModels.hpp"

#include <array>
#include <cmath>

namespace csm::app {

macro::BiaxialSettings biaxial_settings(const config::Scene& scene) {
  macro::BiaxialSettings s;
  s.width = scene.specimen.width;
  s.height = scene.specimen.height;
  s.nx = scene.specimen.nx;
  s.ny = scene.specimen.ny;
  s.loading = scene.loading.test == config::LoadingTest::compression
                  ? macro::BiaxialLoading::compression
                  : macro::BiaxialLoading::extension;
  s.confining_pressure = scene.loading.confining_pressure;
  s.final_axial_strain = scene.loading.final_axial_strain;
  s.platen = scene.loading.platen == config::Platen::smooth ? macro::PlatenFriction::smooth
                                                            : macro::PlatenFriction::rough;
  return s;
}

macro::LoadStepping load_stepping(const config::Scene& scene) {
  const config::SolverParams& p = scene.solver;
  macro::LoadStepping s;
  s.initial_increment = p.initial_increment;
  s.min_increment = p.min_increment;
  s.max_increment = p.max_increment;
  s.growth_factor = p.growth_factor;
  s.cut_factor = p.cut_factor;
  s.easy_iterations = p.easy_iterations;
  s.max_iterations = p.max_iterations;
  s.tangent_every = p.tangent_every;
  s.residual_rtol = p.residual_rtol;
  s.residual_atol = p.residual_atol;
  s.correction_rtol = p.correction_rtol;
  s.line_search = macro::line_search_from_name(std::string(config::name_of(p.line_search)));
  s.correction_reference =
      macro::correction_reference_from_name(std::string(config::name_of(p.correction_reference)));
  s.acceptance = macro::acceptance_from_name(std::string(config::name_of(p.acceptance)));
  s.max_rupture_passes = p.max_rupture_passes;
  s.rupture_overshoot = p.rupture_overshoot;
  s.overshoot_at_iterates = p.overshoot_at_iterates;
  s.stagnation_window = p.stagnation_window;
  s.path_dependent_trials = scene.dem.trial_start == config::TrialStart::last_trial;
  s.predictor = macro::predictor_from_name(std::string(config::name_of(p.predictor)));
  return s;
}

macro::PathFollowing path_following(const config::Scene& scene) {
  const config::PathParams& p = scene.path;
  macro::PathFollowing s;
  s.control = macro::path_control_from_name(std::string(config::name_of(p.control)));
  s.gauge_bottom = p.gauge_bottom;
  s.gauge_top = p.gauge_top;
  s.min_increment = p.min_increment;
  s.max_increment = p.max_increment;
  return s;
}

micro::ContactParameters contact_parameters(const config::Scene& scene,
                                            double bond_strength_factor) {
  const config::ContactParams& c = scene.contact;
  micro::ContactParameters law = micro::ContactParameters::from_dimensionless(
      c.stiffness_level, c.stiffness_ratio, c.friction, c.normal_strength, c.shear_strength,
      c.rolling_lever, c.rupture_exponent, scene.preparation.pressure, scene.grains.mean_radius);
  law.fnc *= bond_strength_factor;
  law.ftc *= bond_strength_factor;
  law.Mc *= bond_strength_factor;
  return law;
}

micro::DynamicsSettings dynamics_settings(const config::Scene& scene) {
  const config::DemParams& d = scene.dem;
  micro::DynamicsSettings s;
  s.integrator =
      d.integrator == config::Integrator::gear ? micro::Integrator::gear : micro::Integrator::fire;
  s.time_step_factor = d.time_step_factor;
  s.local_damping = d.local_damping;
  s.viscous_damping = d.viscous_damping;
  s.inertial_number = d.inertial_number;
  s.min_steps_per_increment = d.min_steps_per_increment;
  s.hold_window = d.hold_window;
  s.stress_tolerance = d.stress_tolerance;
  s.force_tolerance = d.force_tolerance;
  s.max_steps = d.max_steps;
  // In config::TrialStart's order (kTrialStartNames).
  constexpr std::array<micro::TrialStart, 3> kTrialStarts{
      micro::TrialStart::committed, micro::TrialStart::last_trial, micro::TrialStart::predicted};
  s.trial_start = kTrialStarts[static_cast<std::size_t>(d.trial_start)];
  s.hold_ruptures = scene.solver.max_rupture_passes > 0;
  switch (d.solver) {
    case config::DemSolver::dynamic:
      s.solver = micro::VeSolver::dynamic;
      break;
    case config::DemSolver::implicit:
      s.solver = micro::VeSolver::implicit;
      break;
    case config::DemSolver::automatic:
      s.solver = micro::VeSolver::automatic;
      break;
  }
  s.implicit_max_iterations = d.implicit_max_iterations;
  s.avalanche_windows = d.avalanche_windows;
  s.implicit_substep = d.implicit_substep;
  return s;
}

micro::TangentSettings tangent_settings(const config::Scene& scene) {
  micro::TangentSettings s;
  switch (scene.tangent.kind) {
    case config::TangentKind::numerical:
      s.kind = micro::TangentKind::numerical;
      break;
    case config::TangentKind::contact:
      s.kind = micro::TangentKind::contact;
      break;
    case config::TangentKind::condensed:
      s.kind = micro::TangentKind::condensed;
      break;
  }
  s.scheme = scene.tangent.scheme == config::DifferenceScheme::forward
                 ? micro::DifferenceScheme::forward
                 : micro::DifferenceScheme::central;
  s.perturbation = scene.tangent.perturbation;
  s.reuse_while_status_holds = scene.tangent.reuse_while_status_holds;
  // The explicit scheme asks for a tangent once, for its stable step: the stiffness of a fast
  // deformation, which the grains cannot follow by relaxing, is the affine contact one.
  if (scene.solver.scheme == config::MacroScheme::explicit_dynamics)
    s.kind = micro::TangentKind::contact;
  return s;
}

macro::ExplicitSettings explicit_settings(const config::Scene& scene) {
  macro::ExplicitSettings s;
  const config::LoadingParams& l = scene.loading;
  // I = ε̇·⟨a⟩·√(ρ/σ3): the grains' inertial number under the specimen's mean rate.
  s.strain_rate =
      l.axial_strain_rate > 0.0
          ? l.axial_strain_rate
          : l.inertial_number /
                (scene.grains.mean_radius * std::sqrt(scene.grains.density / l.confining_pressure));
  s.ramp_strain = l.rate_ramp_strain;
  s.safety = scene.solver.time_step_safety;
  s.time_step = scene.solver.time_step;
  s.local_damping = scene.solver.local_damping;
  s.mesh_mass_scale = scene.solver.mesh_mass_scale;
  s.settle_rows = scene.solver.settle_rows;
  s.settle_damping = scene.solver.settle_damping;
  s.settle_window = scene.solver.settle_window;
  s.settle_max_steps = scene.solver.settle_max_steps;
  s.output_interval = scene.output.strain_interval;
  s.solid_density = scene.grains.density;
  s.equilibrium_ratio = scene.solver.residual_rtol;
  return s;
}

micro::PackingSettings packing_settings(const config::Scene& scene) {
  micro::PackingSettings s;
  s.count = scene.grains.count;
  s.mean_radius = scene.grains.mean_radius;
  s.radius_spread = scene.grains.radius_spread;
  s.density = scene.grains.density;
  s.seed = static_cast<std::uint64_t>(scene.grains.seed);
  return s;
}

micro::PreparationSettings preparation_settings(const config::Scene& scene) {
  const config::PreparationParams& p = scene.preparation;
  micro::PreparationSettings s;
  s.pressure = p.pressure;
  s.target_coordination = p.target_coordination;
  s.coordination_tolerance = p.coordination_tolerance;
  s.compaction_friction = p.compaction_friction;
  s.adjust_friction = p.adjust_friction;
  s.initial_solid_fraction = p.initial_solid_fraction;
  return s;
}

comm::FarmSettings farm_settings(const config::Scene& scene) {
  comm::FarmSettings s;
  s.rebalance_threshold = scene.parallel.rebalance_threshold;
  s.watchdog_s = scene.parallel.watchdog_s;
  return s;
}

}  // namespace csm::app
