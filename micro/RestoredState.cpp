#include "micro/RestoredState.hpp"

#include "micro/NeighbourList.hpp"
#include "micro/Require.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace csm::micro {
namespace {

void require_finite(double value, const std::string& what) {
  require(std::isfinite(value), "unflatten: " + what + " is " + std::to_string(value));
}

void check_numbers(const VolumeElement& ve) {
  for (int k = 0; k < 4; ++k) {
    require_finite(ve.cell(k / 2, k % 2),
                   "the cell matrix H" + std::to_string(11 + 10 * (k / 2) + k % 2));
    require_finite(ve.reference_cell(k / 2, k % 2), "the reference cell matrix");
  }
  require(ve.reference_cell.determinant() > 0.0,
          "unflatten: the reference cell must have a positive determinant");
  require(std::isfinite(ve.density) && ve.density > 0.0, "unflatten: the density must be > 0");
  require_finite(ve.time, "the time");
  const GrainArrays& g = ve.grains;
  const std::pair<const char*, const std::vector<double>*> columns[] = {
      {"radius", &g.radius}, {"sx", &g.sx},       {"sy", &g.sy},       {"vx", &g.vx},
      {"vy", &g.vy},         {"ax", &g.ax},       {"ay", &g.ay},       {"bx", &g.bx},
      {"by", &g.by},         {"theta", &g.theta}, {"omega", &g.omega}, {"alpha", &g.alpha},
      {"beta", &g.beta}};
  for (const auto& [name, column] : columns)
    for (std::size_t k = 0; k < column->size(); ++k)
      require_finite((*column)[k], std::string("grain ") + std::to_string(k) + "'s " + name);
  for (std::size_t k = 0; k < g.size(); ++k) {
    require(g.radius[k] > 0.0, "unflatten: grain " + std::to_string(k) + "'s radius must be > 0");
    require(std::abs(g.sx[k]) <= kMaxReducedPosition && std::abs(g.sy[k]) <= kMaxReducedPosition,
            "unflatten: grain " + std::to_string(k) + " lies more than " +
                std::to_string(static_cast<int>(kMaxReducedPosition)) +
                " cells from its cell (reduced position " + std::to_string(g.sx[k]) + ", " +
                std::to_string(g.sy[k]) + ")");
  }
  for (std::size_t c = 0; c < ve.contacts.size(); ++c) {
    require_finite(ve.contacts.ft[c], "contact " + std::to_string(c) + "'s ft");
    require_finite(ve.contacts.moment[c], "contact " + std::to_string(c) + "'s moment");
  }
}

/// No grain's centre inside another grain: every pair within reach, through the DEM's own list.
void check_penetrations(const VolumeElement& ve) {
  if (const auto why = narrow_cell(ve.cell, largest_radius(ve.grains), 0.0))
    throw std::invalid_argument("unflatten: " + *why);
  NeighbourList list(0.0);
  list.build(ve.cell, ve.grains);
  for (const auto& [i, j] : list.pairs()) {
    const double distance = ve.branch(i, j).norm();
    const double larger = std::max(ve.grains.radius[i], ve.grains.radius[j]);
    require(distance > larger,
            "unflatten: grains " + std::to_string(i) + " and " + std::to_string(j) +
                " overlap: the centre of one lies " + std::to_string(distance) +
                " m from the other's, inside its radius " + std::to_string(larger) + " m");
  }
}

}  // namespace

void check_restored_state(const VolumeElement& ve) {
  require(ve.grain_count() >= 2,
          "unflatten: a VE needs at least two grains, got " + std::to_string(ve.grain_count()));
  check_numbers(ve);
  check_penetrations(ve);
}

}  // namespace csm::micro
