#pragma once
/// The rupture rule at the end of a load step, on a VE whose trials held their bonds: the rupture
/// index ζ of each bond and the breaking of the overloaded ones (stateless functions; the caller
/// owns the VE). One rule for a Gauss point (VolumePoint) and for the one-VE driver (MixedControl).
#include "micro/ContactParameters.hpp"
#include "micro/VolumeElement.hpp"

#include <cstdint>
#include <vector>

namespace csm::micro {

/// ζ of each stored contact of `ve` in stored order at its current positions and springs (0 for
/// an unbonded one): fn from the current overlap, ft and M as stored (BondedContact.hpp).
std::vector<double> rupture_indices(const VolumeElement& ve, const ContactParameters& contact);

/// Breaks every intact bond of `ve` with ζ > 1 (counted in ve.broken_bonds); returns how many.
std::int64_t break_overloaded_bonds(VolumeElement& ve, const ContactParameters& contact);

}  // namespace csm::micro
