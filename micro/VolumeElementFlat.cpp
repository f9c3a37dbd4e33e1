// flatten/unflatten of VolumeElement: the column set of FlatState format version 1.
#include "micro/FlatColumns.hpp"
#include "micro/Require.hpp"
#include "micro/RestoredState.hpp"
#include "micro/VolumeElement.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <string>

namespace csm::micro {
namespace {

/// A column of doubles of the grain table and the array of the VE it binds to.
template <class Ve>
auto grain_columns(Ve& ve) {
  auto& g = ve.grains;
  return std::array{
      std::pair{"radius", &g.radius}, std::pair{"sx", &g.sx},       std::pair{"sy", &g.sy},
      std::pair{"vx", &g.vx},         std::pair{"vy", &g.vy},       std::pair{"ax", &g.ax},
      std::pair{"ay", &g.ay},         std::pair{"bx", &g.bx},       std::pair{"by", &g.by},
      std::pair{"theta", &g.theta},   std::pair{"omega", &g.omega}, std::pair{"alpha", &g.alpha},
      std::pair{"beta", &g.beta}};
}

/// The one-row table `ve`: cell, reference cell, density, time.
template <class Ve>
auto ve_real_fields(Ve& ve) {
  return std::array{std::pair{"H11", &ve.cell(0, 0)},
                    std::pair{"H12", &ve.cell(0, 1)},
                    std::pair{"H21", &ve.cell(1, 0)},
                    std::pair{"H22", &ve.cell(1, 1)},
                    std::pair{"H0_11", &ve.reference_cell(0, 0)},
                    std::pair{"H0_12", &ve.reference_cell(0, 1)},
                    std::pair{"H0_21", &ve.reference_cell(1, 0)},
                    std::pair{"H0_22", &ve.reference_cell(1, 1)},
                    std::pair{"density", &ve.density},
                    std::pair{"time", &ve.time}};
}

std::size_t row_count(const FlatState& flat, StateTable table, const char* name) {
  return find_column(flat.reals, table, name, kAnyRows).size();
}

}  // namespace

FlatState VolumeElement::flatten() const {
  FlatState flat;
  for (auto [name, value] : ve_real_fields(*this))
    flat.reals.push_back({StateTable::ve, name, {*value}});
  flat.ints.push_back({StateTable::ve, "steps", {steps}});
  flat.ints.push_back({StateTable::ve, "broken_bonds", {broken_bonds}});
  for (auto [name, column] : grain_columns(*this))
    flat.reals.push_back({StateTable::grain, name, *column});
  flat.ints.push_back({StateTable::contact, "i", {contacts.i.begin(), contacts.i.end()}});
  flat.ints.push_back({StateTable::contact, "j", {contacts.j.begin(), contacts.j.end()}});
  flat.ints.push_back(
      {StateTable::contact, "bonded", {contacts.bonded.begin(), contacts.bonded.end()}});
  flat.reals.push_back({StateTable::contact, "ft", contacts.ft});
  flat.reals.push_back({StateTable::contact, "moment", contacts.moment});
  return flat;
}

VolumeElement VolumeElement::unflatten(const FlatState& flat) {
  VolumeElement ve;
  for (auto [name, value] : ve_real_fields(ve))
    *value = find_column(flat.reals, StateTable::ve, name, 1).front();
  ve.steps = find_column(flat.ints, StateTable::ve, "steps", 1).front();
  ve.broken_bonds = find_column(flat.ints, StateTable::ve, "broken_bonds", 1).front();
  const std::size_t n = row_count(flat, StateTable::grain, "radius");
  for (auto [name, column] : grain_columns(ve))
    *column = find_column(flat.reals, StateTable::grain, name, n);
  const std::size_t m = row_count(flat, StateTable::contact, "ft");
  const auto& ci = find_column(flat.ints, StateTable::contact, "i", m);
  const auto& cj = find_column(flat.ints, StateTable::contact, "j", m);
  const auto& bonded = find_column(flat.ints, StateTable::contact, "bonded", m);
  const auto& ft = find_column(flat.reals, StateTable::contact, "ft", m);
  const auto& moment = find_column(flat.reals, StateTable::contact, "moment", m);
  for (std::size_t c = 0; c < m; ++c) {
    require(ci[c] >= 0 && cj[c] >= 0 && ci[c] < static_cast<std::int64_t>(n) &&
                cj[c] < static_cast<std::int64_t>(n),
            "VolumeElement::unflatten: contact " + std::to_string(c) +
                " refers to a grain outside 0.." + std::to_string(n));
    require(bonded[c] == 0 || bonded[c] == 1,
            "VolumeElement::unflatten: contact 'bonded' must be 0 or 1");
    ve.contacts.push_back(static_cast<std::int32_t>(ci[c]), static_cast<std::int32_t>(cj[c]),
                          bonded[c] == 1, ft[c], moment[c]);
  }
  ve.check_consistency();
  check_restored_state(ve);
  return ve;
}

}  // namespace csm::micro
