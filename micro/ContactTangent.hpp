#pragma once
/// The analytical contact-stiffness tangent A = ∂P/∂F of a VE (stateless function).
///
/// Each contact's force responds to an affine branch increment dl = dF·L, L = F⁻¹l, as
/// df = kn (n·dl) n + kt (t·dl) t (normal rotation and grain fluctuations ignored: cheap, not
/// consistent). Since P = J σ F⁻ᵀ = (1/A0) Σ_c f ⊗ (F⁻¹l), the first Piola stress is linear in
/// the forces at fixed L and
///   A(2i+j, 2k+l) = (1/A0) Σ_c [kn n_i n_k + kt t_i t_k] L_j L_l.
/// This is the spatial operator C_ijkl = (1/A) Σ_c [kn (n⊗l)(n⊗l) + kt (t⊗l)(t⊗l)] of DESIGN.md
/// pulled back, A_ijkn = J C_imkl F⁻¹_nl F⁻¹_jm: the geometric stress terms of dσ (σ dLᵀ from
/// f ⊗ dl, −σ tr dL from dA) cancel exactly against those of d(J F⁻ᵀ).
#include "micro/ContactParameters.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

namespace csm::micro {

Eigen::Matrix4d contact_tangent(const VolumeElement& ve, const ContactParameters& contact);

}  // namespace csm::micro
