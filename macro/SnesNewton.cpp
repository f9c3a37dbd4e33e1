// SnesNewton, the SNES callbacks, the evaluation cache and the acceptance test: one class whose
// parts share the solver's state, hence over 250 lines (its path-following half is in
// SnesNewtonControl.cpp, the tangent's inertia in TangentInertia.cpp).
#include "macro/SnesNewton.hpp"

#include "macro/PetscCheck.hpp"
#include "macro/PetscVectors.hpp"
#include "macro/TangentInertia.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace csm::macro {

namespace {
const char* line_search_type(LineSearch type) {
  switch (type) {
    case LineSearch::basic:
      return SNESLINESEARCHBASIC;
    case LineSearch::l2:
      return SNESLINESEARCHL2;
    case LineSearch::bt:
      break;
  }
  return SNESLINESEARCHBT;
}

bool finite_response(const PointResponse& r) {
  return r.piola.allFinite() && r.cauchy.allFinite() && (!r.has_tangent || r.tangent.allFinite());
}

// Bitwise comparison: the cache is valid only for exactly the vector it was computed at.
bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::equal(a.data(), a.data() + a.size(), b.data(),
                    [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; });
}
}  // namespace

SnesNewton::SnesNewton(const EquilibriumProblem& problem, MaterialPoints& points,
                       const NewtonSettings& settings)
    : problem_(problem), points_(points) {
  petsc_check(configure(settings), "SnesNewton setup");
}

PetscErrorCode SnesNewton::configure(const NewtonSettings& settings) {
  PetscFunctionBeginUser;
  // Path following borders the mesh's tangent with λ's column and the constraint's row, kept
  // dense so that its pattern never changes. The first assembly of the mesh's tangent squeezes
  // out the column's preallocated slots, so the first border() allocates them again; every
  // later tangent reuses that pattern (MatZeroEntries and MatZeroRowsColumns keep it).
  const PetscInt n = problem_.mesh().dof_count() + (settings.path_following ? 1 : 0);
  std::vector<PetscInt> nnz = problem_.nonzeros_per_row();
  if (settings.path_following) nnz.push_back(n);
  PetscCall(MatCreateSeqAIJ(PETSC_COMM_SELF, n, n, 0, nnz.data(), &J_));
  PetscCall(MatSetOption(J_, MAT_NEW_NONZERO_ALLOCATION_ERR,
                         settings.path_following ? PETSC_FALSE : PETSC_TRUE));
  PetscCall(VecCreateSeq(PETSC_COMM_SELF, n, &x_));
  PetscCall(VecDuplicate(x_, &r_));
  PetscCall(SNESCreate(PETSC_COMM_SELF, &snes_));
  PetscCall(SNESSetOptionsPrefix(snes_, "macro_"));
  PetscCall(SNESSetType(snes_, SNESNEWTONLS));
  PetscCall(SNESSetFunction(snes_, r_, &SnesNewton::form_function, this));
  PetscCall(SNESSetJacobian(snes_, J_, J_, &SnesNewton::form_jacobian, this));
  // PETSc's own tests are all replaced by converged(): its snorm test (stol, 1e-8 by default)
  // would otherwise also fire inside newtonls when a line search fails, a correction test
  // alone. The residual tolerances are SnesNewton's, not PETSc's (they are load-relative).
  settings_ = settings;
  PetscCall(SNESSetTolerances(snes_, PETSC_DEFAULT, PETSC_DEFAULT, 0.0, settings.max_iterations,
                              1000000));
  PetscCall(VecDuplicate(x_, &step_start_));
  PetscCall(VecDuplicate(x_, &step_so_far_));
  PetscCall(VecDuplicate(x_, &rates_));
  PetscCall(VecDuplicate(x_, &platen_column_));
  PetscCall(SNESSetConvergenceTest(snes_, &SnesNewton::converged, this, nullptr));
  // PETSc rebuilds the Jacobian at iterations i with i % lag == 0 of each solve: a lag beyond
  // the iteration limit builds it once per solve.
  const PetscInt lag =
      settings.tangent_every > 0 ? settings.tangent_every : settings.max_iterations + 1;
  PetscCall(SNESSetLagJacobian(snes_, lag));
  SNESLineSearch ls = nullptr;
  PetscCall(SNESGetLineSearch(snes_, &ls));
  PetscCall(SNESLineSearchSetType(ls, line_search_type(settings.line_search)));
  KSP ksp = nullptr;
  PetscCall(SNESGetKSP(snes_, &ksp));
  PetscCall(KSPSetType(ksp, KSPPREONLY));
  PC pc = nullptr;
  PetscCall(KSPGetPC(ksp, &pc));
  PetscCall(PCSetType(pc, PCLU));
  // λ's diagonal is zero and PETSc's LU does not pivot: λ must be eliminated last, when its
  // pivot has become the Schur complement −c·K⁻¹·(K·rates), the constraint's response to λ.
  if (settings.path_following) PetscCall(PCFactorSetMatOrderingType(pc, MATORDERINGNATURAL));
  history_.assign(static_cast<std::size_t>(settings.max_iterations) + 1, 0.0);
  history_its_.assign(history_.size(), 0);
  PetscCall(SNESSetConvergenceHistory(snes_, history_.data(), history_its_.data(),
                                      static_cast<PetscInt>(history_.size()), PETSC_TRUE));
  PetscCall(SNESSetFromOptions(snes_));
  PetscFunctionReturn(0);
}

// A destructor cannot report errors; PETSc has printed any by then, so the codes are dropped.
SnesNewton::~SnesNewton() {
  (void)SNESDestroy(&snes_);
  (void)MatDestroy(&J_);
  (void)VecDestroy(&x_);
  (void)VecDestroy(&r_);
  (void)VecDestroy(&step_start_);
  (void)VecDestroy(&step_so_far_);
  (void)VecDestroy(&rates_);
  (void)VecDestroy(&platen_column_);
}

bool SnesNewton::evaluate_at(const Eigen::VectorXd& u, bool want_tangent) {
  const bool same_u = cache_valid_ && same_bits(u, cached_u_);
  if (same_u && (cache_has_tangent_ || !want_tangent || !cache_ok_)) return cache_ok_;
  cache_valid_ = false;
  if (!same_u) F_ = problem_.deformation_gradients(u);
  points_.evaluate(F_, want_tangent, responses_);
  ++evaluations_;
  if (want_tangent) ++tangent_evaluations_;
  cached_u_ = u;
  cache_valid_ = true;
  cache_has_tangent_ = want_tangent;
  cache_ok_ = true;
  for (const PointResponse& r : responses_) {
    dem_steps_ += r.stats.dem_steps;
    dem_evaluations_ += r.stats.dem_steps > 0 ? 1 : 0;
    implicit_evaluations_ += r.stats.implicit ? 1 : 0;
    implicit_iterations_ += r.stats.implicit_iterations;
    fallbacks_ += r.stats.fallback ? 1 : 0;
    avalanches_ += r.stats.avalanche ? 1 : 0;
  }
  for (std::size_t gp = 0; gp < responses_.size() && cache_ok_; ++gp) {
    if (!responses_[gp].ok || !finite_response(responses_[gp])) {
      cache_ok_ = false;
      failure_ = "gp " + std::to_string(gp) + ": " +
                 (responses_[gp].ok ? std::string("non-finite response") : responses_[gp].failure);
    }
  }
  if (cache_ok_) {
    internal_ = problem_.internal_force(responses_);
    external_ = problem_.external_force(u);
    residual_ = internal_ - external_;
    cache_ok_ = residual_.allFinite();
    if (!cache_ok_) failure_ = "non-finite residual";
  }
  return cache_ok_;
}

PetscErrorCode SnesNewton::form_function(SNES snes, Vec x, Vec f, void* ctx) {
  return static_cast<SnesNewton*>(ctx)->function(snes, x, f);
}

PetscErrorCode SnesNewton::form_jacobian(SNES snes, Vec x, Mat J, Mat /*P*/, void* ctx) {
  return static_cast<SnesNewton*>(ctx)->jacobian(snes, x, J);
}

OutOfBalance SnesNewton::out_of_balance(const DirichletConditions& bc) const {
  return macro::out_of_balance(internal_, external_, bc.dofs);
}

PetscErrorCode SnesNewton::converged(SNES snes, PetscInt it, PetscReal xnorm, PetscReal snorm,
                                     PetscReal fnorm, SNESConvergedReason* reason, void* ctx) {
  PetscFunctionBeginUser;
  *reason = SNES_CONVERGED_ITERATING;
  if (PetscIsInfOrNanReal(fnorm)) {
    *reason = SNES_DIVERGED_FNORM_NAN;
    PetscFunctionReturn(0);
  }
  PetscCall(static_cast<SnesNewton*>(ctx)->test_iterate(snes, it, xnorm, snorm, reason));
  PetscFunctionReturn(0);
}

// The iterate is SNES's current solution, whose residual the line search has just evaluated
// (the cache holds it; with l2 it may not, and it is evaluated again). snorm is ‖du‖ of the
// iteration that led here, after its line search; xnorm is ‖u‖.
PetscErrorCode SnesNewton::test_iterate(SNES snes, PetscInt it, PetscReal xnorm, PetscReal snorm,
                                        SNESConvergedReason* reason) {
  PetscFunctionBeginUser;
  Vec x = nullptr;
  PetscCall(SNESGetSolution(snes, &x));
  bool ok = false;
  try {
    ok = evaluate_at(displacements_of(to_eigen(x)));
  } catch (...) {
    pending_ = std::current_exception();
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "material point evaluation threw");
  }
  if (!ok) {
    *reason = SNES_DIVERGED_FUNCTION_DOMAIN;
    PetscFunctionReturn(0);
  }
  PetscCall(VecWAXPY(step_so_far_, -1.0, step_start_, x));
  PetscReal step_norm = 0.0;
  PetscCall(VecNorm(step_so_far_, NORM_2, &step_norm));
  PetscReal lambda = 0.0;
  if (it > 0) {
    SNESLineSearch ls = nullptr;
    PetscCall(SNESGetLineSearch(snes, &ls));
    PetscCall(SNESLineSearchGetLambda(ls, &lambda));
  }
  const OutOfBalance balance = out_of_balance(*bc_);
  iterates_.push_back({static_cast<int>(it), balance.ratio(),
                       it > 0 && step_norm > 0.0 ? snorm / step_norm : 0.0, lambda});

  // Under path following an iterate is also a solution only where it meets its constraint
  // (a state in equilibrium elsewhere on the path is not this step's).
  const bool in_equilibrium = balance.within(settings_.residual_rtol, settings_.residual_atol) &&
                              (control_ == nullptr || meets_constraint(to_eigen(x)));
  const double reference =
      settings_.correction_reference == CorrectionReference::step ? step_norm : xnorm;
  const bool small_correction = it > 0 && snorm < settings_.correction_rtol * reference;
  const SNESConvergedReason equilibrium_reason = balance.free_norm <= settings_.residual_atol
                                                     ? SNES_CONVERGED_FNORM_ABS
                                                     : SNES_CONVERGED_FNORM_RELATIVE;
  if (settings_.acceptance == Acceptance::correction) {
    if (in_equilibrium)
      *reason = equilibrium_reason;
    else if (small_correction)
      *reason = SNES_CONVERGED_SNORM_RELATIVE;
  } else if (in_equilibrium && (settings_.correction_rtol == 0.0 || small_correction)) {
    *reason = equilibrium_reason;
  }
  // DTOL stands for both early stops (PETSc has no user reason); run_snes names them.
  if (*reason == SNES_CONVERGED_ITERATING && stops_early(balance)) *reason = SNES_DIVERGED_DTOL;
  PetscFunctionReturn(0);
}

// PETSc's traceback, except while an exception of the material points unwinds the solve: that
// exception is the message, rethrown by solve(), and the traceback would only add noise.
PetscErrorCode SnesNewton::error_handler(MPI_Comm comm, int line, const char* function,
                                         const char* file, PetscErrorCode n, PetscErrorType p,
                                         const char* message, void* ctx) {
  if (static_cast<SnesNewton*>(ctx)->pending_) return n;
  return PetscTraceBackErrorHandler(comm, line, function, file, n, p, message, nullptr);
}

// Exceptions of the material points (a worker error in comm/) must not cross PETSc's C frames:
// they are parked and rethrown by solve().
PetscErrorCode SnesNewton::function(SNES snes, Vec x, Vec f) {
  PetscFunctionBeginUser;
  bool ok = false;
  Eigen::VectorXd x_values, u;
  try {
    x_values = to_eigen(x);
    u = displacements_of(x_values);
    ok = evaluate_at(u);
  } catch (...) {
    pending_ = std::current_exception();
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "material point evaluation threw");
  }
  if (!ok) {
    PetscCall(SNESSetFunctionDomainError(snes));
    PetscFunctionReturn(0);
  }
  Eigen::VectorXd r(x_values.size());
  r.head(u.size()) = residual_;
  const double lambda = control_ ? x_values(u.size()) : 0.0;
  for (std::size_t d = 0; d < bc_->dofs.size(); ++d) {
    const auto dof = static_cast<Eigen::Index>(bc_->dofs[d]);
    r(dof) = u(dof) - bc_->values[d] - (control_ ? control_->rates[d] * lambda : 0.0);
  }
  if (control_) r(u.size()) = control_->measure.of(u) - control_->target;
  PetscScalar* a = nullptr;
  PetscCall(VecGetArray(f, &a));
  Eigen::Map<Eigen::VectorXd>(a, r.size()) = r;
  PetscCall(VecRestoreArray(f, &a));
  PetscFunctionReturn(0);
}

PetscErrorCode SnesNewton::jacobian(SNES snes, Vec x, Mat J) {
  PetscFunctionBeginUser;
  bool ok = false;
  try {
    const Eigen::VectorXd u = displacements_of(to_eigen(x));
    if (!cache_valid_ || !same_bits(u, cached_u_)) ++stale_jacobians_;
    ok = evaluate_at(u, true);
  } catch (...) {
    pending_ = std::current_exception();
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "material point evaluation threw");
  }
  if (!ok) {
    PetscCall(SNESSetJacobianDomainError(snes));
    PetscFunctionReturn(0);
  }
  PetscCall(problem_.assemble_tangent(responses_, J));
  if (control_) PetscCall(MatMult(J, rates_, platen_column_));
  PetscCall(MatZeroRowsColumns(J, static_cast<PetscInt>(bc_->dofs.size()), bc_->dofs.data(), 1.0,
                               nullptr, nullptr));
  if (control_) PetscCall(border(J, platen_column_));
  PetscFunctionReturn(0);
}

NewtonReport SnesNewton::solve(const DirichletConditions& bc, Eigen::VectorXd& u,
                               const Eigen::VectorXd& step_start) {
  if (settings_.path_following)
    throw std::logic_error("SnesNewton::solve: a path-following solver needs a ControlConstraint");
  control_ = nullptr;
  return run_snes(bc, u, step_start);
}

NewtonReport SnesNewton::run_snes(const DirichletConditions& bc, Eigen::VectorXd& x,
                                  const Eigen::VectorXd& step_start) {
  if (step_start.size() != x.size())
    throw std::invalid_argument("SnesNewton::solve: step start has " +
                                std::to_string(step_start.size()) + " entries for " +
                                std::to_string(x.size()) + " dofs");
  bc_ = &bc;
  iterates_.clear();
  early_reason_.clear();
  early_failure_.clear();
  failure_.clear();
  pending_ = nullptr;
  copy_to(x, x_);
  copy_to(step_start, step_start_);
  petsc_check(PetscPushErrorHandler(&SnesNewton::error_handler, this), "PetscPushErrorHandler");
  const PetscErrorCode ierr = SNESSolve(snes_, nullptr, x_);
  petsc_check(PetscPopErrorHandler(), "PetscPopErrorHandler");
  if (pending_) std::rethrow_exception(pending_);
  petsc_check(ierr, "SNESSolve");

  NewtonReport report;
  SNESConvergedReason reason = SNES_CONVERGED_ITERATING;
  PetscInt its = 0;
  petsc_check(SNESGetConvergedReason(snes_, &reason), "SNESGetConvergedReason");
  petsc_check(SNESGetIterationNumber(snes_, &its), "SNESGetIterationNumber");
  PetscReal* hist = nullptr;
  PetscInt nhist = 0;
  petsc_check(SNESGetConvergenceHistory(snes_, &hist, nullptr, &nhist),
              "SNESGetConvergenceHistory");
  report.residual_norms.assign(hist, hist + nhist);
  report.iterations = static_cast<int>(its);
  report.converged = reason > 0;
  report.reason = SNESConvergedReasons[reason];
  report.failure = failure_;
  if (!early_reason_.empty()) {
    report.reason = early_reason_;
    report.failure = early_failure_;
  }
  report.iterates = iterates_;
  // A failed line search is never a solution, whatever the reason says: newtonls calls it
  // CONVERGED_SNORM_RELATIVE when the Newton step is below stol·‖u‖, which only a
  // -macro_snes_stol option can switch on again (configure() sets stol to 0).
  SNESLineSearch ls = nullptr;
  SNESLineSearchReason ls_reason = SNES_LINESEARCH_SUCCEEDED;
  petsc_check(SNESGetLineSearch(snes_, &ls), "SNESGetLineSearch");
  petsc_check(SNESLineSearchGetReason(ls, &ls_reason), "SNESLineSearchGetReason");
  if (reason == SNES_CONVERGED_SNORM_RELATIVE && ls_reason != SNES_LINESEARCH_SUCCEEDED) {
    report.converged = false;
    report.reason = "DIVERGED_LINE_SEARCH";
  }
  x = to_eigen(x_);
  if (report.converged && !evaluate_at(displacements_of(x))) {
    report.converged = false;
    report.failure = "re-evaluation at the converged point failed: " + failure_;
  }
  // The acceptance test proper, on the state the caller gets: the residual evaluated at the
  // accepted displacement (the same bits as the convergence test saw, unless a PETSc option
  // changed the test).
  if (report.converged) {
    const OutOfBalance balance = out_of_balance(bc);
    report.residual_ratio = balance.ratio();
    report.equilibrium = balance.within(settings_.residual_rtol, settings_.residual_atol);
    if (settings_.acceptance == Acceptance::equilibrium && !report.equilibrium) {
      report.converged = false;
      report.reason = "NOT_IN_EQUILIBRIUM";
    }
  }
  return report;
}

int SnesNewton::negative_pivots(const DirichletConditions& bc, const Eigen::VectorXd& u) {
  if (!evaluate_at(u, true)) return -1;
  petsc_check(problem_.assemble_tangent(responses_, J_), "assemble_tangent");
  return negative_eigenvalues_of_symmetric_part(J_, problem_.mesh().dof_count(), bc.dofs);
}

}  // namespace csm::macro
