#pragma once
/// The plane-strain biaxial compression or extension test of a rectangular specimen.
///
/// Owns the mesh, the equilibrium problem (confining follower pressure on the lateral faces)
/// and the adaptive load stepping; borrows the material points and the observer during run().
/// Boundary conditions: bottom u_y = 0 with the bottom-centre node fixed in x (smooth) or the
/// whole bottom and top fixed in x (rough); top u_y = -/+ strain * height (compression /
/// extension). The material points must start in equilibrium with sigma = -sigma3 I.
/// Under path following (PathFollowing::control lateral or gauge) the platen displacement is
/// an unknown of every solve, and a step prescribes the control measure instead: the first
/// step prescribes the platen's own displacement, each later one adds an increment of control
/// strain to the measure, predicted by the secant of the last step in (u, platen).
///
///   BiaxialTest test(settings, stepping);
///   RunStatus status = test.run(points, observer);          // from the unloaded state
///   RunStatus again = test.run(points, observer, state);    // restart from a MacroState
#include "macro/BiaxialObserver.hpp"
#include "macro/BiaxialSettings.hpp"
#include "macro/ControlMeasure.hpp"
#include "macro/EquilibriumProblem.hpp"
#include "macro/MacroState.hpp"
#include "macro/SnesNewton.hpp"
#include "macro/StructuredMesh.hpp"

#include <optional>
#include <string>
#include <vector>

namespace csm::macro {

/// One load step's solve: the load level tried, the last iterate and what Newton did.
struct StepAttempt {
  double level = 0.0;  ///< axial strain magnitude (found by the solve under path following)
  Eigen::VectorXd u;
  NewtonReport report;        ///< of the last solve; its iterations count every pass's
  int rupture_passes = 0;     ///< solves after the first, each after a rupture pass
  bool path_step = false;     ///< the step prescribed the control measure, not the platen
  ControlConstraint control;  ///< under path following: what the step prescribes
  int negative_pivots = 0;    ///< of the accepted state (SnesNewton::negative_pivots)
};

class BiaxialTest {
 public:
  /// Validates the settings (std::invalid_argument naming the field).
  BiaxialTest(const BiaxialSettings& settings, const LoadStepping& stepping,
              const PathFollowing& path = {});
  BiaxialTest(const BiaxialTest&) = delete;
  BiaxialTest& operator=(const BiaxialTest&) = delete;

  [[nodiscard]] const StructuredMesh& mesh() const { return mesh_; }
  [[nodiscard]] const BiaxialSettings& settings() const { return settings_; }
  /// The discrete equilibrium (mesh geometry, confining follower pressure, assembly), which the
  /// explicit scheme shares (ExplicitDynamics.hpp).
  [[nodiscard]] const EquilibriumProblem& problem() const { return problem_; }
  /// The row's measures (q, p, σ1, volumetric strain) at displacements u and axial strain
  /// magnitude `level`, σ1 from the platen reaction: the y components of `reaction` (the force
  /// the supports exert, f_int − f_ext + inertia, per dof) summed over the top nodes.
  [[nodiscard]] CurveRow measure_row(const Eigen::VectorXd& reaction, const Eigen::VectorXd& u,
                                     double level) const;
  /// The unloaded state: u = 0, no steps, increment = initial_increment.
  [[nodiscard]] MacroState initial_state() const;

  /// Loads to final_axial_strain from `start` (default: initial_state()). The material points'
  /// committed states must match `start`. The start increment is clamped into this stepping's
  /// [min_increment, max_increment], so a run stopped below the minimum step can be resumed
  /// with other settings. Throws std::invalid_argument on a mismatched number of gps or of
  /// displacements.
  RunStatus run(MaterialPoints& points, BiaxialObserver& observer,
                const std::optional<MacroState>& start = std::nullopt);

  /// Prescribed displacements at axial strain magnitude `level`.
  [[nodiscard]] DirichletConditions boundary_conditions(double level) const;

 private:
  [[nodiscard]] double sign() const {
    return settings_.loading == BiaxialLoading::compression ? 1.0 : -1.0;
  }
  [[nodiscard]] CurveRow measure(const SnesNewton& newton, const Eigen::VectorXd& u,
                                 double level) const;
  void check_start(const MaterialPoints& points, const MacroState& state) const;
  [[nodiscard]] bool path_following() const { return path_.control != PathControl::platen; }
  /// One Newton solve of the attempt from its iterate, the step having started at (u_n, level_n).
  void solve_attempt(SnesNewton& newton, StepAttempt& attempt, const Eigen::VectorXd& u_n,
                     double level_n) const;
  /// The rupture passes of a converged attempt (see LoadStepping::max_rupture_passes).
  void settle_ruptures(SnesNewton& newton, MaterialPoints& points, StepAttempt& attempt,
                       const Eigen::VectorXd& u_n, double level_n) const;
  /// The first solve of an attempt of `increment` (its passes not yet counted), with the
  /// overshoot test of its iterates when LoadStepping::overshoot_at_iterates asks for it.
  void solve_first(SnesNewton& newton, StepAttempt& attempt, const Eigen::VectorXd& u_n,
                   double level_n, double increment, double minimum) const;
  /// 1 + rupture_overshoot when an overshoot cuts an attempt of `increment` (cut by cut_factor
  /// it stays at `minimum` at least), else 0.
  [[nodiscard]] double overshoot_limit(double increment, double minimum) const;
  /// After an attempt's first solve (LoadStepping::rupture_overshoot): when it converged with a
  /// bond at ζ > 1 + rupture_overshoot, or its iterates passed that limit, and overshoot_limit
  /// is not 0, the attempt (of `attempted`) fails, the points roll back, the observer hears of
  /// it and `increment` is cut; true then, and the caller tries again.
  bool cut_for_overshoot(const SnesNewton& newton, MaterialPoints& points,
                         BiaxialObserver& observer, StepAttempt& attempt, int step,
                         double attempted, double& increment, double minimum) const;
  /// A step that prescribes the platen: state.increment of axial strain, cut on failure.
  StepAttempt solve_step(SnesNewton& newton, MaterialPoints& points, BiaxialObserver& observer,
                         MacroState& state, const Eigen::VectorXd& u, double level) const;
  /// A step that prescribes the control measure: state.control_increment of control strain.
  StepAttempt solve_path_step(SnesNewton& newton, MaterialPoints& points, BiaxialObserver& observer,
                              MacroState& state, const Eigen::VectorXd& u, double level) const;
  [[nodiscard]] std::string stop_message(const MacroState& state, const StepAttempt& attempt) const;
  /// What a load step cost, failed attempts included (CurveRow's last three columns).
  struct StepCost {
    double wall_s = 0.0;
    std::int64_t dem_steps = 0, dem_evaluations = 0;
    std::int64_t implicit_evaluations = 0, implicit_iterations = 0, fallbacks = 0;
    std::int64_t avalanches = 0;
  };
  CurveRow record_step(const StepAttempt& attempt, const SnesNewton& newton, const StepCost& cost,
                       MacroState& state) const;

  BiaxialSettings settings_;
  LoadStepping stepping_;
  PathFollowing path_;
  StructuredMesh mesh_;
  EquilibriumProblem problem_;
  double reference_area_;
  std::vector<double> rates_;  ///< ∂value/∂λ of boundary_conditions' dofs, λ in m of platen
  std::optional<ControlMeasure> measure_;  ///< under path following
};

}  // namespace csm::macro
