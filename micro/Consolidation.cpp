#include "micro/Consolidation.hpp"

#include "micro/MixedControl.hpp"
#include "micro/QuasiStaticDriver.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace csm::micro {

VolumeElement consolidated(VolumeElement ve, double pressure, const ContactParameters& contact,
                           const DynamicsSettings& dynamics, int rows) {
  if (!(pressure > 0.0) || !std::isfinite(pressure) || rows < 1)
    throw std::invalid_argument("consolidated: the pressure must be finite and > 0, rows >= 1");
  const double start = -0.5 * measure(ve, contact).cauchy.trace();
  std::vector<PathRow> path(static_cast<std::size_t>(rows));
  for (int k = 0; k < rows; ++k) {
    const double p = start + (pressure - start) * (k + 1) / rows;
    PathRow& row = path[static_cast<std::size_t>(k)];
    row.stress_controlled = {true, false, false, true};
    row.value = {-p, 0.0, 0.0, -p};
  }
  const std::vector<VeResponse> responses = drive_path(ve, path, contact, dynamics);
  const VeResponse& last = responses.back();
  if (responses.size() != path.size() || !last.converged)
    throw std::runtime_error("consolidation from " + std::to_string(start) + " Pa to " +
                             std::to_string(pressure) +
                             " Pa did not reach equilibrium: " + last.failure);
  const double reached = -0.5 * last.cauchy.trace();
  if (std::fabs(reached - pressure) > 0.01 * pressure)
    throw std::runtime_error("consolidation reached " + std::to_string(reached) +
                             " Pa instead of " + std::to_string(pressure) + " Pa");
  ve.set_reference_to_current();
  return ve;
}

}  // namespace csm::micro
