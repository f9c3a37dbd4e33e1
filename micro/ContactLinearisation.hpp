#pragma once
/// The linear response of each contact of a VE to small grain and cell motions at the contact's
/// current status (value types built by a stateless function from a VE it reads).
///
/// The kinematics of a contact between grains i < j are κ = (dl_x, dl_y, dθ_i, dθ_j): the change
/// of its branch vector l (from i to j, nearest image) and the grains' total rotations (their
/// fluctuation plus the cell's affine spin). Its response is the change of the force f on j and
/// of the torques on i and j, r = (df_x, df_y, dτ_i, dτ_j) = C·κ, the exact derivative of the
/// incremental law that ContactForces integrates (BondedContact.hpp, ContactForces.hpp):
///   dfn = −kn·(n·dl),   Δu_t = (ρ/d)(t·dl) − r_i dθ_i − r_j dθ_j,   ρ = r_i + r_j,
///   dft = −kt·Δu_t (bonded or sticking) or μ·sgn(ft)·dfn (sliding on the Coulomb cap),
///   dM  = −kr·(dθ_j − dθ_i) (bonded or below the rolling cap) or ℓr·sgn(M)·dfn (on it),
///   df  = (dfn − ft (t·dl)/d)·n + (dft + fn (t·dl)/d)·t      (the frame n, t turns with l),
///   dτ_j = dM − r_j·dft,   dτ_i = −(r_i·dft + dM).
/// The terms fn/d and ft/d are the geometric (initial-stress) stiffness of the contact. A sliding
/// contact's C is not symmetric; it assumes the sliding goes on (the consistent tangent of the
/// status, P(F) being only directionally differentiable where a status changes). Viscous
/// damping is left out: the tangent is that of the relaxed, quasi-static VE.
#include "micro/ContactParameters.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace csm::micro {

/// A contact's status as the linearisation sees it.
enum class ContactStatus : std::uint8_t { bonded, sticking, sliding, open };

/// One stored contact of a VE, linearised at its current state.
struct LinearisedContact {
  std::int32_t i = 0, j = 0;
  ContactStatus status = ContactStatus::open;
  bool rolling_capped = false;  ///< unbonded with |M| on the rolling cap ℓr·fn
  Eigen::Vector2d branch = Eigen::Vector2d::Zero();            ///< l, current (m)
  Eigen::Vector2d reference_branch = Eigen::Vector2d::Zero();  ///< L = F⁻¹·l (m)
  Eigen::Vector2d force = Eigen::Vector2d::Zero();             ///< f on j (N/m)
  Eigen::Matrix4d response = Eigen::Matrix4d::Zero();          ///< C, see above
};

/// Relative margin under which an unbonded contact's |ft| (|M|) counts as on its cap: the stored
/// force was capped at the normal force of the last DEM step, which differs from the one of the
/// current positions by that step's motion.
inline constexpr double kCapMargin = 1.0e-6;

/// An unbonded contact's caps as an active-set iteration assumes them (ImplicitIncrement.hpp),
/// whatever its spring forces say.
struct CapStatus {
  bool sliding = false, rolling_capped = false;
};

/// The contacts of `ve` in stored order. An unbonded contact whose overlap is gone is open (it
/// carries and transmits nothing); fn is kn times the current overlap. With `caps` (one per
/// stored contact), the unbonded touching contacts take those statuses.
std::vector<LinearisedContact> linearise_contacts(const VolumeElement& ve,
                                                  const ContactParameters& contact,
                                                  const std::vector<CapStatus>* caps = nullptr);

/// The status of each contact (its pair, status and rolling cap) packed into one number, in
/// stored order: two states with the same signature have contact operators of the same form,
/// which differ only by the geometric terms of their configurations.
std::vector<std::uint64_t> status_signature(const std::vector<LinearisedContact>& contacts);

}  // namespace csm::micro
