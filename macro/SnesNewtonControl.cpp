// SnesNewton's path-following half (NewtonSettings::path_following): the bordered tangent, the
// controlled solve and its constraint test. The rest of the class is in SnesNewton.cpp.
#include "macro/PetscVectors.hpp"
#include "macro/SnesNewton.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace csm::macro {

double LinearMeasure::of(const Eigen::VectorXd& u) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < dofs.size(); ++i) sum += weights[i] * u(dofs[i]);
  return sum;
}

// The bordered Newton system of the controlled solve, with δu_d = rate_d·δλ on the Dirichlet
// dofs: a free row i gains Σ_d K_id·rate_d in λ's column (what the eliminated columns carried),
// a Dirichlet row reads δu_d − rate_d·δλ, and the constraint's row is its weights on the free
// dofs, its weights on the Dirichlet dofs folding into λ's diagonal as Σ_d weight_d·rate_d.
// Every entry of the border is set, zeros included, so the pattern stays that of configure().
PetscErrorCode SnesNewton::border(Mat J, Vec platen_column) {
  PetscFunctionBeginUser;
  const PetscInt n = problem_.mesh().dof_count();
  std::vector<char> fixed(static_cast<std::size_t>(n), 0);
  for (const PetscInt d : bc_->dofs) fixed[static_cast<std::size_t>(d)] = 1;
  const PetscScalar* rate_of = nullptr;  // rates_: the solve's rates, by dof (solve_controlled)
  PetscCall(VecGetArrayRead(rates_, &rate_of));
  const PetscScalar* column = nullptr;
  PetscCall(VecGetArrayRead(platen_column, &column));
  for (PetscInt i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    PetscCall(MatSetValue(J, i, n, fixed[k] ? -rate_of[k] : column[i], INSERT_VALUES));
  }
  PetscCall(VecRestoreArrayRead(platen_column, &column));
  std::vector<PetscScalar> row(static_cast<std::size_t>(n) + 1, 0.0);
  const LinearMeasure& measure = control_->measure;
  for (std::size_t i = 0; i < measure.dofs.size(); ++i) {
    const auto k = static_cast<std::size_t>(measure.dofs[i]);
    if (fixed[k])
      row.back() += measure.weights[i] * rate_of[k];
    else
      row[k] += measure.weights[i];
  }
  PetscCall(VecRestoreArrayRead(rates_, &rate_of));
  std::vector<PetscInt> columns(row.size());
  for (std::size_t j = 0; j < columns.size(); ++j) columns[j] = static_cast<PetscInt>(j);
  PetscCall(MatSetValues(J, 1, &n, n + 1, columns.data(), row.data(), INSERT_VALUES));
  PetscCall(MatAssemblyBegin(J, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(J, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(0);
}

NewtonReport SnesNewton::solve_controlled(const DirichletConditions& bc,
                                          const ControlConstraint& control, Eigen::VectorXd& u,
                                          double& lambda, const Eigen::VectorXd& step_start,
                                          double lambda_start) {
  if (!settings_.path_following)
    throw std::logic_error(
        "SnesNewton::solve_controlled: the solver was set up without "
        "path_following");
  if (control.rates.size() != bc.dofs.size() ||
      control.measure.weights.size() != control.measure.dofs.size())
    throw std::invalid_argument(
        "SnesNewton::solve_controlled: " + std::to_string(control.rates.size()) + " rates for " +
        std::to_string(bc.dofs.size()) + " Dirichlet dofs, " +
        std::to_string(control.measure.weights.size()) + " weights for " +
        std::to_string(control.measure.dofs.size()) + " dofs");
  const Eigen::Index n = problem_.mesh().dof_count();
  if (u.size() != n || step_start.size() != n)
    throw std::invalid_argument("SnesNewton::solve_controlled: " + std::to_string(u.size()) +
                                " and " + std::to_string(step_start.size()) +
                                " displacements for " + std::to_string(n) + " dofs");
  control_ = &control;
  Eigen::VectorXd rates = Eigen::VectorXd::Zero(n + 1);
  for (std::size_t d = 0; d < bc.dofs.size(); ++d) rates(bc.dofs[d]) = control.rates[d];
  copy_to(rates, rates_);
  Eigen::VectorXd x(n + 1), start(n + 1);
  x << u, lambda;
  start << step_start, lambda_start;
  NewtonReport report = run_snes(bc, x, start);
  u = x.head(n);
  lambda = x(n);
  if (report.converged && !meets_constraint(x)) {
    report.converged = false;
    report.reason = "CONSTRAINT_NOT_MET";
    report.failure = "the control measure misses its target by " +
                     std::to_string(std::abs(control.measure.of(u) - control.target)) + " m";
  }
  control_ = nullptr;
  return report;
}

bool SnesNewton::meets_constraint(const Eigen::VectorXd& x) const {
  const Eigen::VectorXd u = displacements_of(x);
  return std::abs(control_->measure.of(u) - control_->target) <=
         1e-9 * (u.norm() + std::abs(control_->target));
}

}  // namespace csm::macro
