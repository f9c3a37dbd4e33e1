#include "micro/RuptureIndices.hpp"

#include "micro/BondedContact.hpp"

namespace csm::micro {

std::vector<double> rupture_indices(const VolumeElement& ve, const ContactParameters& contact) {
  const BondedContactLaw law(contact);
  const auto& c = ve.contacts;
  std::vector<double> zeta(c.size(), 0.0);
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.bonded[k]) continue;
    const auto i = static_cast<std::size_t>(c.i[k]), j = static_cast<std::size_t>(c.j[k]);
    const double overlap = ve.grains.radius[i] + ve.grains.radius[j] - ve.branch(i, j).norm();
    zeta[k] = law.rupture_index(contact.kn * overlap, c.ft[k], c.moment[k]);
  }
  return zeta;
}

std::int64_t break_overloaded_bonds(VolumeElement& ve, const ContactParameters& contact) {
  const std::vector<double> zeta = rupture_indices(ve, contact);
  std::int64_t broken = 0;
  for (std::size_t k = 0; k < zeta.size(); ++k) {
    if (!ve.contacts.bonded[k] || zeta[k] <= 1.0) continue;
    ve.contacts.bonded[k] = 0;
    ++broken;
  }
  ve.broken_bonds += broken;
  return broken;
}

}  // namespace csm::micro
