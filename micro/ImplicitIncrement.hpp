#pragma once
/// The implicit VE increment: a trial F reached by solving the grains' quasi-static equilibrium
/// directly, sub-increment after sub-increment, instead of relaxing it dynamically (stateless
/// function; the caller owns the VE, advanced in place, and the LU factors it may reuse).
///
/// Each sub-increment moves the cell along the dynamic ramp's path (CellRamp.hpp) by at most
/// `implicit_substep` of |F_end − F_start| (F = H·H0⁻¹), grains first affinely, then Newton
/// corrections of their fluctuations: the residual is the grains' out-of-balance forces and torques
/// with every spring loaded from the sub-increment's start (IncrementForces.hpp), the matrix the
/// grain stiffness K of the condensed tangent at the iterate's contact status (GrainStiffness.hpp),
/// factorised by KLU with the pivots kept from the last factorisation (GrainLu.hpp), and kept as
/// it is (modified Newton) while each correction divides the unbalanced force ratio by at least
/// 4 (a fresh factorisation costs 3.2 ms, a correction with kept factors 0.1 ms: rebuilding K
/// at every change of the contact set took 30 % more time for fewer corrections, measured). The
/// status follows the iterate: contacts stick or slide against their Coulomb and rolling caps,
/// open, or close among the Verlet list's candidates, by an active set corrected at each balanced
/// iterate (IncrementForces.hpp). Anti-cycling: a contact whose Coulomb (rolling) status flips
/// twice in one sub-increment is kept on that cap for the rest of it, a grazing pair that closed
/// and opened twice is left open (and let touch again once). A correction that raises the
/// unbalanced force ratio is halved, at most 6 times. Grains that K leaves out (rattlers, floating
/// clusters) keep their shape and orientation in real space and follow the affine motion of their
/// cluster's first grain; after every correction, a rattler that overlaps one grain is moved out of
/// it. Equilibrium: the DEM's unbalanced force ratio at most force_tolerance and the last
/// correction's stress change below stress_tolerance·‖σ‖ (floors as the hold's,
/// QuasiStaticDriver.hpp). Bonds are held during the corrections; without `hold_ruptures` the bonds
/// with ζ > 1 at a sub-increment's equilibrium break and it is solved again, until none does (a
/// rupture cascade counts its corrections against the same budget). More than
/// `implicit_max_iterations` corrections in one sub-increment, a singular K or a non-finite state
/// end the increment unconverged (the caller may fall back on drive_to from its own copy of the
/// start).
///
/// Stress-controlled components (StressControl) are found per sub-increment by a secant
/// iteration on the controlled F_k, each trial solved from the sub-increment's start, to within
/// 10·stress_tolerance of max(|target|, ‖σ‖), as the dynamic servo's test.
#include "micro/ContactParameters.hpp"
#include "micro/GrainLu.hpp"
#include "micro/NeighbourList.hpp"
#include "micro/QuasiStaticDriver.hpp"
#include "micro/Settings.hpp"
#include "micro/VeResponse.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

namespace csm::micro {

/// Drives `ve` to F·H0 by the implicit increment; the response has path implicit and counts its
/// corrections in implicit_iterations (dem_steps 0). With `list`, the candidates come from that
/// Verlet list of the VE's grains, left valid for the end state. Never throws on physics.
VeResponse implicit_increment(VolumeElement& ve, const Eigen::Matrix2d& F,
                              const ContactParameters& contact, const DynamicsSettings& dynamics,
                              GrainLu& factors, const StressControl* control = nullptr,
                              NeighbourList* list = nullptr);

}  // namespace csm::micro
