#pragma once
/// Parameter structs of the VE's dynamics, tangent, packing and preparation (owned by value).
#include <cstdint>

namespace csm::micro {

/// DEM time integration: Gear predictor-corrector dynamics, or FIRE quasi-static minimisation.
enum class Integrator : int { gear = 0, fire = 1 };
/// Where a trial of a load step starts: from the committed state (every Newton iterate is
/// independent of the others), from the step's last trial (bonds broken by an earlier
/// iterate stay broken, so ruptures cannot flip from one iterate to the next), or from the
/// committed state with its grains moving along the linearised fluctuation X:ΔF of the
/// committed state during the ramp (a function of the committed state and F, as `committed`;
/// VolumePoint.hpp).
enum class TrialStart : int { committed = 0, last_trial = 1, predicted = 2 };
/// How an evaluation reaches equilibrium: dynamic relaxation (ramp and hold of DEM steps), the
/// implicit increment (ImplicitIncrement.hpp), or the implicit increment with the dynamic
/// relaxation from the same start where it does not converge (`auto` in a scene).
enum class VeSolver : int { dynamic = 0, implicit = 1, automatic = 2 };

/// How one evaluation drives the DEM: time step, damping, loading rate and equilibrium test.
struct DynamicsSettings {
  Integrator integrator = Integrator::gear;
  double time_step_factor = 0.1;     ///< α in dt = α·√(m_min/kn)
  double local_damping = 0.7;        ///< Cundall's non-viscous damping coefficient, in [0, 1)
  double viscous_damping = 0.0;      ///< normal contact dashpot, fraction of critical
  double inertial_number = 1.0e-3;   ///< I = ε̇·⟨a⟩·√(ρ/σ) of the imposed increments
  int min_steps_per_increment = 10;  ///< ramp length at least (also the FIRE ramp length)
  int hold_window = 10;              ///< steps over which the stress must be steady
  double stress_tolerance = 1.0e-4;  ///< stress change over the window / max(‖σ‖, 1e-4·kn)
  double force_tolerance = 1.0e-3;   ///< unbalanced force ratio allowed (QuasiStaticDriver.hpp)
  std::int64_t max_steps = 20000;    ///< DEM step budget of one evaluation (ramp + hold)
  TrialStart trial_start = TrialStart::committed;
  /// Whether the bonds a trial overloads stay intact (the macro side breaks them between its
  /// solves, VolumePoint::break_overloaded_bonds) instead of breaking within the DEM run.
  bool hold_ruptures = false;
  VeSolver solver = VeSolver::dynamic;
  int implicit_max_iterations = 40;  ///< Newton corrections of one implicit sub-increment
  double implicit_substep = 5.0e-4;  ///< largest |ΔF| of one implicit sub-increment (F = H·H0⁻¹)
  /// A trial whose hold (the DEM steps after its ramp) lasted more than this many hold windows
  /// kept rearranging at a fixed cell: an avalanche, which the later trials of its load step
  /// start from (VolumePoint). 0: never, every trial starts from the committed state.
  int avalanche_windows = 0;

  /// Throws std::invalid_argument naming the first bad value.
  void validate() const;

  template <class Archive>
  void serialize(Archive& ar, unsigned /*version*/) {
    ar& integrator& time_step_factor& local_damping& viscous_damping& inertial_number;
    ar& min_steps_per_increment& hold_window& stress_tolerance& force_tolerance& max_steps;
    ar& trial_start& hold_ruptures& solver& implicit_max_iterations& implicit_substep;
    ar& avalanche_windows;
  }
};

/// Which tangent operator A = ∂P/∂F an evaluation returns: finite differences of the VE, the
/// contact-stiffness operator (ContactTangent.hpp) or the condensed consistent tangent
/// (CondensedTangent.hpp).
enum class TangentKind : int { numerical = 0, contact = 1, condensed = 2 };
/// Finite-difference scheme of the numerical tangent.
enum class DifferenceScheme : int { forward = 0, central = 1 };

/// Tangent operator choice and its perturbation size.
struct TangentSettings {
  TangentKind kind = TangentKind::numerical;
  DifferenceScheme scheme = DifferenceScheme::forward;
  double perturbation = 1.0e-5;  ///< size of the perturbation of each component of F
  /// Analytical kinds: within a load step a point answers a tangent request with the last
  /// tangent it computed in the step while the status of every contact (pair, bonded /
  /// sticking / sliding / open, rolling cap) is the same as there (VolumePoint.hpp).
  bool reuse_while_status_holds = false;

  void validate() const;

  template <class Archive>
  void serialize(Archive& ar, unsigned /*version*/) {
    ar& kind& scheme& perturbation& reuse_while_status_holds;
  }
};

/// The random polydisperse packing: radii uniform in [(1−s)⟨a⟩, (1+s)⟨a⟩].
struct PackingSettings {
  int count = 400;
  double mean_radius = 1.3e-4;  ///< ⟨a⟩, m
  double radius_spread = 0.2;   ///< s, in [0, 1)
  double density = 2650.0;      ///< ρ, kg/m³; a grain's mass is ρπr² per unit thickness
  std::uint64_t seed = 1;

  void validate() const;
};

/// Isotropic compaction to σ0 with a compaction friction chosen to reach a target coordination.
struct PreparationSettings {
  double pressure = 7.0e6;              ///< σ0, Pa, compression positive
  double target_coordination = 3.05;    ///< Z aimed at
  double coordination_tolerance = 0.1;  ///< |Z − target| accepted
  double compaction_friction = 0.35;    ///< friction during compaction (first guess if adjusted)
  bool adjust_friction = true;          ///< search the compaction friction for the target Z
  double initial_solid_fraction = 0.3;  ///< of the random gas the compaction starts from

  void validate() const;
};

}  // namespace csm::micro
