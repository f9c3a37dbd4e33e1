#include "micro/ElasticUnloading.hpp"

namespace csm::micro {

ContactReserve contact_reserve(const VolumeElement& ve, const ContactParameters& contact) {
  VolumeElement copy = ve;
  ContactForces forces(copy, contact, 0.0);
  forces.compute(Eigen::Matrix2d::Zero(), 0.0);
  return forces.reserve();
}

bool elastic_unloading(const VolumeElement& before, const VolumeElement& after,
                       const ContactParameters& contact) {
  if (after.broken_bonds != before.broken_bonds || after.contacts.i != before.contacts.i ||
      after.contacts.j != before.contacts.j)
    return false;
  const ContactReserve now = contact_reserve(after, contact);
  return now.at_cap == 0 &&
         now.max_rupture_index <= contact_reserve(before, contact).max_rupture_index;
}

}  // namespace csm::micro
