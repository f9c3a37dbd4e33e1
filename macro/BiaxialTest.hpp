#pragma once
/// The plane-strain biaxial compression or extension test of a rectangular specimen.
///
/// Owns the mesh, the equilibrium problem (confining follower pressure on the lateral faces)
/// and the adaptive load stepping; borrows the material points and the observer during run().
/// Boundary conditions: bottom u_y = 0 with the bottom-centre node fixed in x (smooth) or the
/// whole bottom and top fixed in x (rough); top u_y = -/+ strain * height (compression /
/// extension). The material points must start in equilibrium with sigma = -sigma3 I.
///
///   BiaxialTest test(settings, stepping);
///   RunStatus status = test.run(points, observer);          // from the unloaded state
///   RunStatus again = test.run(points, observer, state);    // restart from a MacroState
#include "macro/BiaxialObserver.hpp"
#include "macro/BiaxialSettings.hpp"
#include "macro/EquilibriumProblem.hpp"
#include "macro/MacroState.hpp"
#include "macro/SnesNewton.hpp"
#include "macro/StructuredMesh.hpp"

#include <optional>

namespace csm::macro {

/// One load step's solve: the load level tried, the last iterate and what Newton did.
struct StepAttempt {
  double level = 0.0;
  Eigen::VectorXd u;
  NewtonReport report;     ///< of the last solve; its iterations count every pass's
  int rupture_passes = 0;  ///< solves after the first, each after a rupture pass
};

class BiaxialTest {
 public:
  /// Validates both settings (std::invalid_argument naming the field).
  BiaxialTest(const BiaxialSettings& settings, const LoadStepping& stepping);
  BiaxialTest(const BiaxialTest&) = delete;
  BiaxialTest& operator=(const BiaxialTest&) = delete;

  [[nodiscard]] const StructuredMesh& mesh() const { return mesh_; }
  [[nodiscard]] const BiaxialSettings& settings() const { return settings_; }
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
  /// The rupture passes of a converged attempt (see LoadStepping::max_rupture_passes).
  void settle_ruptures(SnesNewton& newton, MaterialPoints& points, const DirichletConditions& bc,
                       const Eigen::VectorXd& u_n, StepAttempt& attempt) const;
  StepAttempt solve_step(SnesNewton& newton, MaterialPoints& points, BiaxialObserver& observer,
                         MacroState& state, const Eigen::VectorXd& u, double level) const;
  /// What a load step cost, failed attempts included (CurveRow's last three columns).
  struct StepCost {
    double wall_s = 0.0;
    std::int64_t dem_steps = 0, dem_evaluations = 0;
    std::int64_t implicit_evaluations = 0, implicit_iterations = 0, fallbacks = 0;
  };
  CurveRow record_step(const StepAttempt& attempt, const SnesNewton& newton, const StepCost& cost,
                       MacroState& state) const;

  BiaxialSettings settings_;
  LoadStepping stepping_;
  StructuredMesh mesh_;
  EquilibriumProblem problem_;
  double reference_area_;
};

}  // namespace csm::macro
