#pragma once
/// The consistent tangent A = ∂P/∂F of a relaxed VE by static condensation of its grains'
/// fluctuations (stateless function of the VE it reads).
///
/// Imposing dF on the cell, the grains' fluctuations q follow from the linearised balance
/// K·q + K_F·dF = 0 (GrainStiffness.hpp) at the contacts' current status, and P = J σ F⁻ᵀ =
/// −(1/A0) Σ_c f_c ⊗ L_c (L = F⁻¹·l; f on j, Love–Weber with the force on i) changes by
///   dP = −(1/A0) Σ_c [ df_c ⊗ L_c + f_c ⊗ F⁻¹·dl_c,fluct ],  df_c = C_c·dκ_c,
/// dκ_c = (B_F,c − B_c·K⁻¹·K_F)·dF. So A = A_aa − A_ag·K⁻¹·K_F (Miehe & Dettmar 2004): the
/// affine stiffness minus the relaxation of the fluctuations, with the geometric terms of each
/// contact (fn/d, ft/d) and of the branch vectors' change. It is objective: a rigid spin of the
/// cell turns every force with it, so A:(W·F) = W·P. Deterministic: the same VE gives the same
/// bits (KLU's LU on a matrix assembled in stored contact order).
#include "micro/ContactParameters.hpp"
#include "micro/GrainLu.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

#include <optional>

namespace csm::micro {

/// A, or nothing when the grains' stiffness is singular once its zero modes are taken out (a
/// mechanism that sliding contacts leave: the VE has no unique linear response there). With
/// `factors`, the LU reuses the pivots kept there when K has their pattern (GrainLu.hpp), and
/// keeps its own for the next call.
std::optional<Eigen::Matrix4d> condensed_tangent(const VolumeElement& ve,
                                                 const ContactParameters& contact,
                                                 GrainLu* factors = nullptr);

}  // namespace csm::micro
