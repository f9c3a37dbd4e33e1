#pragma once
/// The scene schema: the one declaration of every key, its range and whether it is required.
///
/// Each parameter struct of Scene.hpp has a `declare(keys, params)` that names its keys in file
/// order. `keys` is a visitor (the reader, the writer, the key lister of config/), called as
/// `keys(name, field, range, presence)` for a value and `keys.section(name, params)` for a nested
/// map, so reading, writing and listing can never disagree about the schema.
#include "config/Scene.hpp"

#include <limits>

namespace csm::config {

/// The allowed interval of a numeric key; each end open or closed, infinite ends allowed.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  [[nodiscard]] bool contains(double x) const {
    return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
};

constexpr double kInf = std::numeric_limits<double>::infinity();
/// (0, ∞)
constexpr Range positive() { return {0.0, kInf, true, false}; }
/// [lo, ∞)
constexpr Range at_least(double lo) { return {lo, kInf, false, false}; }
/// [lo, hi]
constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
/// (lo, hi]
constexpr Range open_closed(double lo, double hi) { return {lo, hi, true, false}; }
/// [lo, hi)
constexpr Range closed_open(double lo, double hi) { return {lo, hi, false, true}; }
/// (lo, hi)
constexpr Range open(double lo, double hi) { return {lo, hi, true, true}; }
/// Any value (strings, flags, choices).
constexpr Range any() { return {}; }

/// Whether a key may be left out of a scene file.
enum class Presence { optional, required };
constexpr Presence kRequired = Presence::required;
constexpr Presence kOptional = Presence::optional;

template <class Keys>
void declare(Keys& k, SpecimenParams& p) {
  k("width", p.width, positive(), kRequired);
  k("height", p.height, positive(), kRequired);
  k("nx", p.nx, at_least(1), kRequired);
  k("ny", p.ny, at_least(1), kRequired);
}

template <class Keys>
void declare(Keys& k, LoadingParams& p) {
  k("test", p.test, any(), kRequired);
  k("confining_pressure", p.confining_pressure, positive(), kRequired);
  k("final_axial_strain", p.final_axial_strain, open_closed(0.0, 0.5), kRequired);
  k("platen", p.platen, any(), kOptional);
  k("inertial_number", p.inertial_number, closed(0.0, 0.1), kOptional);
  k("axial_strain_rate", p.axial_strain_rate, at_least(0.0), kOptional);
  k("rate_ramp_strain", p.rate_ramp_strain, closed(0.0, 0.1), kOptional);
}

template <class Keys>
void declare(Keys& k, LocalisationParams& p) {
  k("trigger", p.trigger, any(), kOptional);
  k("element", p.element, at_least(0), kOptional);
  k("block", p.block, at_least(1), kOptional);
  k("bond_strength_factor", p.bond_strength_factor, open_closed(0.0, 1.0), kOptional);
}

template <class Keys>
void declare(Keys& k, GrainsParams& p) {
  k("count", p.count, closed(2, 100000), kOptional);
  k("mean_radius", p.mean_radius, positive(), kOptional);
  k("radius_spread", p.radius_spread, closed_open(0.0, 1.0), kOptional);
  k("density", p.density, positive(), kOptional);
  k("seed", p.seed, at_least(0), kOptional);
}

template <class Keys>
void declare(Keys& k, PreparationParams& p) {
  k("pressure", p.pressure, positive(), kOptional);
  k("target_coordination", p.target_coordination, open_closed(0.0, 6.0), kOptional);
  k("coordination_tolerance", p.coordination_tolerance, open_closed(0.0, 1.0), kOptional);
  k("compaction_friction", p.compaction_friction, closed(0.0, 2.0), kOptional);
  k("adjust_friction", p.adjust_friction, any(), kOptional);
  k("initial_solid_fraction", p.initial_solid_fraction, open_closed(0.0, 0.8), kOptional);
  k("cache", p.cache, any(), kOptional);
}

template <class Keys>
void declare(Keys& k, ContactParams& p) {
  k("stiffness_level", p.stiffness_level, positive(), kOptional);
  k("stiffness_ratio", p.stiffness_ratio, positive(), kOptional);
  k("friction", p.friction, closed(0.0, 10.0), kOptional);
  k("normal_strength", p.normal_strength, positive(), kOptional);
  k("shear_strength", p.shear_strength, positive(), kOptional);
  k("rolling_lever", p.rolling_lever, closed(0.0, 10.0), kOptional);
  k("rupture_exponent", p.rupture_exponent, closed(1.0, 10.0), kOptional);
}

template <class Keys>
void declare(Keys& k, DemParams& p) {
  k("integrator", p.integrator, any(), kOptional);
  k("time_step_factor", p.time_step_factor, open_closed(0.0, 1.0), kOptional);
  k("local_damping", p.local_damping, closed_open(0.0, 1.0), kOptional);
  k("viscous_damping", p.viscous_damping, closed(0.0, 1.0), kOptional);
  k("inertial_number", p.inertial_number, open_closed(0.0, 0.1), kOptional);
  k("min_steps_per_increment", p.min_steps_per_increment, at_least(1), kOptional);
  k("hold_window", p.hold_window, at_least(1), kOptional);
  k("stress_tolerance", p.stress_tolerance, open(0.0, 1.0), kOptional);
  k("force_tolerance", p.force_tolerance, open(0.0, 1.0), kOptional);
  k("max_steps", p.max_steps, at_least(1), kOptional);
  k("trial_start", p.trial_start, any(), kOptional);
  k("solver", p.solver, any(), kOptional);
  k("implicit_max_iterations", p.implicit_max_iterations, at_least(1), kOptional);
  k("implicit_substep", p.implicit_substep, open_closed(0.0, 0.1), kOptional);
  k("avalanche_windows", p.avalanche_windows, at_least(0), kOptional);
}

template <class Keys>
void declare(Keys& k, TangentParams& p) {
  k("kind", p.kind, any(), kOptional);
  k("scheme", p.scheme, any(), kOptional);
  k("perturbation", p.perturbation, open(0.0, 0.1), kOptional);
  k("reuse_while_status_holds", p.reuse_while_status_holds, any(), kOptional);
}

template <class Keys>
void declare(Keys& k, SolverParams& p) {
  k("initial_increment", p.initial_increment, open_closed(0.0, 0.1), kOptional);
  k("min_increment", p.min_increment, open_closed(0.0, 0.1), kOptional);
  k("max_increment", p.max_increment, open_closed(0.0, 0.1), kOptional);
  k("growth_factor", p.growth_factor, closed(1.0, 10.0), kOptional);
  k("cut_factor", p.cut_factor, open(0.0, 1.0), kOptional);
  k("easy_iterations", p.easy_iterations, at_least(1), kOptional);
  k("max_iterations", p.max_iterations, at_least(1), kOptional);
  k("tangent_every", p.tangent_every, at_least(0), kOptional);
  k("residual_rtol", p.residual_rtol, open(0.0, 1.0), kOptional);
  k("residual_atol", p.residual_atol, positive(), kOptional);
  k("correction_rtol", p.correction_rtol, closed_open(0.0, 1.0), kOptional);
  k("correction_reference", p.correction_reference, any(), kOptional);
  k("acceptance", p.acceptance, any(), kOptional);
  k("max_rupture_passes", p.max_rupture_passes, at_least(0), kOptional);
  k("rupture_overshoot", p.rupture_overshoot, at_least(0.0), kOptional);
  k("overshoot_at_iterates", p.overshoot_at_iterates, any(), kOptional);
  k("stagnation_window", p.stagnation_window, at_least(0), kOptional);
  k("line_search", p.line_search, any(), kOptional);
  k("predictor", p.predictor, any(), kOptional);
  k("scheme", p.scheme, any(), kOptional);
  k("time_step_safety", p.time_step_safety, open_closed(0.0, 1.0), kOptional);
  k("time_step", p.time_step, at_least(0.0), kOptional);
  k("local_damping", p.local_damping, closed_open(0.0, 1.0), kOptional);
  k("mesh_mass_scale", p.mesh_mass_scale, positive(), kOptional);
  k("settle_rows", p.settle_rows, any(), kOptional);
  k("settle_damping", p.settle_damping, closed_open(0.0, 1.0), kOptional);
  k("settle_window", p.settle_window, at_least(1), kOptional);
  k("settle_max_steps", p.settle_max_steps, at_least(1), kOptional);
}

template <class Keys>
void declare(Keys& k, PathParams& p) {
  k("control", p.control, any(), kOptional);
  k("gauge_bottom", p.gauge_bottom, at_least(0.0), kOptional);
  k("gauge_top", p.gauge_top, at_least(0.0), kOptional);
  k("min_increment", p.min_increment, open_closed(0.0, 0.1), kOptional);
  k("max_increment", p.max_increment, open_closed(0.0, 0.1), kOptional);
}

template <class Keys>
void declare(Keys& k, ParallelParams& p) {
  k("rebalance_threshold", p.rebalance_threshold, closed(1.0, 100.0), kOptional);
  k("watchdog_s", p.watchdog_s, positive(), kOptional);
}

template <class Keys>
void declare(Keys& k, OutputParams& p) {
  k("fields_every", p.fields_every, at_least(0), kOptional);
  k("vtk", p.vtk, any(), kOptional);
  k("strain_interval", p.strain_interval, open_closed(0.0, 0.1), kOptional);
}

template <class Keys>
void declare(Keys& k, CheckpointParams& p) {
  k("every", p.every, at_least(0), kOptional);
}

/// The whole file: the name, then one section per concern.
template <class Keys>
void declare(Keys& k, Scene& s) {
  k("name", s.name, any(), kOptional);
  k.section("specimen", s.specimen);
  k.section("loading", s.loading);
  k.section("localisation", s.localisation);
  k.section("grains", s.grains);
  k.section("preparation", s.preparation);
  k.section("contact", s.contact);
  k.section("dem", s.dem);
  k.section("tangent", s.tangent);
  k.section("solver", s.solver);
  k.section("path", s.path);
  k.section("parallel", s.parallel);
  k.section("output", s.output);
  k.section("checkpoint", s.checkpoint);
}

}  // namespace csm::config
