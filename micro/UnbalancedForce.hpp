#pragma once
/// The unbalanced force ratio of the equilibrium test, shared by the DEM (ContactForces) and the
/// implicit increment (IncrementForces) so that both answer the same test (stateless function).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace csm::micro {

/// mean_g |(fx_g, fy_g)| / max(contact_force_sum / contacts, force_floor); 0 without contacts.
inline double unbalanced_force_ratio(const std::vector<double>& fx, const std::vector<double>& fy,
                                     double contact_force_sum, std::int64_t contacts,
                                     double force_floor) {
  if (contacts == 0 || contact_force_sum == 0.0) return 0.0;
  double resultant = 0.0;
  for (std::size_t k = 0; k < fx.size(); ++k) resultant += std::sqrt(fx[k] * fx[k] + fy[k] * fy[k]);
  const double mean_resultant = resultant / static_cast<double>(fx.size());
  const double mean_contact = contact_force_sum / static_cast<double>(contacts);
  return mean_resultant / std::max(mean_contact, force_floor);
}

}  // namespace csm::micro
