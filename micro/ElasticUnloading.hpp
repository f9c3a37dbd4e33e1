#pragma once
/// Whether a VE's load step was an elastic unloading (stateless functions over two states).
///
/// A VE whose step broke no bond, made or lost no contact, left no unbonded contact at its
/// Coulomb or rolling cap and brought no bond closer to rupture has answered that step with its
/// springs alone: its contact network is the one it had, and nothing in it is yielding. Such a VE
/// (outside a shear band, after the peak) answers a further small increment of F as its
/// linearisation does, which is what VolumePoint's elastic skip relies on.
#include "micro/ContactForces.hpp"
#include "micro/ContactParameters.hpp"
#include "micro/VolumeElement.hpp"

namespace csm::micro {

/// The reserve of `ve`'s contacts at rest (forces recomputed on a copy; nothing moves).
ContactReserve contact_reserve(const VolumeElement& ve, const ContactParameters& contact);

/// True when the step from `before` to `after` was an elastic unloading in the sense above.
bool elastic_unloading(const VolumeElement& before, const VolumeElement& after,
                       const ContactParameters& contact);

}  // namespace csm::micro
