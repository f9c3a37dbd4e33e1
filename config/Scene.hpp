#pragma once
/// The scene: every setting of a csm run, as typed parameter structs per concern (owned by value).
///
/// A Scene comes from a YAML scene file through `load_scene_file` (config/SceneFile.hpp), which
/// validates every key and fills the defaults, so a loaded Scene is always complete and in range.
/// Units are SI; forces are per unit thickness (N/m) because the model is plane strain. The keys,
/// ranges and defaults are declared once, in config/SceneSchema.hpp; docs/scene-reference.md
/// explains them to users. The values below are the defaults of the optional keys; REQUIRED keys
/// have no default and carry a placeholder here. A default is the setting of the paper's scenes
/// (config/scenes/fbs02-*.yaml) where they agree, except the contact law, which keeps Table 1
/// as read (the scenes' calibration is one material's), and path.control, which stays platen
/// (the extension scene's; docs/scene-reference.md says why).
///
/// Over 250 lines on purpose: one struct per section of the file, side by side, is the list a
/// reader checks a scene against; each struct is short.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace csm::config {

/// Which way the top platen moves.
enum class LoadingTest { compression, extension };
/// Contact between the top platen and the specimen: free sliding or no slip.
enum class Platen { smooth, rough };
/// How the homogeneous biaxial test is nudged into localising.
enum class LocalisationTrigger { none, weak_element, distinct_seeds };
/// DEM time integration: Gear predictor-corrector dynamics, or FIRE minimisation.
enum class Integrator { gear, fire };
/// Where a VE trial of a load step starts: the committed state, or the step's last trial.
enum class TrialStart { committed, last_trial, predicted };
/// How a VE evaluation reaches equilibrium: dynamic relaxation, the implicit increment, or the
/// implicit increment with the dynamic relaxation as its fallback (`auto`).
enum class DemSolver { dynamic, implicit, automatic };
/// Tangent operator of a VE: finite differences of the VE response, the contact stiffness sum,
/// or the consistent tangent by static condensation of the grains' fluctuations.
enum class TangentKind { numerical, contact, condensed };
/// Finite-difference scheme of the numerical tangent.
enum class DifferenceScheme { forward, central };
/// PETSc SNES line search type (SNESLineSearchType names).
enum class LineSearch { bt, basic, l2 };
/// What the Newton correction is measured against (macro::CorrectionReference).
enum class CorrectionReference { displacement, step };
/// When a Newton iterate is accepted as a load step's solution (macro::Acceptance).
enum class Acceptance { equilibrium, correction };
/// First Newton iterate of a load step.
enum class StepPredictor { axial, secant };
/// What a load step prescribes (macro::PathControl).
enum class PathControl { platen, lateral, gauge };
/// How the macro problem advances: quasi-static load steps solved by Newton (PETSc SNES), or
/// explicit dynamics, central differences on a lumped mass with every VE advancing in time
/// (macro/ExplicitDynamics.hpp). `explicit` is a C++ keyword: the enumerator is
/// explicit_dynamics, the scene's spelling `explicit`.
enum class MacroScheme { implicit, explicit_dynamics };

/// The names of the choices of each enum, in enumerator order; they are the scene-file spellings.
constexpr std::array<std::string_view, 2> kLoadingTestNames{"compression", "extension"};
constexpr std::array<std::string_view, 2> kPlatenNames{"smooth", "rough"};
constexpr std::array<std::string_view, 3> kTriggerNames{"none", "weak_element", "distinct_seeds"};
constexpr std::array<std::string_view, 2> kIntegratorNames{"gear", "fire"};
constexpr std::array<std::string_view, 3> kTrialStartNames{"committed", "last_trial", "predicted"};
constexpr std::array<std::string_view, 3> kDemSolverNames{"dynamic", "implicit", "auto"};
constexpr std::array<std::string_view, 3> kTangentKindNames{"numerical", "contact", "condensed"};
constexpr std::array<std::string_view, 2> kSchemeNames{"forward", "central"};
constexpr std::array<std::string_view, 3> kLineSearchNames{"bt", "basic", "l2"};
constexpr std::array<std::string_view, 2> kCorrectionReferenceNames{"displacement", "step"};
constexpr std::array<std::string_view, 2> kAcceptanceNames{"equilibrium", "correction"};
constexpr std::array<std::string_view, 2> kPredictorNames{"axial", "secant"};
constexpr std::array<std::string_view, 3> kPathControlNames{"platen", "lateral", "gauge"};
constexpr std::array<std::string_view, 2> kMacroSchemeNames{"implicit", "explicit"};

constexpr std::span<const std::string_view> choices(LoadingTest) { return kLoadingTestNames; }
constexpr std::span<const std::string_view> choices(Platen) { return kPlatenNames; }
constexpr std::span<const std::string_view> choices(LocalisationTrigger) { return kTriggerNames; }
constexpr std::span<const std::string_view> choices(Integrator) { return kIntegratorNames; }
constexpr std::span<const std::string_view> choices(TrialStart) { return kTrialStartNames; }
constexpr std::span<const std::string_view> choices(DemSolver) { return kDemSolverNames; }
constexpr std::span<const std::string_view> choices(TangentKind) { return kTangentKindNames; }
constexpr std::span<const std::string_view> choices(DifferenceScheme) { return kSchemeNames; }
constexpr std::span<const std::string_view> choices(LineSearch) { return kLineSearchNames; }
constexpr std::span<const std::string_view> choices(CorrectionReference) {
  return kCorrectionReferenceNames;
}
constexpr std::span<const std::string_view> choices(Acceptance) { return kAcceptanceNames; }
constexpr std::span<const std::string_view> choices(StepPredictor) { return kPredictorNames; }
constexpr std::span<const std::string_view> choices(PathControl) { return kPathControlNames; }
constexpr std::span<const std::string_view> choices(MacroScheme) { return kMacroSchemeNames; }

/// The scene-file spelling of an enum value, e.g. `name_of(LineSearch::bt) == "bt"`.
template <class Enum>
constexpr std::string_view name_of(Enum value) {
  return choices(value)[static_cast<std::size_t>(value)];
}

/// The rectangular specimen and its structured nx × ny Q8 mesh.
struct SpecimenParams {
  double width = 0.0;   ///< m, REQUIRED
  double height = 0.0;  ///< m, REQUIRED
  int nx = 0;           ///< elements across, REQUIRED
  int ny = 0;           ///< elements up, REQUIRED
  bool operator==(const SpecimenParams&) const = default;
};

/// The biaxial test: direction, confinement and how far it goes.
struct LoadingParams {
  LoadingTest test = LoadingTest::compression;  ///< REQUIRED
  double confining_pressure = 0.0;  ///< σ3 on the lateral faces, Pa, compression positive, REQUIRED
  double final_axial_strain = 0.0;  ///< magnitude of the platen strain at the end, REQUIRED
  Platen platen = Platen::smooth;
  /// Explicit scheme: the platen's rate, as the inertial number I = ε̇·⟨a⟩·√(ρ/σ3) of the
  /// grains (ε̇ = I/(⟨a⟩√(ρ/σ3))) or as an axial strain rate ε̇ (1/s); exactly one > 0 (0: not
  /// given). rate_ramp_strain: the axial strain over which the rate rises smoothly from 0.
  double inertial_number = 0.0;
  double axial_strain_rate = 0.0;
  double rate_ramp_strain = 1.0e-3;
  bool operator==(const LoadingParams&) const = default;
};

/// The imperfection that lets a shear band choose its place.
struct LocalisationParams {
  LocalisationTrigger trigger = LocalisationTrigger::none;
  /// [ix, iy] of the weakened element (weak_element), 0-based, ix across and iy up: the
  /// lower-left one of the weakened block.
  std::array<int, 2> element{0, 0};
  /// [across, up]: the weakened block's size in elements, so that a refined mesh can weaken
  /// the same region of the specimen as a coarser one ([2, 2] on 10 x 20 is [1, 1] on 5 x 10).
  std::array<int, 2> block{1, 1};
  /// The weakened block's VEs have their bond strengths fnc, ftc and Mc scaled by this factor.
  double bond_strength_factor = 0.8;
  /// Whether element [ix, iy] lies in the weakened block (false without the weak_element trigger).
  [[nodiscard]] bool weakens(int ix, int iy) const {
    return trigger == LocalisationTrigger::weak_element && ix >= element[0] &&
           ix < element[0] + block[0] && iy >= element[1] && iy < element[1] + block[1];
  }
  bool operator==(const LocalisationParams&) const = default;
};

/// The grains of each VE: disks with radii uniform in [(1-s)⟨a⟩, (1+s)⟨a⟩].
struct GrainsParams {
  int count = 400;
  double mean_radius = 1.3e-4;  ///< ⟨a⟩, m
  double radius_spread = 0.2;   ///< s
  double density = 2650.0;      ///< ρ, kg/m³; a grain's mass is ρπa² per unit thickness
  std::int64_t seed = 1;        ///< random generator seed of the packing
  bool operator==(const GrainsParams&) const = default;
};

/// Isotropic compaction of a VE to σ0, bonding, and the reuse of a prepared VE.
struct PreparationParams {
  /// σ0, Pa. Defaults to loading.confining_pressure, so the specimen starts in equilibrium.
  double pressure = 0.0;
  double target_coordination = 3.05;    ///< Z aimed at by the compaction
  double coordination_tolerance = 0.1;  ///< |Z - target| accepted
  double compaction_friction = 0.35;    ///< friction during compaction (first guess when adjusted)
  bool adjust_friction = true;          ///< search the compaction friction to reach the target Z
  double initial_solid_fraction = 0.3;  ///< of the random gas the compaction starts from
  std::string cache;                    ///< prepared VE file (csm prepare) to reuse; "" = none
  bool operator==(const PreparationParams&) const = default;
};

/// The bonded contact law in the dimensionless form of DESIGN.md (Table 1 of the paper in 2D).
///
/// The dimensional parameters follow from σ0 = preparation.pressure and ⟨a⟩ = grains.mean_radius:
///   kn  = stiffness_level · σ0        Pa, force per unit thickness per unit overlap
///   kt  = kn / stiffness_ratio        Pa
///   fnc = normal_strength · σ0 · ⟨a⟩  N/m, bond strength in tension
///   ftc = shear_strength · σ0 · ⟨a⟩   N/m, bond strength in shear
///   ℓr  = rolling_lever · μ · ⟨a⟩     m, rolling lever arm (unbonded: |M| ≤ ℓr·fn)
///   Mc  = fnc · ℓr                    N, bond strength in rolling
///   kr  = kn · ℓr²                    N·m/m per rad, rolling stiffness
/// A bond breaks when fn_t/fnc + (|ft|/ftc)^nf + (|M|/Mc)^nf > 1, nf = rupture_exponent.
struct ContactParams {
  double stiffness_level = 750.0;  ///< κ = kn/σ0
  double stiffness_ratio = 1.0;    ///< kn/kt
  double friction = 0.5;           ///< μ
  double normal_strength = 6.0;    ///< fnc/(σ0⟨a⟩)
  double shear_strength = 6.0;     ///< ftc/(σ0⟨a⟩)
  double rolling_lever = 0.1;      ///< ℓr/(μ⟨a⟩)
  double rupture_exponent = 2.0;   ///< nf
  bool operator==(const ContactParams&) const = default;
};

/// DEM dynamics of a VE and the equilibrium it must reach after each imposed increment.
struct DemParams {
  Integrator integrator = Integrator::gear;
  double time_step_factor = 0.1;    ///< α in dt = α·√(m_min/kn)
  double local_damping = 0.7;       ///< Cundall's non-viscous damping coefficient
  double viscous_damping = 0.0;     ///< contact viscous damping, fraction of critical
  double inertial_number = 1.0e-3;  ///< I = ε̇·⟨a⟩·√(ρ/σ0) of the imposed increments
  int min_steps_per_increment = 10;
  int hold_window = 10;              ///< steps over which the stress must be steady
  double stress_tolerance = 1.0e-4;  ///< stress change over the window / max(‖σ‖, 1e-4·kn)
  double force_tolerance = 1.0e-3;   ///< unbalanced force ratio allowed (QuasiStaticDriver.hpp)
  int max_steps = 200000;            ///< DEM step budget of one evaluation
  TrialStart trial_start = TrialStart::committed;
  DemSolver solver = DemSolver::dynamic;
  int implicit_max_iterations = 40;  ///< Newton corrections of one implicit sub-increment
  double implicit_substep = 5.0e-4;  ///< largest |ΔF| of one implicit sub-increment (F = H·H0⁻¹)
  int avalanche_windows = 50;  ///< hold windows after which a trial is the step's start; 0 never
  bool operator==(const DemParams&) const = default;
};

/// The VE tangent operator A = ∂P/∂F.
struct TangentParams {
  TangentKind kind = TangentKind::condensed;
  DifferenceScheme scheme = DifferenceScheme::forward;
  double perturbation = 1.0e-5;  ///< size of the perturbation of each component of F
  /// contact | condensed: within a load step a VE answers a tangent request with its last
  /// tangent of the step while its contacts keep the status they had there.
  bool reuse_while_status_holds = false;
  bool operator==(const TangentParams&) const = default;
};

/// Newton (PETSc SNES) and adaptive load stepping of the macro problem.
struct SolverParams {
  double initial_increment = 1.0e-3;  ///< axial strain per load step at the start
  double min_increment = 1.0e-6;      ///< below this the run stops with a checkpoint
  double max_increment = 2.5e-3;
  double growth_factor = 1.5;  ///< step growth after an easy step
  double cut_factor = 0.5;     ///< step cut after a failed step
  int easy_iterations = 4;     ///< Newton iterations per solve at most for an easy step
  int max_iterations = 30;
  /// Newton rebuilds the VE tangents every k-th iteration of a step; 0: once per load step
  /// (modified Newton), 1: every iteration (full Newton).
  int tangent_every = 1;
  /// A load step is accepted when ‖R_free‖ ≤ max(residual_rtol ‖f_boundary‖, residual_atol):
  /// the out-of-balance force on the dofs without a Dirichlet condition against the boundary
  /// forces (pressure and reactions). The force residual cannot fall below the noise of the
  /// VEs' equilibrium (5-10 N/m measured on the smoke scene).
  double residual_rtol = 1.0e-3;
  double residual_atol = 25.0;  ///< N/m
  /// With the equilibrium acceptance, a further requirement when > 0: ‖du‖ < correction_rtol
  /// ‖u‖ (or ‖u − u_n‖, see below); with the correction acceptance, enough on its own.
  double correction_rtol = 1.0e-3;
  /// displacement: ‖du‖ < correction_rtol ‖u‖; step: ‖du‖ < correction_rtol ‖u − u_n‖, the
  /// displacement of the load step so far (YADE FEMxDEM's test).
  CorrectionReference correction_reference = CorrectionReference::displacement;
  /// equilibrium: a step is a solution only in equilibrium; correction: also on a small
  /// correction alone (the peers' test; curve.csv marks such rows equilibrium 0).
  Acceptance acceptance = Acceptance::equilibrium;
  /// 0: bonds break inside the VEs' DEM runs, iterate by iterate. N > 0: the VEs hold their
  /// bonds during a step's Newton iterations; after convergence every bond with ζ > 1 breaks in
  /// all gps at once and the step is solved again, at most N times before it is cut.
  int max_rupture_passes = 20;
  /// With rupture passes, the overload an attempt's first solve may leave: a bond at ζ >
  /// 1 + rupture_overshoot cuts the attempt before its ruptures (while the cut increment stays
  /// at min_increment at least). 0: no such cut.
  double rupture_overshoot = 0.0;
  /// With rupture_overshoot: the overshoot is also tested at every iterate of an attempt's
  /// first solve (its predictor included), which ends there; false: at its solution only.
  bool overshoot_at_iterates = false;
  /// m > 0: a solve whose residual, at its mean rate over the last m iterations, would not
  /// meet the tolerance by max_iterations ends there (DIVERGED_STAGNATION); 0: the cap alone.
  int stagnation_window = 0;
  LineSearch line_search = LineSearch::basic;
  StepPredictor predictor = StepPredictor::secant;
  MacroScheme scheme = MacroScheme::implicit;
  /// Explicit scheme: dt = time_step_safety · 2/ω_max of the lumped mesh, or time_step (s) when
  /// > 0, refused above the limit.
  double time_step_safety = 0.5;
  double time_step = 0.0;
  /// Explicit scheme: Cundall's local damping α of the mesh's dofs, in [0, 1) (0: none); a
  /// fraction α of each dof's unbalanced force opposes its motion (docs/explicit.md).
  double local_damping = 0.0;
  /// Explicit scheme: the mesh's lumped mass is the specimen's density times this (> 0; 1: the
  /// physical mass). Below 1 the mesh's waves run faster by 1/√scale and its stable step
  /// shrinks by √scale, while the VEs keep their grains' mass (docs/explicit.md).
  double mesh_mass_scale = 1.0;
  /// Explicit scheme: settled rows. The platen stops at each curve row's strain and stays, the
  /// mesh damped by settle_damping, until the inertia ratio has stayed at most residual_rtol
  /// for settle_window macro steps in a row (at most settle_max_steps: the row is then out of
  /// equilibrium); the row is that settled state (docs/explicit.md).
  bool settle_rows = false;
  double settle_damping = 0.7;
  int settle_window = 500;
  int settle_max_steps = 20000;
  bool operator==(const SolverParams&) const = default;
};

/// Path following: what each load step after the first prescribes (docs/scene-reference.md).
struct PathParams {
  /// platen: the platen displacement (solver.*_increment of axial strain); lateral: the
  /// specimen's lateral expansion; gauge: the shortening between two node lines. With lateral
  /// and gauge the platen displacement is found by each solve, so the run follows the
  /// equilibrium path through the peak and a snap-back.
  PathControl control = PathControl::platen;
  double gauge_bottom = 0.0;      ///< m, reference height of the gauge's lower node line
  double gauge_top = 0.0;         ///< m, of its upper node line
  double min_increment = 1.0e-7;  ///< control strain; below this the run stops
  double max_increment = 1.0e-3;
  bool operator==(const PathParams&) const = default;
};

/// Load balancing of the VE farm and the guard against hung runs.
struct ParallelParams {
  double rebalance_threshold = 1.2;  ///< max/mean measured worker load that triggers rebalancing
  double watchdog_s = 3600.0;        ///< seconds without progress before a run aborts
  bool operator==(const ParallelParams&) const = default;
};

/// Field output of a run.
struct OutputParams {
  int fields_every = 1;             ///< load steps between field outputs, 0 = none
  bool vtk = true;                  ///< also write ParaView files
  double strain_interval = 5.0e-4;  ///< explicit scheme: axial strain between curve rows
  bool operator==(const OutputParams&) const = default;
};

/// Checkpoints of a run.
struct CheckpointParams {
  int every = 10;  ///< load steps between checkpoints, 0 = only when the run stops
  bool operator==(const CheckpointParams&) const = default;
};

/// A complete, validated scene.
struct Scene {
  std::string name;  ///< defaults to the scene file's stem
  SpecimenParams specimen;
  LoadingParams loading;
  LocalisationParams localisation;
  GrainsParams grains;
  PreparationParams preparation;
  ContactParams contact;
  DemParams dem;
  TangentParams tangent;
  SolverParams solver;
  PathParams path;
  ParallelParams parallel;
  OutputParams output;
  CheckpointParams checkpoint;
  bool operator==(const Scene&) const = default;
};

}  // namespace csm::config
