#pragma once
/// What a Gauss point owns: a committed VE, the last trial, and the settings that drive them.
///
/// `evaluate` drives a copy of the committed VE (or, with TrialStart::last_trial, the last
/// converged trial of the step), brought to rest, to F·H0 and keeps it as the trial: the answer
/// depends on the committed configuration, never on the velocities a relaxation ended with
/// (so the committed VE's velocities are kept, but never used by a trial); `commit`
/// adopts the trial, `rollback` drops it. Evaluation is deterministic: the same committed
/// state and F give the same bits, so a second call at the bits of the last trial's F reuses
/// that trial (a Newton solver asks for the stress first and for the tangent only at the
/// points it accepts). Each state keeps the Verlet list its DEM run ended with, and a run
/// starts from its start state's list: the trials of a load step start from the same
/// positions, and need no list build while the list holds (the same bits as with one).
/// Serialization carries the committed state and the settings, not the lists. `advance` is the
/// explicit scheme's: it moves the committed state itself, under a velocity gradient.
///
/// With `dynamics.trial_start: predicted` a trial from the committed state starts its grains
/// moving along the fluctuation the committed state's condensed stiffness predicts for F,
/// X:(F − F_c) (RelaxedFluctuations.hpp, drive_to): a VE that responds linearly then ends its
/// ramp near its balance and holds in a window or two instead of relaxing from the affine
/// map. X is computed once per committed state, with a fresh LU (a function of that state
/// alone), and only for trials from it: after a rupture pass or an avalanche the trials start
/// at rest from their own start, as with `committed`.
///
/// With `dynamics.hold_ruptures` the rupture set of a load step is the macro side's: a trial
/// keeps every bond intact whatever its ζ (an evaluation is a function of the committed state,
/// F and the step's ruptures), `break_overloaded_bonds` adds the bonds with ζ > 1 at the last
/// trial to the step's ruptures. They break where they were overloaded: the next evaluation (at
/// the converged F, where the macro side's next solve starts) relaxes that converged trial with
/// them broken, and its relaxed state is the start of the step's later trials, so each pass's
/// trials are functions of the converged states of the passes before and the rupture set. A
/// trial from the committed state with the bond missing from the start of the increment would
/// instead repeat the rupture's relaxation at every iterate, and miss the energy it releases
/// under load. `commit` adopts the ruptures with the trial, `rollback` forgets them (a cut step
/// finds its own).
///
/// With `tangent.reuse_while_status_holds`, a tangent request is answered with the last tangent
/// the point computed in the load step while every contact of the trial keeps the status it had
/// there (pair, bonded / sticking / sliding / open, rolling cap): the operator then differs only
/// by its geometric terms, which an increment of 1e-3 changes by a relative 1e-3 or so, and the
/// stress, which alone decides a step's acceptance, is untouched. A rupture pass or a new or lost
/// contact changes the status, and a fresh tangent is computed.
///
/// With `dynamics.avalanche_windows` > 0, once the macro side has called
/// `allow_avalanche_starts` (after a failed attempt of the load step), a trial whose relaxation
/// kept rearranging at the fixed cell for more than that many hold windows (an avalanche: the
/// VE passed a fold of its quasi-static response, where the state it started from ceased to be
/// stable) becomes the start of the step's later trials, as a rupture does: their answers are
/// then smooth about the state after the avalanche, where from the committed state they would
/// jump between the two sides of the fold from one Newton iterate to the next. `rollback` drops
/// the start, `commit` ends the permission too: a step that converges from the committed state
/// never takes one, so its evaluations are functions of the committed state, F and the step's
/// ruptures alone.
#include "micro/ContactParameters.hpp"
#include "micro/GrainLu.hpp"
#include "micro/NeighbourList.hpp"
#include "micro/Settings.hpp"
#include "micro/VeResponse.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace csm::micro {

class VolumePoint {
 public:
  VolumePoint() = default;
  VolumePoint(VolumeElement committed, const ContactParameters& contact,
              const DynamicsSettings& dynamics, const TangentSettings& tangent);

  /// Trial response at the total deformation gradient F (relative to H0). At the bits of the
  /// last trial's F it answers from that trial, adding the tangent if asked and not yet there;
  /// dem_steps and wall_s count the work of this call only.
  VeResponse evaluate(const Eigen::Matrix2d& F, bool want_tangent);
  /// The explicit scheme's step: the committed VE advances under the velocity gradient L for dt
  /// (CellFlow.hpp), bonds breaking as they reach ζ = 1 whatever `hold_ruptures` says, and the
  /// advanced state is the committed one (no trial; any trial is dropped). A failed advance
  /// (converged false) may leave the committed state part-way. dem_steps and wall_s count
  /// this call.
  VeResponse advance(const Eigen::Matrix2d& L, double dt);
  /// Adopts the last trial; throws std::logic_error when there is none.
  void commit();
  void rollback() {
    trial_.reset();
    step_start_.reset();
    rupture_start_pending_ = false;
    held_past_windows_ = false;
    step_ruptures_.clear();
    tangent_factors_.clear();
    step_tangent_.reset();
    step_tangent_status_.clear();
  }
  /// Adds the intact bonds whose rupture index exceeds 1 at the last converged trial to the
  /// step's ruptures and returns how many; the next evaluation relaxes that trial with them
  /// broken and starts the step's later trials from it. 0 without a converged trial.
  std::int64_t break_overloaded_bonds();
  /// From now to the next commit, a trial that avalanches is the start of the step's later
  /// trials (dynamics.avalanche_windows); called after a failed attempt of the load step, before
  /// its rollback. 1 when this changes the answers the point gave in that attempt: avalanches
  /// were not yet allowed and one of its trials held past the windows. Else 0: the same
  /// iterates would get the same answers again, the evaluation being deterministic.
  std::int64_t allow_avalanche_starts() {
    const bool changes =
        dynamics_.avalanche_windows > 0 && !avalanche_starts_ && held_past_windows_;
    avalanche_starts_ = true;
    return changes ? 1 : 0;
  }
  /// Whether the step's later trials start from a trial of it (after a rupture pass, or one
  /// that avalanched) rather than from the committed state.
  [[nodiscard]] bool has_step_start() const { return step_start_.has_value(); }
  /// How many bonds the macro side has broken in this step so far.
  [[nodiscard]] std::int64_t step_rupture_count() const {
    return static_cast<std::int64_t>(step_ruptures_.size());
  }

  [[nodiscard]] const VolumeElement& committed() const { return committed_; }
  [[nodiscard]] const VolumeElement* trial() const { return trial_ ? &*trial_ : nullptr; }
  [[nodiscard]] const ContactParameters& contact() const { return contact_; }
  [[nodiscard]] const DynamicsSettings& dynamics() const { return dynamics_; }
  [[nodiscard]] const TangentSettings& tangent_settings() const { return tangent_; }

  /// The committed VE's columns plus the settings as one-row `ve` columns (contact_*,
  /// dynamics_*, tangent_*); the trial is not part of it.
  [[nodiscard]] FlatState flatten() const;
  /// Rebuilds a point from flatten()'s columns; throws std::invalid_argument naming a missing or
  /// inconsistent column.
  static VolumePoint unflatten(const FlatState& flat);

  template <class Archive>
  void serialize(Archive& ar, unsigned /*version*/) {
    ar& committed_& contact_& dynamics_& tangent_;
    if (Archive::is_loading::value) {
      committed_rates_.reset();
      rollback();
      avalanche_starts_ = false;
    }
  }

 private:
  /// The (name, value) pairs of the settings' real-valued one-row columns (VolumePointFlat.cpp).
  template <class Point>
  static auto real_settings(Point& p);

  /// The condensed tangent of the trial state, or the contact tangent: when its kind is
  /// contact, or where the condensed one does not exist (the grains' stiffness is singular).
  [[nodiscard]] Eigen::Matrix4d analytical_tangent(const VolumeElement& trial) const;
  /// analytical_tangent, or with tangent.reuse_while_status_holds the step's last one while
  /// the trial's contacts have the status they had there.
  Eigen::Matrix4d step_tangent(const VolumeElement& trial);
  /// A = ∂P/∂F by perturbing each component of F from the converged trial state.
  bool numerical_tangent(const VolumeElement& trial, const Eigen::Matrix2d& F,
                         const Eigen::Matrix2d& P, VeResponse& r) const;

  /// Drives `ve` (with its Verlet list) to F by the point's solver (IncrementSolver.hpp),
  /// its grains along `fluctuation` when given.
  VeResponse relax(VolumeElement& ve, const Eigen::Matrix2d& F, NeighbourList& list,
                   const Eigen::VectorXd* fluctuation = nullptr) const;
  /// The predicted change of the committed state's grains at F (3 per grain), or nothing when
  /// the committed state's grain stiffness is singular; computes X on the first call after a
  /// commit.
  std::optional<Eigen::VectorXd> predicted_fluctuation(const Eigen::Matrix2d& F);

  /// Whether a trial's relaxation held for more than dynamics.avalanche_windows windows.
  [[nodiscard]] bool held_past_windows(const VeResponse& r) const;

  /// Whether the last trial answers a call at F (the same bits, and a physical answer).
  [[nodiscard]] bool trial_answers(const Eigen::Matrix2d& F) const;

  /// A copy of `from` with the step's ruptures broken (and counted in broken_bonds).
  [[nodiscard]] VolumeElement with_step_ruptures(VolumeElement from) const;

  VolumeElement committed_;
  /// X of the committed state per grain (grain_fluctuation_rates) for trial_start predicted;
  /// empty until the first trial asks, and whenever the committed state changes.
  std::optional<std::optional<Eigen::MatrixXd>> committed_rates_;
  std::optional<VolumeElement> trial_;
  std::vector<std::pair<std::int32_t, std::int32_t>> step_ruptures_;  ///< sorted (i, j)
  // The state this step's trials start from after a rupture pass or an avalanche (and its list).
  std::optional<VolumeElement> step_start_;
  NeighbourList step_start_list_{0.0};
  bool avalanche_starts_ = false;       ///< allow_avalanche_starts() called since the last commit
  bool rupture_start_pending_ = false;  ///< the next trial relaxes the ruptures of a pass
  bool held_past_windows_ = false;      ///< a trial since the last rollback held past the windows
  // The Verlet lists of the committed and trial states; skin 0 until a run makes one (a list
  // of another skin than a run's is replaced, see ContactForces).
  NeighbourList committed_list_{0.0}, trial_list_{0.0};
  Eigen::Matrix2d trial_F_ = Eigen::Matrix2d::Identity();  ///< the F the trial was driven to
  VeResponse trial_response_;                              ///< and its answer
  ContactParameters contact_;
  DynamicsSettings dynamics_;
  TangentSettings tangent_;
  /// The LU factors of this load step's condensed tangents and implicit increments (each
  /// refactorises with the pivots of the last), cleared at commit and rollback so that a trial
  /// and its tangent depend only on the committed state and the step's iterates (GrainLu.hpp).
  mutable GrainLu tangent_factors_;
  /// The last analytical tangent of this load step and the contacts' status signature
  /// (ContactLinearisation.hpp) of the trial it was computed at; cleared at commit and rollback
  /// like the factors, so a tangent depends only on the committed state and the step's trials.
  std::optional<Eigen::Matrix4d> step_tangent_;
  std::vector<std::uint64_t> step_tangent_status_;
};

}  // namespace csm::micro
