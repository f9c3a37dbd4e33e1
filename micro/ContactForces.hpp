#pragma once
/// Contact forces, torques and Love–Weber stress of a VE it borrows (owns the Verlet list and the
/// working copy of the contact states, kept inline with the candidate pairs during a DEM run).
///
/// The relative motion of a pair is the affine part L·l of the cell's velocity gradient plus the
/// grains' fluctuations u = H·ṡ. The tangential displacement increment is objective: grain spins
/// (fluctuation plus the affine spin w = ½(L₂₁ − L₁₂)) are taken relative to the rotation rate
/// of the contact normal ω_n = (v_rel·t)/d, so a rigid rotation of the cell loads no spring:
///   Δu_t = [ω_n (r_i + r_j) − ω_i r_i − ω_j r_j]·dt,   Δθ_r = (ω_j − ω_i)·dt.
/// Contributions are summed in the sorted (i, j) order of the contacts, whatever the list, so
/// results are bit-for-bit reproducible across list rebuilds and restarts.
#include "micro/BondedContact.hpp"
#include "micro/ContactParameters.hpp"
#include "micro/NeighbourList.hpp"
#include "micro/TouchingPairs.hpp"
#include "micro/VectorClones.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace csm::micro {

class ContactForces {
 public:
  /// `viscous_damping`: normal dashpot as a fraction of the critical 2·√(m_eff·kn).
  ContactForces(VolumeElement& ve, const ContactParameters& parameters, double viscous_damping);
  /// The same, starting from `list`, a Verlet list of this VE's grains (the one an earlier run
  /// ended with): while it is valid for the VE's positions, its candidates are used as they
  /// are, without a build. A list of another skin is dropped. The forces are the same bits
  /// either way (the touching pairs and their summation order do not depend on the list).
  ContactForces(VolumeElement& ve, const ContactParameters& parameters, double viscous_damping,
                NeighbourList list);

  /// Forces at the VE's current cell, positions and reduced velocities; `L` is the cell's
  /// velocity gradient and `dt` the step over which the springs are incremented.
  void compute(const Eigen::Matrix2d& L, double dt);

  /// Writes the working contact states back into the VE (sorted by (i, j)).
  void store_contacts() const;

  /// Replaces the friction coefficient (preparation compacts with its own friction).
  void set_friction(double mu) { law_.mu = mu; }
  /// Holds every intact bond intact whatever its rupture index (BondedContactLaw::update).
  void hold_bonds(bool hold) { law_.hold_bonds = hold; }
  /// Bonds every contact and every pair whose gap is below `gap_tolerance` (m): the end of
  /// preparation (tolerance 0), or a packing file's touching pairs.
  void bond_touching(double gap_tolerance);

  // Results of the last compute(), real-space per grain (N/m and N).
  [[nodiscard]] const std::vector<double>& fx() const { return fx_; }
  [[nodiscard]] const std::vector<double>& fy() const { return fy_; }
  [[nodiscard]] const std::vector<double>& torque() const { return torque_; }
  /// Love–Weber Cauchy stress (1/A) Σ_c f^c ⊗ l^c, tension positive (Pa).
  [[nodiscard]] const Eigen::Matrix2d& stress() const { return stress_; }
  /// mean_g |Σ contact forces on g| / max(mean_c |f^c|, force_floor); 0 without contacts.
  /// The floor (N/m) keeps a VE whose few remaining contacts carry next to nothing from being
  /// measured against its rattlers' own forces.
  [[nodiscard]] double unbalanced_force_ratio(double force_floor = 0.0) const;
  [[nodiscard]] std::int64_t contact_count() const { return active_; }
  [[nodiscard]] std::int64_t list_builds() const { return list_.builds(); }
  /// Hands the Verlet list over (to start a later run from); this object must not compute again.
  [[nodiscard]] NeighbourList release_list() { return std::move(list_); }

 private:
  void refresh_list();
  /// Merges the list's candidates into the working pairs (states of the pairs kept).
  void merge_candidates();
  /// Running sums of the pair loop: the Love–Weber sum Σ f ⊗ l, contacts, broken bonds.
  struct PairSums {
    double s00 = 0.0, s01 = 0.0, s10 = 0.0, s11 = 0.0;
    std::int64_t count = 0, broken = 0;
  };
  /// Gathers the next block of candidate pairs that touch or are bonded, from candidate
  /// `begin` on, into touching_ (sorted order); returns the candidate after the block.
  CSM_VECTOR_CLONES std::size_t collect_touching(const Eigen::Matrix2d& L, std::size_t begin);
  /// The contact law of the block's pairs, their forces, torques and stress, in sorted order.
  CSM_VECTOR_CLONES void apply_contact_law(PairSums& sums);

  VolumeElement& ve_;
  BondedContactLaw law_;
  double damping_coefficient_;  ///< fraction of critical × 2√kn, times √m_eff per pair
  NeighbourList list_;
  /// The contact state of a candidate pair, in one record so that the contact law reaches it
  /// through one pointer: active = touching or bonded; fn is the normal force at the last
  /// compute() (of active pairs).
  struct PairState {
    double ft = 0.0, moment = 0.0, fn = 0.0;
    std::uint8_t active = 0, bonded = 0;
  };
  using GrainPair = std::pair<std::int32_t, std::int32_t>;  ///< (i, j), i < j
  std::vector<GrainPair> pairs_;                            ///< candidate pairs, sorted
  std::vector<PairState> state_;                            ///< and their states
  std::vector<double> mass_;  ///< of each grain, for the dashpot's effective mass
  // Per-grain work arrays.
  std::vector<double> ux_, uy_, fx_, fy_, torque_;
  std::unique_ptr<TouchingPairs> touching_ = std::make_unique<TouchingPairs>();  ///< 14 kB block
  Eigen::Matrix2d stress_ = Eigen::Matrix2d::Zero();
  std::int64_t active_ = 0;
};

}  // namespace csm::micro
