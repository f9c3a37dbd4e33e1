#pragma once
/// The mixed-control material-point driver of `csm ve`: a path of rows, each giving per
/// component of F either its total value or a Cauchy stress target (stateless function; the
/// caller owns the VE, advanced and committed row after row).
///
/// A stress-controlled component F_k is adjusted by the proportional servo of StressControl,
/// with the compliance 1/A_kk of the contact tangent at the start of the row (the contact
/// operator is stiffer than the VE, so the servo under-corrects and stays stable), or, under
/// the implicit solver, by its secant iteration from that compliance (ImplicitIncrement.hpp). F22
/// imposed with s11 = −σ3 (and F12 = F21 = 0) is the drained biaxial test of one VE.
#include "micro/ContactParameters.hpp"
#include "micro/Settings.hpp"
#include "micro/VeResponse.hpp"
#include "micro/VolumeElement.hpp"

#include <array>
#include <vector>

namespace csm::micro {

/// One increment of a path; components k = 2i+j in the order 11, 12, 21, 22.
struct PathRow {
  std::array<bool, 4> stress_controlled{false, false, false, false};
  std::array<double, 4> value{1.0, 0.0, 0.0, 1.0};  ///< F_k, or σ_ij in Pa (tension positive)
};

/// Drives `ve` through the rows; returns one response per row driven. Stops early only when a
/// row produced a non-finite state (that row's response says so). With
/// `dynamics.hold_ruptures` and `max_rupture_passes` > 0 each converged row ends by a run's
/// rupture rule: every bond with ζ > 1 breaks (RuptureIndices.hpp) and the row is solved again
/// from there, up to `max_rupture_passes` times (a row still overloaded then is not converged);
/// a row's dem_steps count its passes. Without held bonds they break inside the DEM steps; with
/// held bonds and no passes (a consolidation) they hold.
std::vector<VeResponse> drive_path(VolumeElement& ve, const std::vector<PathRow>& rows,
                                   const ContactParameters& contact,
                                   const DynamicsSettings& dynamics, int max_rupture_passes = 0);

}  // namespace csm::micro
