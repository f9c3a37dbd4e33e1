#pragma once
/// A VE carried by an imposed velocity gradient for a given time: the micro side of the explicit
/// scheme (stateless functions; the caller owns the VE, advanced in place, and its Verlet list).
///
/// The cell follows Ḣ = L·H over dt in n = ⌈dt/h_s⌉ equal DEM steps h = dt/n ≤ h_s, h_s =
/// α·√(m_min/kn) the VE's stable Gear step. Equal steps land on dt exactly without a sliver
/// step, whose corrector coefficient 1/h would amplify the round-off of Δa. Each step moves the
/// cell by the Cayley map H ← (I − hL/2)⁻¹(I + hL/2)·H: its midpoint rate ΔH·H̄⁻¹/h, which
/// DemStepper gives the springs, is L itself, and with tr L = 0 it keeps det H. The grains run
/// Gear's dynamics with the scene's damping and keep their velocities from one call to the next
/// (no hold, no rest); bonds break as ζ reaches 1 inside the contact law, as in a dynamic
/// relaxation with `hold_ruptures` off. A run split into several calls of the same L and dt
/// gives the bits of one run of all their steps.
#include "micro/ContactParameters.hpp"
#include "micro/NeighbourList.hpp"
#include "micro/Settings.hpp"
#include "micro/VeResponse.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

#include <cstdint>

namespace csm::micro {

/// The Cayley map (I − hL/2)⁻¹(I + hL/2) of one DEM step h under L.
[[nodiscard]] Eigen::Matrix2d cayley_step(const Eigen::Matrix2d& L, double h);

/// The number of equal DEM steps of an advance over dt with the stable step h_stable.
[[nodiscard]] std::int64_t flow_steps(double dt, double h_stable);

/// Kinetic energy of the grains' fluctuations, ½Σ(m|H·ṡ|² + Iω²), per unit thickness (J/m).
[[nodiscard]] double fluctuation_kinetic_energy(const VolumeElement& ve);

/// Advances `ve` under L for dt (see above) and returns σ, P and the statistics at the end,
/// kinetic_energy_density included. With `list`, the run starts from that Verlet list and leaves
/// its last one there. Never throws on physics: a non-finite L, dt <= 0, FIRE (whose time is
/// fictitious), a DEM step budget max_steps exceeded, an end cell beyond the neighbour search
/// or a non-finite stress come back as a failed response (ve untouched but for the last).
VeResponse advance_cell(VolumeElement& ve, const Eigen::Matrix2d& L, double dt,
                        const ContactParameters& contact, const DynamicsSettings& dynamics,
                        NeighbourList* list = nullptr);

}  // namespace csm::micro
