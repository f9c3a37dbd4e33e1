// BiaxialTest: the run of a biaxial test (its boundary conditions, the measures of a row, the
// loop over load steps and their commits); the attempts of one step are in BiaxialStep.cpp.
#include "macro/BiaxialTest.hpp"

#include "macro/SpecimenMeasures.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <utility>

namespace csm::macro {

namespace {
const BiaxialSettings& validated(const BiaxialSettings& s) {
  s.validate();
  return s;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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
  return measure_row(newton.full_residual(), u, level);
}

CurveRow BiaxialTest::measure_row(const Eigen::VectorXd& reaction, const Eigen::VectorXd& u,
                                  double level) const {
  const auto& top = mesh_.top_nodes();
  const double platen_force = sum_component(reaction, top, 1);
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
  row.avalanches = cost.avalanches;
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
                       iterations0 = newton.implicit_iterations(), fallbacks0 = newton.fallbacks(),
                       avalanches0 = newton.avalanches();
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
                        newton.fallbacks() - fallbacks0,
                        newton.avalanches() - avalanches0};
    const CurveRow row = record_step(attempt, newton, cost, state);
    observer.on_step(
        {row, state, mesh_, u, newton.deformation_gradients(), newton.responses(), attempt.report});
  }
  const std::string steps = std::to_string(state.step) + " steps";
  return completed_run(std::move(status), observer, steps);
}

}  // namespace csm::macro
