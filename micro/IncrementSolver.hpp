#pragma once
/// One evaluation's way to equilibrium by the VE's `dynamics.solver` (stateless function; the
/// caller owns the VE, advanced in place, and the LU factors the implicit increment may reuse).
#include "micro/ContactParameters.hpp"
#include "micro/GrainLu.hpp"
#include "micro/NeighbourList.hpp"
#include "micro/QuasiStaticDriver.hpp"
#include "micro/Settings.hpp"
#include "micro/VeResponse.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

namespace csm::micro {

/// Drives `ve` to F·H0 by dynamic relaxation (drive_to), by the implicit increment
/// (implicit_increment), or, with VeSolver::automatic, by the implicit increment and, where it
/// does not converge, by dynamic relaxation from the same start state (and list): the response
/// then has path fallback, the implicit corrections spent and the DEM steps of the relaxation.
/// A predicted `fluctuation` (drive_to) guides the dynamic relaxation; the implicit increment
/// does not use it.
VeResponse solve_increment(VolumeElement& ve, const Eigen::Matrix2d& F,
                           const ContactParameters& contact, const DynamicsSettings& dynamics,
                           GrainLu& factors, const StressControl* control = nullptr,
                           NeighbourList* list = nullptr,
                           const Eigen::VectorXd* fluctuation = nullptr);

}  // namespace csm::micro
