#include "comm/app/MacroCheckpoint.hpp"

#include <array>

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

}  // namespace

comm::MacroSection to_macro_section(const macro::MacroState& state) {
  comm::MacroSection s;
  s.reals["displacements"] = state.displacements;
  s.reals["previous_displacements"] = state.previous_displacements;
  s.reals["load"] = {state.axial_strain, state.increment};
  s.ints["step"] = {state.step};
  for (const auto& [name, member] : kCurveReals) {
    auto& column = s.reals[name];
    for (const macro::CurveRow& row : state.curve) column.push_back(row.*member);
  }
  for (const auto& [name, member] : kCurveInts) {
    auto& column = s.ints[name];
    for (const macro::CurveRow& row : state.curve) column.push_back(row.*member);
  }
  return s;
}

macro::MacroState from_macro_section(const comm::MacroSection& section) {
  macro::MacroState state;
  state.displacements = require(section.reals, "displacements", 0);
  state.previous_displacements = require(section.reals, "previous_displacements", 0);
  const auto& load = require(section.reals, "load", 2);
  state.axial_strain = load[0];
  state.increment = load[1];
  state.step = static_cast<int>(require(section.ints, "step", 1)[0]);
  const std::size_t rows = require(section.ints, "curve_step", 0).size();
  state.curve.resize(rows);
  for (const auto& [name, member] : kCurveReals) {
    const auto& column = require(section.reals, name, rows);
    for (std::size_t r = 0; r < rows; ++r) state.curve[r].*member = column[r];
  }
  for (const auto& [name, member] : kCurveInts) {
    const auto& column = require(section.ints, name, rows);
    for (std::size_t r = 0; r < rows; ++r) state.curve[r].*member = static_cast<int>(column[r]);
  }
  if (rows != static_cast<std::size_t>(state.step))
    throw comm::CheckpointError("checkpoint: " + std::to_string(rows) + " curve rows for " +
                                std::to_string(state.step) + " converged steps");
  return state;
}

}  // namespace csm::app
