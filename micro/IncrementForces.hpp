#pragma once
/// The contact forces of a VE at the end of a finite quasi-static increment, each spring loaded
/// from its state at the increment's start (the residual of the implicit increment; borrows the
/// start VE, owns the end states of the contacts).
///
/// The DEM (ContactForces) increments a tangential spring every step by
/// Δu_t = [ω_n (r_i + r_j) − (ω_i + w) r_i − (ω_j + w) r_j]·dt, ω_n = (v_rel·t)/d the rotation
/// rate of the normal and w the cell's affine spin, and the rolling moment by (ω_j − ω_i)·dt.
/// Summed over a ramp these are the path integrals whose limit for small steps is
///   Δu_t = (r_i + r_j)·Δα − (Δθ_i + φ) r_i − (Δθ_j + φ) r_j,   Δθ_r = Δθ_j − Δθ_i,
/// with Δα the angle the normal turned through from the start to the end, Δθ the grains'
/// fluctuation rotations and φ the cell's rigid rotation over the increment (CellRamp.hpp): the
/// form used here, exact for a sticking or bonded contact whatever the path, and whose
/// derivative in the end positions, (ρ/d)(t·dl) − r_i dθ_i − r_j dθ_j, is ContactLinearisation's
/// slip. The law is BondedContactLaw's, with every bond held (the implicit increment breaks bonds
/// between its solves) and the caps of the unbonded contacts set by an active set instead of
/// a clamp: a contact assumed sticking carries its trial spring force ft − kt·Δu_t whatever
/// its size, one assumed sliding ±μ·fn in the direction the active set holds (and the same for
/// the rolling moment and its cap ℓr·fn), so that for a given active set the forces are smooth
/// in the positions and Newton's iteration converges quadratically (a direction that followed
/// the trial force would jump by 2μ·fn wherever that force passes zero, and made the 400-grain
/// VE cycle between two iterates near rupture: measured). The active set starts as the start
/// state's caps and directions; update_active_set() moves the contacts whose trial forces
/// disagree (below the cap, or beyond it in the other direction), and once all agree the forces
/// are the DEM's return to the caps. Anti-cycling: a contact whose Coulomb (rolling) status has
/// flipped twice stays on the cap it is on for the rest of the increment.
/// An unbonded pair whose overlap is gone is lost; a pair starts touching when it overlaps at
/// the end (a new contact), from no spring force. A pair that has closed and opened again
/// twice over the iterates (a contact at a grazing gap, which a full Newton step closes and the
/// next opens) is left open, the contact counterpart of the anti-cycling rule, until
/// release_grazing_contacts() lets it touch again once (the solve does so at an equilibrium in
/// which it overlaps). Sums run in sorted (i, j) order.
#include "micro/BondedContact.hpp"
#include "micro/ContactLinearisation.hpp"
#include "micro/ContactParameters.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace csm::micro {

class IncrementForces {
 public:
  using GrainPair = std::pair<std::int32_t, std::int32_t>;  ///< (i, j), i < j

  /// The springs start from `start`'s contacts; `start` must outlive this object.
  IncrementForces(const VolumeElement& start, const ContactParameters& contact);

  /// Forces of `end` (the start's grains in another cell and at other positions and rotations)
  /// with `spin` the cell's rigid rotation since the start; `candidates` are the sorted pairs
  /// that may touch at the end (a Verlet list of `end`).
  void compute(const VolumeElement& end, double spin, const std::vector<GrainPair>& candidates);

  /// Writes the end states of the touching pairs into `end`'s contacts (sorted), and counts the
  /// bonds broken by break_overloaded_bonds in its broken_bonds.
  void store_contacts(VolumeElement& end) const;

  /// The caps assumed for the touching pairs of the last compute(), in the order
  /// store_contacts() writes them (for ContactLinearisation).
  [[nodiscard]] std::vector<CapStatus> caps() const;
  /// Moves each unbonded contact whose trial forces at the last compute() contradict its
  /// assumed caps to the caps they want; returns how many changed.
  int update_active_set();
  /// Lets the grazing pairs left open that overlap at the last compute() touch again, once
  /// each; returns how many.
  int release_grazing_contacts();
  /// Contacts kept on a cap by the anti-cycling rule.
  [[nodiscard]] int fixed_on_cap() const;

  /// The caps assumed per unbonded pair, (Coulomb, rolling) as PairStatus's directions; pairs
  /// below both caps are left out.
  using ActiveSet = std::map<GrainPair, std::pair<std::int8_t, std::int8_t>>;
  [[nodiscard]] ActiveSet active_set() const;
  /// Starts the active set from `caps` (found by an earlier solve of the same increment to a
  /// nearby cell) instead of the start's caps, the flips counted from zero.
  void assume(const ActiveSet& caps);

  /// Breaks, from the start of the increment on, the intact bonds whose rupture index exceeds 1
  /// at the last compute(); returns how many.
  std::int64_t break_overloaded_bonds();

  /// The status of each touching pair at the last compute(), sorted as its pairs().
  struct PairStatus {
    GrainPair pair;
    bool bonded = false;
    /// The caps assumed, as the direction of the force on them (±1) or 0 below them: a
    /// contact's force on a cap keeps its assumed sign, so that for a given active set the
    /// forces are smooth (a trial force through zero would flip a sign-following cap).
    std::int8_t slide = 0, roll = 0;
    std::int8_t wants_slide = 0, wants_roll = 0;  ///< the same from the trial forces
    double fn = 0.0;                              ///< compression positive (N/m)
  };
  [[nodiscard]] const std::vector<PairStatus>& touching() const { return touching_; }

  [[nodiscard]] const std::vector<double>& fx() const { return fx_; }
  [[nodiscard]] const std::vector<double>& fy() const { return fy_; }
  [[nodiscard]] const std::vector<double>& torque() const { return torque_; }
  /// Love–Weber Cauchy stress at the end, tension positive (Pa).
  [[nodiscard]] const Eigen::Matrix2d& stress() const { return stress_; }
  /// The DEM's unbalanced force ratio (UnbalancedForce.hpp) at the end.
  [[nodiscard]] double unbalanced_force_ratio(double force_floor) const;
  /// The same ratio of the torques over ⟨a⟩: the DEM's hold sees unbalanced torques only
  /// through the stress they go on changing, a direct solve has to test them.
  [[nodiscard]] double unbalanced_torque_ratio(double force_floor) const;

 private:
  /// A pair's state at the start: bond, spring force and moment; touching = stored.
  struct StartState {
    std::uint8_t bonded = 0;
    double ft = 0.0, moment = 0.0;
    bool stored = false;
  };
  [[nodiscard]] StartState start_state(GrainPair pair) const;
  /// Whether an unbonded pair touches at this compute(): it overlaps and has not changed
  /// between touching and not twice (counted over the computes) since its last release.
  bool touches_still(GrainPair pair, bool overlapping);
  [[nodiscard]] Eigen::Vector2d start_branch(GrainPair pair) const;

  /// The caps assumed for an unbonded contact and how often each flipped; pairs not listed
  /// stick below both caps.
  struct Assumed {
    std::int8_t slide = 0, roll = 0;  ///< as PairStatus
    int coulomb_flips = 0, rolling_flips = 0;
  };

  const VolumeElement& start_;
  BondedContactLaw law_;
  std::vector<GrainPair> broken_;  ///< sorted
  std::map<GrainPair, Assumed> assumed_;
  struct Touch {
    bool seen = false, touching = false, released = false;
    int flips = 0;
  };
  std::map<GrainPair, Touch> touches_;
  std::vector<PairStatus> touching_;
  std::vector<double> ft_, moment_;  ///< end springs of the touching pairs
  std::vector<double> fx_, fy_, torque_;
  double mean_radius_ = 0.0;
  Eigen::Matrix2d stress_ = Eigen::Matrix2d::Zero();
  double contact_force_sum_ = 0.0;
};

}  // namespace csm::micro
