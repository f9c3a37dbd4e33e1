#include "macro/BiaxialTest.hpp"

#include "macro/SpecimenMeasures.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

namespace csm::macro {

namespace {
const BiaxialSettings& validated(const BiaxialSettings& s) {
  s.validate();
  return s;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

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

std::string failure_text(const NewtonReport& report) {
  return report.failure.empty() ? report.reason : report.reason + ", " + report.failure;
}
}  // namespace

BiaxialTest::BiaxialTest(const BiaxialSettings& settings, const LoadStepping& stepping,
                         const PathFollowing& path)
    : settings_(validated(settings)),
      stepping_(stepping),
      path_(path),
      mesh_(settings.width, settings.height, settings.nx, settings.ny),
      problem_(mesh_),
      reference_area_(
          enclosed_area(mesh_, mesh_.boundary_loop(), Eigen::VectorXd::Zero(mesh_.dof_count()))) {
  stepping_.validate();
  path_.validate(settings_);
  if (path_following()) measure_ = control_measure(mesh_, path_, sign());
  // The platen displacement λ (m) moves the top face: value_d(λ) = value_d(0) + rate_d·λ.
  const DirichletConditions at_zero = boundary_conditions(0.0);
  const DirichletConditions at_one = boundary_conditions(1.0 / settings_.height);
  for (std::size_t d = 0; d < at_zero.values.size(); ++d) {
    rates_.push_back(at_one.values[d] - at_zero.values[d]);
  }
  problem_.add_pressure({mesh_.left_edges(), settings.confining_pressure});
  problem_.add_pressure({mesh_.right_edges(), settings.confining_pressure});
}

MacroState BiaxialTest::initial_state() const {
  MacroState state;
  state.displacements.assign(static_cast<std::size_t>(mesh_.dof_count()), 0.0);
  state.increment = stepping_.initial_increment;
  return state;
}

DirichletConditions BiaxialTest::boundary_conditions(double level) const {
  DirichletConditions bc;
  auto fix = [&bc](int node, int component, double value) {
    bc.dofs.push_back(2 * node + component);
    bc.values.push_back(value);
  };
  const double top_uy = -sign() * level * settings_.height;
  const bool rough = settings_.platen == PlatenFriction::rough;
  const auto& bottom = mesh_.bottom_nodes();
  for (int n : bottom) fix(n, 1, 0.0);
  for (int n : mesh_.top_nodes()) fix(n, 1, top_uy);
  if (rough) {
    for (int n : bottom) fix(n, 0, 0.0);
    for (int n : mesh_.top_nodes()) fix(n, 0, 0.0);
  } else {
    fix(bottom[bottom.size() / 2], 0, 0.0);  // the bottom-centre node keeps the test symmetric
  }
  return bc;
}

// The platen force is the residual summed over the top nodes' y dofs: the force the platen
// exerts on the specimen (negative in compression).
CurveRow BiaxialTest::measure(const SnesNewton& newton, const Eigen::VectorXd& u,
                              double level) const {
  const auto& top = mesh_.top_nodes();
  const double platen_force = sum_component(newton.full_residual(), top, 1);
  const double top_width = (mesh_.node(top.back()) + u.segment<2>(2 * top.back()))(0) -
                           (mesh_.node(top.front()) + u.segment<2>(2 * top.front()))(0);
  const double area = enclosed_area(mesh_, mesh_.boundary_loop(), u);
  CurveRow row;
  row.axial_strain = sign() * level;
  row.sigma3 = settings_.confining_pressure;
  row.sigma1 = -platen_force / top_width;
  row.q = row.sigma1 - row.sigma3;
  row.p = 0.5 * (row.sigma1 + row.sigma3);
  row.volumetric_strain = -(area - reference_area_) / reference_area_;
  return row;
}

void BiaxialTest::check_start(const MaterialPoints& points, const MacroState& state) const {
  if (points.size() != static_cast<std::size_t>(mesh_.gauss_point_count())) {
    throw std::invalid_argument("BiaxialTest: " + std::to_string(points.size()) +
                                " material points for a mesh of " +
                                std::to_string(mesh_.gauss_point_count()) + " Gauss points");
  }
  if (state.displacements.size() != static_cast<std::size_t>(mesh_.dof_count())) {
    throw std::invalid_argument(
        "BiaxialTest: start state has " + std::to_string(state.displacements.size()) +
        " displacements for a mesh of " + std::to_string(mesh_.dof_count()) + " dofs");
  }
  if (!state.previous_displacements.empty() &&
      state.previous_displacements.size() != state.displacements.size()) {
    throw std::invalid_argument(
        "BiaxialTest: start state has " + std::to_string(state.previous_displacements.size()) +
        " previous displacements for a mesh of " + std::to_string(mesh_.dof_count()) + " dofs");
  }
  if (!(state.increment > 0.0)) {
    throw std::invalid_argument("BiaxialTest: start state has a non-positive increment");
  }
}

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

// Tries state.increment, cutting it after each failure, until a step converges or the
// increment falls below min_increment. The last step is trimmed to land on the final strain.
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
    solve_attempt(newton, attempt, u, level);
    attempt.rupture_passes = 0;
    if (attempt.report.converged) settle_ruptures(newton, points, attempt, u, level);
    if (attempt.report.converged) return attempt;
    points.rollback();
    observer.on_failed_attempt({state.step + 1, attempt.level - level, failure_text(attempt.report),
                                attempt.report.iterates});
    state.increment *= stepping_.cut_factor;
  }
  return attempt;
}

// The secant predictor in (u, λ) scaled to the control increment: the measure is linear, so the
// prediction meets the step's target and the Newton corrections keep it. A measure that did
// not grow over the last step cannot be extrapolated: the attempt fails, naming it.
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
    solve_attempt(newton, attempt, u, level);
    attempt.rupture_passes = 0;
    if (attempt.report.converged) settle_ruptures(newton, points, attempt, u, level);
    if (attempt.report.converged) return attempt;
    points.rollback();
    observer.on_failed_attempt({state.step + 1, state.control_increment,
                                failure_text(attempt.report), attempt.report.iterates});
    state.control_increment *= stepping_.cut_factor;
  }
  return attempt;
}

std::string BiaxialTest::stop_message(const MacroState& state, const StepAttempt& attempt) const {
  const std::string what = attempt.path_step ? "control increment " : "increment ";
  const double increment = attempt.path_step ? state.control_increment : state.increment;
  const double minimum = attempt.path_step ? path_.min_increment : stepping_.min_increment;
  const std::string cut = increment < minimum
                              ? "; the " + what + std::to_string(increment) + " fell below " +
                                    (attempt.path_step ? "path.min_increment " : "min_increment ") +
                                    std::to_string(minimum)
                              : std::string();
  return "load step " + std::to_string(state.step + 1) + " failed (" +
         failure_text(attempt.report) + ")" + cut + ": stopped at axial strain " +
         std::to_string(state.axial_strain) + " after " + std::to_string(state.step) + " steps";
}

CurveRow BiaxialTest::record_step(const StepAttempt& attempt, const SnesNewton& newton,
                                  const StepCost& cost, MacroState& state) const {
  CurveRow row = measure(newton, attempt.u, attempt.level);
  row.step = ++state.step;
  row.newton_iterations = attempt.report.iterations;
  row.wall_s = cost.wall_s;
  row.dem_steps = cost.dem_steps;
  row.dem_evaluations = cost.dem_evaluations;
  row.implicit_evaluations = cost.implicit_evaluations;
  row.implicit_iterations = cost.implicit_iterations;
  row.fallbacks = cost.fallbacks;
  row.residual_ratio = attempt.report.residual_ratio;
  // A state that depends on the path of the iterates is no solution for its F, however small
  // its residual: the rows of trials from the last trial are never marked in equilibrium.
  row.equilibrium = attempt.report.equilibrium && !stepping_.path_dependent_trials ? 1 : 0;
  row.rupture_passes = attempt.rupture_passes;
  row.negative_pivots = attempt.negative_pivots;
  state.axial_strain = row.axial_strain;
  state.previous_displacements = state.displacements;
  state.displacements.assign(attempt.u.data(), attempt.u.data() + attempt.u.size());
  state.curve.push_back(row);
  // Easy: at most easy_iterations per solve of the step. Judged on the sum over the rupture
  // passes' solves, a step that breaks bonds would never count as easy, and every cut after an
  // exhausted pass would be for good: the increment could only shrink.
  const bool easy =
      attempt.report.iterations <= stepping_.easy_iterations * (attempt.rupture_passes + 1);
  if (easy && attempt.path_step) {
    state.control_increment =
        std::min(state.control_increment * stepping_.growth_factor, path_.max_increment);
  } else if (easy) {
    state.increment = std::min(state.increment * stepping_.growth_factor, stepping_.max_increment);
  }
  return row;
}

RunStatus BiaxialTest::run(MaterialPoints& points, BiaxialObserver& observer,
                           const std::optional<MacroState>& start) {
  RunStatus status;
  status.state = start ? *start : initial_state();
  MacroState& state = status.state;
  check_start(points, state);
  state.increment = std::clamp(state.increment, stepping_.min_increment, stepping_.max_increment);
  if (state.control_increment > 0.0) {
    state.control_increment =
        std::clamp(state.control_increment, path_.min_increment, path_.max_increment);
  }
  NewtonSettings newton_settings = stepping_.newton();
  newton_settings.path_following = path_following();
  SnesNewton newton(problem_, points, newton_settings);
  Eigen::VectorXd u =
      Eigen::Map<const Eigen::VectorXd>(state.displacements.data(), mesh_.dof_count());
  double level = sign() * state.axial_strain;
  while (level < settings_.final_axial_strain) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::int64_t dem_steps0 = newton.dem_steps(), dem_evaluations0 = newton.dem_evaluations();
    const std::int64_t implicit0 = newton.implicit_evaluations(),
                       iterations0 = newton.implicit_iterations(), fallbacks0 = newton.fallbacks();
    const bool path_step = path_following() && state.previous_displacements.size() ==
                                                   static_cast<std::size_t>(u.size());
    StepAttempt attempt = path_step ? solve_path_step(newton, points, observer, state, u, level)
                                    : solve_step(newton, points, observer, state, u, level);
    if (!attempt.report.converged) {
      status.outcome = RunOutcome::step_too_small;
      status.message = stop_message(state, attempt);
      observer.on_stop(status);
      return status;
    }
    attempt.negative_pivots = newton.negative_pivots(boundary_conditions(attempt.level), attempt.u);
    points.commit();
    u = attempt.u;
    level = attempt.level;
    const StepCost cost{seconds_since(t0),
                        newton.dem_steps() - dem_steps0,
                        newton.dem_evaluations() - dem_evaluations0,
                        newton.implicit_evaluations() - implicit0,
                        newton.implicit_iterations() - iterations0,
                        newton.fallbacks() - fallbacks0};
    const CurveRow row = record_step(attempt, newton, cost, state);
    observer.on_step(
        {row, state, mesh_, u, newton.deformation_gradients(), newton.responses(), attempt.report});
  }
  status.outcome = RunOutcome::completed;
  status.message = "reached the final axial strain " + std::to_string(state.axial_strain) + " in " +
                   std::to_string(state.step) + " steps";
  observer.on_stop(status);
  return status;
}

}  // namespace csm::macro
