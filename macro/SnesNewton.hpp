#pragma once
/// Newton's method for the equilibrium problem with PETSc SNES on PETSC_COMM_SELF.
///
/// Owns the SNES (newtonls, direct sparse LU via KSPPREONLY + PCLU), the exactly preallocated
/// SeqAIJ tangent and the cache of the last material-point evaluation; borrows the problem and
/// the material points. The residual callback evaluates every gp without its tangent (a
/// line search's rejected points never pay for one) and caches the responses; the Jacobian
/// callback asks the points for their tangents at the cached F (material points answer a
/// repeated F from their last trial; a Jacobian at another point than the last residual is
/// counted). With `tangent_every` = k the tangent is rebuilt only every k-th iteration of a
/// solve (modified Newton), 0 meaning once per solve. A failed gp or a non-finite number is
/// reported to SNES as a domain error, so the solve diverges.
/// Dirichlet dofs: residual rows u_d - value_d, rows and columns of the tangent eliminated
/// symmetrically (MatZeroRowsColumns, unit diagonal).
/// Convergence is SnesNewton's own test (SNESSetConvergenceTest), not PETSc's: an iterate is a
/// solution when its out-of-balance force is small against the boundary forces,
/// ‖R_free‖ ≤ max(residual_rtol·‖f_boundary‖, residual_atol) (macro/OutOfBalance.hpp), AND,
/// when correction_rtol > 0, its Newton correction is small too: ‖du‖ < correction_rtol·‖u‖,
/// or with CorrectionReference::step ‖du‖ < correction_rtol·‖u − u_n‖ against the
/// displacement of the load step so far (u_n: where the step started; ‖u‖ grows with every
/// step, ‖u − u_n‖ does not). A small correction alone is never a solution, except under
/// Acceptance::correction, the explicit looser option of YADE's FEMxDEM (the correction test
/// OR the equilibrium test). Options prefix "macro_".
/// Path following (NewtonSettings::path_following): the load parameter λ joins the unknowns as
/// the last entry of SNES's vector, and a ControlConstraint closes the system; the tangent is
/// then bordered by λ's column and the constraint's row, and factorised in natural ordering
/// with λ last (its diagonal is zero: its pivot is the Schur complement of the mesh block).
#include "macro/EquilibriumProblem.hpp"
#include "macro/MaterialPoints.hpp"
#include "macro/OutOfBalance.hpp"

#include <petscsnes.h>

#include <exception>
#include <string>
#include <vector>

namespace csm::macro {

enum class LineSearch { bt, basic, l2 };
/// What the Newton correction du is measured against: the whole displacement u, or the load
/// step's displacement u − u_n.
enum class CorrectionReference { displacement, step };
/// When a Newton iterate is a solution: in equilibrium (and, if asked, with a small
/// correction), or on a small correction alone (not a solution in the mechanical sense: the
/// report says whether it also met the equilibrium test).
enum class Acceptance { equilibrium, correction };

/// Convergence and line search of one Newton solve.
struct NewtonSettings {
  double residual_rtol = 1e-8;   ///< |R_free| <= rtol |f_boundary| ...
  double residual_atol = 1e-6;   ///< ... or <= atol (N/m)
  double correction_rtol = 0.0;  ///< and |du| < rtol |u| (or rtol |u - u_n|); 0: no such test
  int max_iterations = 12;
  LineSearch line_search = LineSearch::bt;
  int tangent_every = 1;  ///< rebuild the tangent every k iterations; 0: once per solve
  CorrectionReference correction_reference = CorrectionReference::displacement;
  Acceptance acceptance = Acceptance::equilibrium;
  /// λ among the unknowns: every solve takes a ControlConstraint (solve_controlled).
  bool path_following = false;
  /// 0: no such test. m > 0: a solve is ended as DIVERGED_STAGNATION at an iterate k ≥ m
  /// where its best residual ratio so far is not a tenth below the best of k − m (a 2-cycle, a
  /// rise): what the cap would end, ended sooner. A solve that improves by a tenth every m
  /// iterations, however slowly, is left to the cap.
  int stagnation_window = 0;
  /// 0: no such test. ζ_max > 0: a solve is ended as RUPTURE_OVERSHOOT at the first iterate
  /// (the initial guess included) at which some gp's trial holds a bond at a rupture index
  /// above ζ_max (MicroStatistics::largest_rupture_index). set_rupture_index_limit() changes it
  /// between solves.
  double rupture_index_limit = 0.0;
};

/// Prescribed displacement values on a set of dofs.
struct DirichletConditions {
  std::vector<PetscInt> dofs;
  std::vector<double> values;
};

/// A linear measure of the nodal displacements, Σ weight_i·u_i (m).
struct LinearMeasure {
  std::vector<PetscInt> dofs;
  std::vector<double> weights;

  [[nodiscard]] double of(const Eigen::VectorXd& u) const;
};

/// Indirect displacement control of one solve: the load parameter λ (m) moves the Dirichlet
/// values, u_d = value_d + rate_d·λ, and is found with the displacements so that the measure
/// equals `target` (m). The measure may weigh Dirichlet dofs (a measure of the platen itself
/// is plain displacement control).
struct ControlConstraint {
  std::vector<double> rates;  ///< per dof of the DirichletConditions, ∂value/∂λ
  LinearMeasure measure;
  double target = 0.0;
};

/// One Newton iterate as the convergence test saw it (a row of the log's table).
struct NewtonIterate {
  int iteration = 0;
  double residual_ratio = 0.0;  ///< ‖R_free‖/‖f_boundary‖
  double correction_ratio = 0.0;  ///< ‖du‖/‖u − u_n‖ of the iteration that led here (0 at 0)
  double step_length = 0.0;       ///< its line-search length λ (0 at iteration 0)
};

/// What one solve did.
struct NewtonReport {
  bool converged = false;
  int iterations = 0;
  std::vector<double> residual_norms;   ///< |R| at iterations 0..iterations
  std::vector<NewtonIterate> iterates;  ///< iterations 0..iterations
  std::string reason;                   ///< the converged/diverged reason (PETSc's names)
  std::string failure;                  ///< the first failed gp's message, if any
  /// Of a converged solve: ‖R_free‖/‖f_boundary‖ at the accepted iterate, evaluated again
  /// there, and whether it met the equilibrium test (always, under Acceptance::equilibrium).
  double residual_ratio = 0.0;
  bool equilibrium = false;
};

class SnesNewton {
 public:
  SnesNewton(const EquilibriumProblem& problem, MaterialPoints& points,
             const NewtonSettings& settings);
  ~SnesNewton();
  SnesNewton(const SnesNewton&) = delete;
  SnesNewton& operator=(const SnesNewton&) = delete;

  /// Solves R(u) = 0 from the initial guess u, which must already carry the Dirichlet values;
  /// `step_start` is u_n, the converged field the load step started from (the reference of
  /// CorrectionReference::step). On return u holds the last iterate. Exceptions of the material
  /// points are rethrown.
  NewtonReport solve(const DirichletConditions& bc, Eigen::VectorXd& u,
                     const Eigen::VectorXd& step_start);
  /// The path-following solve (NewtonSettings::path_following): u and λ together, from the
  /// initial guess (u, lambda), which must already carry u_d = value_d + rate_d·λ on the
  /// Dirichlet dofs; the step started from (step_start, lambda_start). On return u and lambda
  /// hold the last iterate. The acceptance test also asks the constraint to hold to 1e-9 of
  /// ‖u‖.
  NewtonReport solve_controlled(const DirichletConditions& bc, const ControlConstraint& control,
                                Eigen::VectorXd& u, double& lambda,
                                const Eigen::VectorXd& step_start, double lambda_start);
  /// The same, the step starting at the initial guess.
  NewtonReport solve(const DirichletConditions& bc, Eigen::VectorXd& u) {
    const Eigen::VectorXd start = u;
    return solve(bc, u, start);
  }

  /// F, responses and full residual (the reactions on Dirichlet dofs) of the last evaluation;
  /// after a converged solve, at the solution.
  [[nodiscard]] const std::vector<Tensor2>& deformation_gradients() const { return F_; }
  [[nodiscard]] const std::vector<PointResponse>& responses() const { return responses_; }
  [[nodiscard]] const Eigen::VectorXd& full_residual() const { return residual_; }
  /// The out-of-balance force of the last evaluation against the Dirichlet dofs of `bc`.
  [[nodiscard]] OutOfBalance out_of_balance(const DirichletConditions& bc) const;
  /// Evaluates the material points at u (with their tangents if asked) unless the cache
  /// already holds that; false on failure.
  bool evaluate_at(const Eigen::VectorXd& u, bool want_tangent = false);
  /// The number of negative eigenvalues of the symmetric part of the tangent at u on the dofs
  /// without a Dirichlet condition of `bc`, from the pivots of its LDLᵀ factorisation
  /// (Sylvester's law of inertia); −1 when that factorisation breaks down. Hill's second-order
  /// work is positive for every admissible du exactly when it is 0. Evaluates the tangents.
  int negative_pivots(const DirichletConditions& bc, const Eigen::VectorXd& u);
  /// The rupture index above which the next solves end at once (NewtonSettings); 0: none.
  void set_rupture_index_limit(double limit) { settings_.rupture_index_limit = limit; }
  /// Forgets the cached evaluation: the material points changed under it (a rupture pass), so
  /// the next evaluation at the same u must ask them again.
  void invalidate_cache() { cache_valid_ = false; }
  /// Material-point evaluations asked for by this solver so far, and those with tangents.
  [[nodiscard]] int evaluations() const { return evaluations_; }
  [[nodiscard]] int tangent_evaluations() const { return tangent_evaluations_; }
  /// DEM steps reported by the material points over all evaluations so far, and the gp
  /// evaluations that reported any.
  [[nodiscard]] std::int64_t dem_steps() const { return dem_steps_; }
  [[nodiscard]] std::int64_t dem_evaluations() const { return dem_evaluations_; }
  /// Of the gp evaluations so far: those the implicit increment answered, its Newton
  /// corrections (those of the fallbacks included), and those that fell back on the DEM.
  [[nodiscard]] std::int64_t implicit_evaluations() const { return implicit_evaluations_; }
  [[nodiscard]] std::int64_t implicit_iterations() const { return implicit_iterations_; }
  [[nodiscard]] std::int64_t fallbacks() const { return fallbacks_; }
  /// Of the gp evaluations so far, those that avalanched (dem.avalanche_windows).
  [[nodiscard]] std::int64_t avalanches() const { return avalanches_; }
  /// Jacobians requested at a point the cache did not hold (0 with bt and basic line search).
  [[nodiscard]] int stale_jacobians() const { return stale_jacobians_; }

 private:
  static PetscErrorCode form_function(SNES snes, Vec x, Vec f, void* ctx);
  static PetscErrorCode form_jacobian(SNES snes, Vec x, Mat J, Mat P, void* ctx);
  static PetscErrorCode converged(SNES snes, PetscInt it, PetscReal xnorm, PetscReal snorm,
                                  PetscReal fnorm, SNESConvergedReason* reason, void* ctx);
  static PetscErrorCode error_handler(MPI_Comm comm, int line, const char* function,
                                      const char* file, PetscErrorCode n, PetscErrorType p,
                                      const char* message, void* ctx);
  PetscErrorCode function(SNES snes, Vec x, Vec f);
  PetscErrorCode jacobian(SNES snes, Vec x, Mat J);
  PetscErrorCode test_iterate(SNES snes, PetscInt it, PetscReal xnorm, PetscReal snorm,
                              SNESConvergedReason* reason);
  PetscErrorCode configure(const NewtonSettings& settings);
  /// Whether the solve under way ends at the iterate just tested, before its cap, on
  /// stagnation or an overshoot (NewtonSettings::stagnation_window, rupture_index_limit); sets
  /// early_reason_ and early_failure_ when it does.
  bool stops_early(const OutOfBalance& balance);
  /// Adds λ's column and the constraint's row to the eliminated tangent J (K·rates before the
  /// elimination is `platen_column`).
  PetscErrorCode border(Mat J, Vec platen_column);
  /// |measure − target| ≤ 1e-9 (‖u‖ + |target|) at SNES's vector x, for the solve under way.
  [[nodiscard]] bool meets_constraint(const Eigen::VectorXd& x) const;
  NewtonReport run_snes(const DirichletConditions& bc, Eigen::VectorXd& x,
                        const Eigen::VectorXd& step_start);
  /// The displacements of SNES's vector (all of it, or all but λ).
  [[nodiscard]] Eigen::VectorXd displacements_of(const Eigen::VectorXd& x) const {
    return x.head(problem_.mesh().dof_count());
  }

  const EquilibriumProblem& problem_;
  MaterialPoints& points_;
  const DirichletConditions* bc_ = nullptr;
  const ControlConstraint* control_ = nullptr;  ///< of the controlled solve under way
  Vec rates_ = nullptr;          ///< work vector: the Dirichlet rates of the controlled solve
  Vec platen_column_ = nullptr;  ///< work vector: K·rates
  SNES snes_ = nullptr;
  Mat J_ = nullptr;
  Vec x_ = nullptr;
  Vec r_ = nullptr;
  Vec step_start_ = nullptr;   ///< u_n of the solve under way
  Vec step_so_far_ = nullptr;  ///< work vector u − u_n
  NewtonSettings settings_;
  std::vector<NewtonIterate> iterates_;  ///< of the solve under way
  std::string early_reason_, early_failure_;  ///< of the solve under way, when it ended early
  std::vector<PetscReal> history_;
  std::vector<PetscInt> history_its_;

  bool cache_valid_ = false;
  bool cache_ok_ = false;
  bool cache_has_tangent_ = false;
  Eigen::VectorXd cached_u_;
  std::vector<Tensor2> F_;
  std::vector<PointResponse> responses_;
  Eigen::VectorXd internal_;
  Eigen::VectorXd external_;
  Eigen::VectorXd residual_;
  std::string failure_;
  std::exception_ptr pending_;
  int stale_jacobians_ = 0;
  int evaluations_ = 0;
  int tangent_evaluations_ = 0;
  std::int64_t dem_steps_ = 0;
  std::int64_t dem_evaluations_ = 0;
  std::int64_t implicit_evaluations_ = 0, implicit_iterations_ = 0, fallbacks_ = 0;
  std::int64_t avalanches_ = 0;
};

}  // namespace csm::macro
