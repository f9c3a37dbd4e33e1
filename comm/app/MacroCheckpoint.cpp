#include "comm/app/MacroCheckpoint.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>

namespace csm::app {
namespace {

/// The real-valued columns of the curve, by name and member.
constexpr std::array<std::pair<const char*, double macro::CurveRow::*>, 7> kCurveReals{{
    {"curve_axial_strain", &macro::CurveRow::axial_strain},
    {"curve_q", &macro::CurveRow::q},
    {"curve_p", &macro::CurveRow::p},
    {"curve_sigma1", &macro::CurveRow::sigma1},
    {"curve_sigma3", &macro::CurveRow::sigma3},
    {"curve_volumetric_strain", &macro::CurveRow::volumetric_strain},
    {"curve_wall_s", &macro::CurveRow::wall_s},
}};
constexpr std::array<std::pair<const char*, int macro::CurveRow::*>, 2> kCurveInts{{
    {"curve_step", &macro::CurveRow::step},
    {"curve_newton_iterations", &macro::CurveRow::newton_iterations},
}};
constexpr std::array<std::pair<const char*, std::int64_t macro::CurveRow::*>, 2> kCurveCounts{{
    {"curve_dem_steps", &macro::CurveRow::dem_steps},
    {"curve_dem_evaluations", &macro::CurveRow::dem_evaluations},
}};

/// The equilibrium columns, which checkpoints written before csm measured equilibrium lack.
constexpr std::array<std::pair<const char*, double macro::CurveRow::*>, 1> kRatioColumn{{
    {"curve_residual_ratio", &macro::CurveRow::residual_ratio},
}};
constexpr std::array<std::pair<const char*, int macro::CurveRow::*>, 1> kEquilibriumColumn{{
    {"curve_equilibrium", &macro::CurveRow::equilibrium},
}};
/// The rupture passes, which checkpoints written before csm had them lack (read as 0).
constexpr std::array<std::pair<const char*, int macro::CurveRow::*>, 1> kPassesColumn{{
    {"curve_rupture_passes", &macro::CurveRow::rupture_passes},
}};
/// The stability indicator, which checkpoints written before csm had it lack (read as 0).
constexpr std::array<std::pair<const char*, int macro::CurveRow::*>, 1> kPivotsColumn{{
    {"curve_negative_pivots", &macro::CurveRow::negative_pivots},
}};

/// The implicit increment's counts, which checkpoints written before csm had it lack (read as 0).
constexpr std::array<std::pair<const char*, std::int64_t macro::CurveRow::*>, 3> kImplicitColumns{{
    {"curve_implicit_evaluations", &macro::CurveRow::implicit_evaluations},
    {"curve_implicit_iterations", &macro::CurveRow::implicit_iterations},
    {"curve_fallbacks", &macro::CurveRow::fallbacks},
}};
/// The explicit scheme's columns, in its checkpoints only.
constexpr std::array<std::pair<const char*, double macro::CurveRow::*>, 5> kDynamicsColumns{{
    {"curve_time", &macro::CurveRow::time},
    {"curve_kinetic_energy", &macro::CurveRow::kinetic_energy},
    {"curve_ve_kinetic_energy", &macro::CurveRow::ve_kinetic_energy},
    {"curve_external_work", &macro::CurveRow::external_work},
    {"curve_internal_work", &macro::CurveRow::internal_work},
}};

/// The mesh damping's work, which explicit checkpoints written before csm had it lack (read as
/// 0, as it was).
constexpr std::array<std::pair<const char*, double macro::CurveRow::*>, 1> kDampingColumn{{
    {"curve_damping_work", &macro::CurveRow::damping_work},
}};
/// The holds of settled rows, which explicit checkpoints written before csm had them lack (read
/// as 0, as they were).
constexpr std::array<std::pair<const char*, std::int64_t macro::CurveRow::*>, 1> kSettleColumn{{
    {"curve_settle_steps", &macro::CurveRow::settle_steps},
}};

/// The explicit scheme's state (macro::DynamicState): its vectors and scalars; the damping's
/// force only where the run is damped.
void store_dynamics(comm::MacroSection& s, const macro::DynamicState& d) {
  s.reals["dynamics_velocities"] = d.velocities;
  s.reals["dynamics_accelerations"] = d.accelerations;
  s.reals["dynamics_internal_force"] = d.internal_force;
  s.reals["dynamics_boundary_force"] = d.boundary_force;
  s.reals["dynamics_scalars"] = {d.time,          d.time_step,     d.density,
                                 d.external_work, d.internal_work, d.next_output};
  s.ints["dynamics_macro_steps"] = {d.macro_steps};
  s.reals["dynamics_damping_work"] = {d.damping_work};
  if (!d.damping_force.empty()) s.reals["dynamics_damping_force"] = d.damping_force;
}

/// The avalanches, which checkpoints written before csm had them lack (read as 0).
constexpr std::array<std::pair<const char*, std::int64_t macro::CurveRow::*>, 1> kAvalancheColumn{{
    {"curve_avalanches", &macro::CurveRow::avalanches},
}};

template <class T>
const std::vector<T>& require(const std::map<std::string, std::vector<T>>& arrays,
                              const std::string& name, std::size_t size) {
  const auto found = arrays.find(name);
  if (found == arrays.end())
    throw comm::CheckpointError("checkpoint: the macro section has no array '" + name + "'");
  if (size != 0 && found->second.size() != size)
    throw comm::CheckpointError("checkpoint: the macro array '" + name + "' has " +
                                std::to_string(found->second.size()) + " values, expected " +
                                std::to_string(size));
  return found->second;
}

/// Appends one array per curve column to `arrays`.
template <class T, class Columns>
void store_columns(std::map<std::string, std::vector<T>>& arrays, const Columns& columns,
                   const std::vector<macro::CurveRow>& curve) {
  for (const auto& [name, member] : columns) {
    auto& column = arrays[name];
    for (const macro::CurveRow& row : curve) column.push_back(static_cast<T>(row.*member));
  }
}

/// Fills the curve columns from `arrays`, each of which must hold a value per row.
template <class T, class Columns>
void load_columns(const std::map<std::string, std::vector<T>>& arrays, const Columns& columns,
                  std::vector<macro::CurveRow>& curve) {
  for (const auto& [name, member] : columns) {
    const auto& column = require(arrays, name, curve.size());
    using Member = std::remove_reference_t<decltype(curve.front().*member)>;
    for (std::size_t r = 0; r < curve.size(); ++r)
      curve[r].*member = static_cast<Member>(column[r]);
  }
}

}  // namespace

comm::MacroSection to_macro_section(const macro::MacroState& state) {
  comm::MacroSection s;
  s.reals["displacements"] = state.displacements;
  s.reals["previous_displacements"] = state.previous_displacements;
  s.reals["load"] = {state.axial_strain, state.increment};
  s.reals["path"] = {state.control_increment};
  s.ints["step"] = {state.step};
  store_columns(s.reals, kCurveReals, state.curve);
  store_columns(s.ints, kCurveInts, state.curve);
  store_columns(s.ints, kCurveCounts, state.curve);
  store_columns(s.reals, kRatioColumn, state.curve);
  store_columns(s.ints, kEquilibriumColumn, state.curve);
  store_columns(s.ints, kPassesColumn, state.curve);
  store_columns(s.ints, kPivotsColumn, state.curve);
  store_columns(s.ints, kImplicitColumns, state.curve);
  store_columns(s.ints, kAvalancheColumn, state.curve);
  if (state.dynamics.started()) {
    store_columns(s.reals, kDynamicsColumns, state.curve);
    store_columns(s.reals, kDampingColumn, state.curve);
    store_columns(s.ints, kSettleColumn, state.curve);
    store_dynamics(s, state.dynamics);
  }
  return s;
}

macro::MacroState from_macro_section(const comm::MacroSection& section, std::string* warning) {
  macro::MacroState state;
  state.displacements = require(section.reals, "displacements", 0);
  state.previous_displacements = require(section.reals, "previous_displacements", 0);
  const auto& load = require(section.reals, "load", 2);
  state.axial_strain = load[0];
  state.increment = load[1];
  // Checkpoints written before path following lack it: the next controlled step then takes
  // the last step's change of the measure.
  if (section.reals.count("path") != 0)
    state.control_increment = require(section.reals, "path", 1)[0];
  state.step = static_cast<int>(require(section.ints, "step", 1)[0]);
  const std::size_t rows = require(section.ints, "curve_step", 0).size();
  state.curve.resize(rows);
  load_columns(section.reals, kCurveReals, state.curve);
  load_columns(section.ints, kCurveInts, state.curve);
  load_columns(section.ints, kCurveCounts, state.curve);
  if (section.reals.count(kRatioColumn[0].first) != 0) {
    load_columns(section.reals, kRatioColumn, state.curve);
    load_columns(section.ints, kEquilibriumColumn, state.curve);
  } else {
    for (macro::CurveRow& row : state.curve) row.residual_ratio = std::nan("");
    if (warning != nullptr && rows > 0)
      *warning = "the checkpoint's " + std::to_string(rows) +
                 " curve rows predate the equilibrium test: their residual_ratio is nan and "
                 "equilibrium 0 in curve.csv";
  }
  if (section.ints.count(kPassesColumn[0].first) != 0)
    load_columns(section.ints, kPassesColumn, state.curve);
  if (section.ints.count(kPivotsColumn[0].first) != 0)
    load_columns(section.ints, kPivotsColumn, state.curve);
  if (section.ints.count(kImplicitColumns[0].first) != 0)
    load_columns(section.ints, kImplicitColumns, state.curve);
  if (section.ints.count(kAvalancheColumn[0].first) != 0)
    load_columns(section.ints, kAvalancheColumn, state.curve);
  if (section.reals.count("dynamics_scalars") != 0) {
    load_columns(section.reals, kDynamicsColumns, state.curve);
    const std::size_t n = state.displacements.size();
    macro::DynamicState& d = state.dynamics;
    d.velocities = require(section.reals, "dynamics_velocities", n);
    d.accelerations = require(section.reals, "dynamics_accelerations", n);
    d.internal_force = require(section.reals, "dynamics_internal_force", n);
    d.boundary_force = require(section.reals, "dynamics_boundary_force", n);
    const auto& scalars = require(section.reals, "dynamics_scalars", 6);
    d.time = scalars[0];
    d.time_step = scalars[1];
    d.density = scalars[2];
    d.external_work = scalars[3];
    d.internal_work = scalars[4];
    d.next_output = scalars[5];
    d.macro_steps = require(section.ints, "dynamics_macro_steps", 1)[0];
    if (section.reals.count(kDampingColumn[0].first) != 0) {
      load_columns(section.reals, kDampingColumn, state.curve);
      d.damping_work = require(section.reals, "dynamics_damping_work", 1)[0];
    }
    if (section.ints.count(kSettleColumn[0].first) != 0)
      load_columns(section.ints, kSettleColumn, state.curve);
    if (section.reals.count("dynamics_damping_force") != 0)
      d.damping_force = require(section.reals, "dynamics_damping_force", n);
  }
  if (rows != static_cast<std::size_t>(state.step))
    throw comm::CheckpointError("checkpoint: " + std::to_string(rows) + " curve rows for " +
                                std::to_string(state.step) + " converged steps");
  return state;
}

}  // namespace csm::app
