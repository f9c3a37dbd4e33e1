#pragma once
/// Isotropic consolidation of a bonded VE from the pressure it was prepared at to another one
/// (stateless function; the caller owns the VE).
///
/// Table 1's parameters are made dimensional with the preparation pressure σ0, so a material is
/// one σ0; a test at another confinement σ3 takes that material, prepared and bonded at σ0, and
/// loads or unloads it isotropically to σ3 before shearing, as a cored rock is re-confined in
/// the cell. Preparing at σ3 instead would scale every stress with σ3 and hide the cohesion.
#include "micro/ContactParameters.hpp"
#include "micro/Settings.hpp"
#include "micro/VolumeElement.hpp"

namespace csm::micro {

/// `ve` driven by a mixed-control path (σ11 = σ22 = −p, F12 = F21 = 0) from its mean pressure
/// to `pressure` in `rows` equal steps, held to equilibrium, then made its own reference
/// (H0 = H). Bonds that break on the way stay broken. Throws std::runtime_error when a step does
/// not reach equilibrium or the pressure reached is more than 1 % off.
VolumeElement consolidated(VolumeElement ve, double pressure, const ContactParameters& contact,
                           const DynamicsSettings& dynamics, int rows = 10);

}  // namespace csm::micro
