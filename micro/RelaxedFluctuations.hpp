#pragma once
/// The linearised fluctuations of a relaxed VE's grains per unit change of its deformation
/// gradient, X = −K⁻¹·K_F at the contacts' current status (GrainStiffness.hpp): what the
/// condensed tangent condenses out, and what a predicted trial start moves the grains along
/// (stateless functions; the result owns its matrices).
///
/// With dF imposed on the cell, the grains' free unknowns (the fluctuation displacement
/// w = H·ds and ⟨a⟩·dθ) that keep them in balance to first order are q = X·dF, dF's components
/// at 2k+l. Rattlers, floating clusters and the pinned grain's translation are not free: they
/// do not move.
#include "micro/ContactLinearisation.hpp"
#include "micro/ContactParameters.hpp"
#include "micro/GrainLu.hpp"
#include "micro/GrainStiffness.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace csm::micro {

/// K, K_F and X of one relaxed VE, with the linearised contacts they were assembled from.
struct RelaxedFluctuations {
  std::vector<LinearisedContact> contacts;  ///< rattlers and floating clusters marked open
  GrainStiffness stiffness;
  Eigen::MatrixXd X;  ///< free unknowns × 4
};

/// X of `ve`, or nothing when K is singular once its zero modes are taken out (a mechanism that
/// sliding contacts leave). With `factors`, the LU reuses the pivots kept there when K has their
/// pattern, and keeps its own (GrainLu.hpp).
std::optional<RelaxedFluctuations> relaxed_fluctuations(const VolumeElement& ve,
                                                        const ContactParameters& contact,
                                                        GrainLu* factors = nullptr);

/// The same X per grain in the VE's own variables: rows 3g and 3g+1 the reduced position change
/// ds = H⁻¹·w of grain g, row 3g+2 its rotation dθ, per unit dF (columns 2k+l), zero where the
/// unknown is not free. Nothing where relaxed_fluctuations gives nothing. Computed with a fresh
/// LU, so it is a function of `ve` alone (the same bits on any rank and after a restart).
std::optional<Eigen::MatrixXd> grain_fluctuation_rates(const VolumeElement& ve,
                                                       const ContactParameters& contact);

}  // namespace csm::micro
