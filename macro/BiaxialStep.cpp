// BiaxialTest's load step: the attempts of one step (the predictor, the solve, the rupture
// passes) and its cut-backs, under prescribed platen or path following; what a failed step
// says. The run around the steps, its measures and its rows are in BiaxialTest.cpp.
#include "macro/BiaxialTest.hpp"
#include "macro/ResponseSummary.hpp"

#include <algorithm>
#include <cstdint>
#include <string>

namespace csm::macro {

namespace {
void impose(const DirichletConditions& bc, Eigen::VectorXd& u) {
  for (std::size_t d = 0; d < bc.dofs.size(); ++d) u(bc.dofs[d]) = bc.values[d];
}

// The first Newton iterate of a step: the last converged field plus a uniform axial strain
// increment. Moving the top nodes alone would load the top row of gps with the whole platen
// displacement at the first trial, far beyond the step, which a DEM VE may fail to follow.
Eigen::VectorXd axial_predictor(const StructuredMesh& mesh, const Eigen::VectorXd& u,
                                double top_uy_change) {
  Eigen::VectorXd trial = u;
  for (int n = 0; n < mesh.node_count(); ++n) {
    trial(2 * n + 1) += top_uy_change * mesh.node(n)(1) / mesh.height();
  }
  return trial;
}

// The secant predictor: u + (Δλ/Δλ_last)·(u − u_last), the last step's displacement
// increment scaled to the new step. A localising specimen deforms mostly in its band, which a
// uniform axial field does not know; the last increment does.
Eigen::VectorXd secant_predictor(const MacroState& state, const Eigen::VectorXd& u,
                                 double level_change) {
  const Eigen::Map<const Eigen::VectorXd> previous(state.previous_displacements.data(), u.size());
  const std::size_t rows = state.curve.size();
  const double last_change =
      state.curve[rows - 1].axial_strain - (rows > 1 ? state.curve[rows - 2].axial_strain : 0.0);
  return u + (level_change / last_change) * (u - previous);
}

const char* const kOvershoot = "RUPTURE_OVERSHOOT";

std::string failure_text(const NewtonReport& report) {
  return report.failure.empty() ? report.reason : report.reason + ", " + report.failure;
}

// After a failed attempt: the points may take avalanches as step starts and roll back, the
// failure is reported, and true when the increment is to be cut (false: some point had a trial
// in the attempt that is now an avalanche, so the same increment is tried again with them,
// once; without one the attempt would be repeated bit for bit). The points are asked before
// the rollback, which forgets the attempt's trials.
bool cut_after_failure(MaterialPoints& points, BiaxialObserver& observer, int step,
                       double increment, const NewtonReport& report) {
  const bool retry = points.allow_avalanche_starts() > 0;
  points.rollback();
  observer.on_failed_attempt({step, increment, failure_text(report), report.iterates, retry});
  return !retry;
}
}  // namespace

void BiaxialTest::solve_attempt(SnesNewton& newton, StepAttempt& attempt,
                                const Eigen::VectorXd& u_n, double level_n) const {
  if (!path_following()) {
    attempt.report = newton.solve(boundary_conditions(attempt.level), attempt.u, u_n);
    return;
  }
  double lambda = attempt.level * settings_.height;
  attempt.report = newton.solve_controlled(boundary_conditions(0.0), attempt.control, attempt.u,
                                           lambda, u_n, level_n * settings_.height);
  attempt.level = lambda / settings_.height;
}

// The material-point contract's rupture passes: the bonds overloaded at the converged solution
// break in all gps at once and the step is solved again from that solution, until no bond is
// overloaded. Under path following each pass keeps the step's control target, so the platen
// gives way as the bonds break. A failed solve, or bonds still overloaded after
// max_rupture_passes, fails the attempt, which the caller then cuts like any other.
void BiaxialTest::settle_ruptures(SnesNewton& newton, MaterialPoints& points, StepAttempt& attempt,
                                  const Eigen::VectorXd& u_n, double level_n) const {
  if (stepping_.max_rupture_passes == 0) return;
  for (;;) {
    const std::int64_t broken = points.break_overloaded_bonds();
    if (broken == 0) return;
    if (attempt.rupture_passes == stepping_.max_rupture_passes) {
      attempt.report.converged = false;
      attempt.report.reason = "RUPTURE_PASSES_EXHAUSTED";
      attempt.report.failure = std::to_string(broken) + " bonds still overloaded after " +
                               std::to_string(attempt.rupture_passes) + " rupture passes";
      return;
    }
    ++attempt.rupture_passes;
    newton.invalidate_cache();
    const int iterations = attempt.report.iterations;
    solve_attempt(newton, attempt, u_n, level_n);
    attempt.report.iterations += iterations;
    if (!attempt.report.converged) return;
  }
}

// The rupture passes break every overloaded bond of a step at its end, where the intact skeleton
// carried the whole increment: a long step overloads bonds that would have been relieved by the
// ones before them breaking, and so breaks more than a slow loading does (docs/TRADEOFFS.md).
// Cutting where the first solve overloads a bond by more than rupture_overshoot bounds that;
// with overshoot_at_iterates the solve has already ended at the first iterate past the limit
// (SnesNewton's RUPTURE_OVERSHOOT), else the test runs at its solution.
bool BiaxialTest::cut_for_overshoot(const SnesNewton& newton, MaterialPoints& points,
                                    BiaxialObserver& observer, StepAttempt& attempt, int step,
                                    double attempted, double& increment, double minimum) const {
  if (overshoot_limit(increment, minimum) == 0.0) return false;
  const bool ended_early = !attempt.report.converged && attempt.report.reason == kOvershoot;
  if (!ended_early) {
    if (!attempt.report.converged) return false;
    const LargestRuptureIndex largest = largest_rupture_index(newton.responses());
    if (largest.zeta <= 1.0 + stepping_.rupture_overshoot) return false;
    attempt.report.converged = false;
    attempt.report.reason = kOvershoot;
    attempt.report.failure = "gp " + std::to_string(largest.gp) + " has a bond at zeta " +
                             significant(largest.zeta) + " > 1 + rupture_overshoot " +
                             significant(stepping_.rupture_overshoot);
  }
  points.rollback();
  observer.on_failed_attempt(
      {step, attempted, failure_text(attempt.report), attempt.report.iterates, false});
  increment *= stepping_.cut_factor;
  return true;
}

// 1 + rupture_overshoot where an overshoot cuts an attempt of this increment (one that can
// still be cut above the least), else 0.
double BiaxialTest::overshoot_limit(double increment, double minimum) const {
  if (stepping_.rupture_overshoot <= 0.0 || increment * stepping_.cut_factor < minimum) return 0.0;
  return 1.0 + stepping_.rupture_overshoot;
}

// The first solve of an attempt, under the overshoot test of its iterates when the scene asks.
void BiaxialTest::solve_first(SnesNewton& newton, StepAttempt& attempt, const Eigen::VectorXd& u_n,
                              double level_n, double increment, double minimum) const {
  newton.set_rupture_index_limit(
      stepping_.overshoot_at_iterates ? overshoot_limit(increment, minimum) : 0.0);
  solve_attempt(newton, attempt, u_n, level_n);
  newton.set_rupture_index_limit(0.0);
  attempt.rupture_passes = 0;
}

// Tries state.increment, cutting it after each failure, until a step converges or the
// increment falls below min_increment. The last step is trimmed to land on the final strain.
// The first attempt keeps DESIGN.md's contract (every trial from the committed state and the
// step's ruptures); after a failure the points may take avalanches as their step's start
// (MaterialPoints::allow_avalanche_starts), the one event a solve from the committed state
// cannot pass (docs/micro.md, "The states of a VolumePoint within a load step"). Where that
// changes some point, the same increment is tried again first: the fold, not the increment's
// size, failed it, and cutting would shrink every later step of a branch whose steps all meet
// one.
// Under path following the step still prescribes the platen, as the control constraint
// "measure of the platen = its target".
StepAttempt BiaxialTest::solve_step(SnesNewton& newton, MaterialPoints& points,
                                    BiaxialObserver& observer, MacroState& state,
                                    const Eigen::VectorXd& u, double level) const {
  const double final_level = settings_.final_axial_strain;
  StepAttempt attempt;
  while (state.increment >= stepping_.min_increment) {
    attempt.level = state.increment >= final_level - level ? final_level : level + state.increment;
    const double target = attempt.level * settings_.height;
    const DirichletConditions bc = boundary_conditions(attempt.level);
    const bool secant = stepping_.predictor == StepPredictor::secant &&
                        state.previous_displacements.size() == static_cast<std::size_t>(u.size());
    attempt.u =
        secant ? secant_predictor(state, u, sign() * (attempt.level - level))
               : axial_predictor(mesh_, u, -sign() * (attempt.level - level) * settings_.height);
    impose(bc, attempt.u);
    if (path_following()) attempt.control = {rates_, platen_measure(mesh_, sign()).form, target};
    solve_first(newton, attempt, u, level, state.increment, stepping_.min_increment);
    if (cut_for_overshoot(newton, points, observer, attempt, state.step + 1, attempt.level - level,
                          state.increment, stepping_.min_increment))
      continue;
    if (attempt.report.converged) settle_ruptures(newton, points, attempt, u, level);
    if (attempt.report.converged) return attempt;
    if (cut_after_failure(points, observer, state.step + 1, attempt.level - level, attempt.report))
      state.increment *= stepping_.cut_factor;
  }
  return attempt;
}

// The secant predictor in (u, λ) scaled to the control increment: the measure is linear, so the
// prediction meets the step's target and the Newton corrections keep it. A measure that did
// not grow over the last step cannot be extrapolated: the attempt fails, naming it. A failure
// allows avalanches, and is retried or cut, as in solve_step.
StepAttempt BiaxialTest::solve_path_step(SnesNewton& newton, MaterialPoints& points,
                                         BiaxialObserver& observer, MacroState& state,
                                         const Eigen::VectorXd& u, double level) const {
  const Eigen::Map<const Eigen::VectorXd> previous(state.previous_displacements.data(), u.size());
  const LinearMeasure& form = measure_->form;
  const double length = measure_->length;
  const double measure = form.of(u);
  const double last_change = measure - form.of(previous);
  const std::size_t rows = state.curve.size();
  const double level_previous = rows > 1 ? sign() * state.curve[rows - 2].axial_strain : 0.0;
  StepAttempt attempt;
  attempt.path_step = true;
  if (!(last_change > 0.0)) {
    attempt.report.reason = "CONTROL_NOT_GROWING";
    attempt.report.failure = "the control measure changed by " + std::to_string(last_change) +
                             " m over the last step; it cannot lead the next one";
    return attempt;
  }
  if (!(state.control_increment > 0.0)) {
    state.control_increment =
        std::clamp(last_change / length, path_.min_increment, path_.max_increment);
  }
  while (state.control_increment >= path_.min_increment) {
    const double scale = state.control_increment * length / last_change;
    attempt.u = u + scale * (u - previous);
    attempt.level = level + scale * (level - level_previous);
    impose(boundary_conditions(attempt.level), attempt.u);
    attempt.control = {rates_, form, measure + state.control_increment * length};
    solve_first(newton, attempt, u, level, state.control_increment, path_.min_increment);
    if (cut_for_overshoot(newton, points, observer, attempt, state.step + 1,
                          state.control_increment, state.control_increment, path_.min_increment))
      continue;
    if (attempt.report.converged) settle_ruptures(newton, points, attempt, u, level);
    if (attempt.report.converged) return attempt;
    if (cut_after_failure(points, observer, state.step + 1, state.control_increment,
                          attempt.report))
      state.control_increment *= stepping_.cut_factor;
  }
  return attempt;
}

std::string BiaxialTest::stop_message(const MacroState& state, const StepAttempt& attempt) const {
  const std::string what = attempt.path_step ? "control increment " : "increment ";
  const double increment = attempt.path_step ? state.control_increment : state.increment;
  const double minimum = attempt.path_step ? path_.min_increment : stepping_.min_increment;
  const std::string cut = increment < minimum
                              ? "; the " + what + significant(increment) + " fell below " +
                                    (attempt.path_step ? "path.min_increment " : "min_increment ") +
                                    significant(minimum)
                              : std::string();
  return "load step " + std::to_string(state.step + 1) + " failed (" +
         failure_text(attempt.report) + ")" + cut + ": stopped at axial strain " +
         significant(state.axial_strain) + " after " + std::to_string(state.step) + " steps";
}

}  // namespace csm::macro
