// ExplicitDynamics: the central-difference loop of the explicit scheme, its start (density and
// stable step) and its curve rows.
#include "macro/ExplicitDynamics.hpp"

#include "macro/LocalDamping.hpp"
#include "macro/LumpedMass.hpp"
#include "macro/OutOfBalance.hpp"
#include "macro/PlatenRamp.hpp"
#include "macro/SettledRowPlaten.hpp"

#include <Eigen/LU>

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace csm::macro {

void ExplicitSettings::validate() const {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("ExplicitSettings: " + what);
  };
  require(strain_rate > 0.0 && std::isfinite(strain_rate), "strain_rate must be > 0");
  require(ramp_strain >= 0.0, "ramp_strain must be >= 0");
  require(safety > 0.0 && safety <= 1.0, "safety must lie in (0, 1]");
  require(time_step >= 0.0, "time_step must be >= 0");
  require(output_interval > 0.0, "output_interval must be > 0");
  require(solid_density > 0.0, "solid_density must be > 0");
  require(equilibrium_ratio > 0.0, "equilibrium_ratio must be > 0");
  require(local_damping >= 0.0 && local_damping < 1.0, "local_damping must lie in [0, 1)");
  require(mesh_mass_scale > 0.0 && std::isfinite(mesh_mass_scale), "mesh_mass_scale must be > 0");
  require(settle_damping >= 0.0 && settle_damping < 1.0, "settle_damping must lie in [0, 1)");
  require(settle_window >= 1, "settle_window must be >= 1");
  require(settle_max_steps >= settle_window, "settle_max_steps must be >= settle_window");
}

/// The working vectors of a run: the state of the last macro step and the sums since the last
/// row.
struct ExplicitDynamics::Step {
  Eigen::VectorXd u, v, a, f_int, f_ext, f_boundary, mass;
  Eigen::VectorXd damping;                    ///< the mesh's damping force (zero: undamped)
  Eigen::VectorXd reference;                  ///< the nodes' reference positions, per dof
  std::vector<PetscInt> fixed;                ///< the Dirichlet dofs
  Eigen::VectorXd fixed_at_zero, fixed_rate;  ///< their values at strain 0 and per unit strain
  std::vector<Tensor2> F;
  std::vector<PointResponse> responses;
  PlatenMotion platen;                                        ///< at the last macro step
  std::int64_t macro_steps = 0, dem_steps = 0, advances = 0;  ///< since the last row
  std::int64_t settle_steps = 0;                              ///< of the row's hold
  double largest_ratio = 0.0;
  std::chrono::steady_clock::time_point row_start = std::chrono::steady_clock::now();
};

namespace {

Eigen::VectorXd to_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
std::vector<double> to_std(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

/// The specimen's mean velocity gradient over a step: the gps' L weighted by their areas in the
/// mid-step configuration, w·det(½(F₀ + F₁)).
Tensor2 mean_velocity_gradient(const EquilibriumProblem& problem, const std::vector<Tensor2>& F0,
                               const std::vector<Tensor2>& F1, const std::vector<Tensor2>& L) {
  Tensor2 sum = Tensor2::Zero();
  double area = 0.0;
  for (std::size_t gp = 0; gp < L.size(); ++gp) {
    const double a =
        problem.geometry(int(gp / 4))[gp % 4].weight * (0.5 * (F0[gp] + F1[gp])).determinant();
    sum += a * L[gp];
    area += a;
  }
  return sum / area;
}

}  // namespace

ExplicitDynamics::ExplicitDynamics(const BiaxialTest& test, const ExplicitSettings& settings)
    : test_(test), settings_(settings) {
  settings_.validate();
}

ExplicitDynamics::StartMeasures ExplicitDynamics::measure_start(MaterialPoints& points) const {
  const EquilibriumProblem& problem = test_.problem();
  std::vector<PointResponse> responses;
  points.evaluate(std::vector<Tensor2>(points.size(), Tensor2::Identity()), true, responses);
  points.rollback();
  double void_ratio = 0.0;
  for (std::size_t gp = 0; gp < responses.size(); ++gp) {
    if (!responses[gp].ok)
      throw std::runtime_error("explicit scheme: gp " + std::to_string(gp) +
                               " failed at the start: " + responses[gp].failure);
    void_ratio += responses[gp].stats.void_ratio / static_cast<double>(responses.size());
  }
  StartMeasures m;
  m.density = settings_.mesh_mass_scale * settings_.solid_density / (1.0 + void_ratio);
  m.stable_step = stable_time_step(problem, m.density, responses);
  return m;
}

void ExplicitDynamics::begin(MaterialPoints& points, MacroState& state) const {
  const StartMeasures m = measure_start(points);
  DynamicState& d = state.dynamics;
  const double limit = damped_stable_step(m.stable_step, settings_.largest_damping());
  if (settings_.time_step > limit)
    throw TimeStepError("solver.time_step = " + std::to_string(settings_.time_step) +
                        " s is above the stable limit " + std::to_string(limit) +
                        " s of the mesh (2/omega_max with the lumped mass, over sqrt(1 + " +
                        "the mesh's damping, solver.local_damping or solver.settle_damping))");
  d.time_step = settings_.time_step > 0.0 ? settings_.time_step : settings_.safety * limit;
  d.density = m.density;
  d.next_output = settings_.output_interval;
  const auto n = state.displacements.size();
  d.velocities.assign(n, 0.0);
  d.accelerations.assign(n, 0.0);
  if (settings_.damped()) d.damping_force.assign(n, 0.0);
  // At rest in equilibrium: the start's internal force is the confining pressure's.
  const EquilibriumProblem& problem = test_.problem();
  const Eigen::VectorXd f_ext = problem.external_force(to_vector(state.displacements));
  d.internal_force = to_std(f_ext);
  d.boundary_force = d.internal_force;
}

double ExplicitDynamics::advance(MaterialPoints& points, Step& s, DynamicState& d,
                                 const PlatenMotion& motion, double damping) const {
  const EquilibriumProblem& problem = test_.problem();
  const double dt = d.time_step, t = d.time + dt;
  const Eigen::VectorXd u0 = s.u;
  const Eigen::VectorXd v_half = s.v + 0.5 * dt * s.a;
  s.u = u0 + dt * v_half;
  for (std::size_t k = 0; k < s.fixed.size(); ++k)
    s.u(s.fixed[k]) =
        s.fixed_at_zero(Eigen::Index(k)) + s.fixed_rate(Eigen::Index(k)) * motion.strain;
  const std::vector<Tensor2> F = problem.deformation_gradients(s.u);
  std::vector<Tensor2> L(F.size());
  for (std::size_t gp = 0; gp < F.size(); ++gp)
    L[gp] = (F[gp] - s.F[gp]) * (0.5 * (F[gp] + s.F[gp])).inverse() / dt;
  const bool damped = damping > 0.0;
  const Tensor2 mean_gradient =
      damped ? mean_velocity_gradient(problem, s.F, F, L) : Tensor2::Zero().eval();
  points.advance(L, dt, s.responses);
  for (std::size_t gp = 0; gp < s.responses.size(); ++gp) {
    const PointResponse& r = s.responses[gp];
    if (!r.ok)
      throw std::runtime_error("explicit step " + std::to_string(d.macro_steps + 1) +
                               " (t = " + std::to_string(t) + " s): gp " + std::to_string(gp) +
                               ": " + r.failure);
    s.dem_steps += r.stats.dem_steps;
  }
  s.advances += static_cast<std::int64_t>(s.responses.size());
  const Eigen::VectorXd f_int0 = s.f_int, f_boundary0 = s.f_boundary;
  s.F = F;
  s.f_int = problem.internal_force(s.responses);
  s.f_ext = problem.external_force(s.u);
  const Eigen::VectorXd unbalanced = s.f_ext - s.f_int;
  const Eigen::VectorXd damping0 = s.damping;
  if (damped) {
    // The swing of each dof: its velocity over the step less the homogeneous motion's, at the
    // mid-step positions.
    const Eigen::VectorXd positions = s.reference + 0.5 * (u0 + s.u);
    const Eigen::VectorXd swing =
        v_half - homogeneous_velocity(positions, v_half, s.mass, mean_gradient);
    s.damping = local_damping_force(unbalanced, swing, damping);
    for (const PetscInt dof : s.fixed) s.damping(dof) = 0.0;
  } else {
    s.damping.setZero();
  }
  s.a = (unbalanced + s.damping).cwiseQuotient(s.mass);
  s.v = v_half + 0.5 * dt * s.a;
  for (std::size_t k = 0; k < s.fixed.size(); ++k) {
    s.a(s.fixed[k]) = s.fixed_rate(Eigen::Index(k)) * motion.acceleration;
    s.v(s.fixed[k]) = s.fixed_rate(Eigen::Index(k)) * motion.rate;
  }
  // The boundary forces: the pressure on the free dofs, what the supports apply on the fixed.
  s.f_boundary = s.f_ext;
  for (const PetscInt dof : s.fixed) s.f_boundary(dof) = s.f_int(dof) + s.mass(dof) * s.a(dof);
  const Eigen::VectorXd du = s.u - u0;
  d.external_work += 0.5 * du.dot(f_boundary0 + s.f_boundary);
  d.internal_work += 0.5 * du.dot(f_int0 + s.f_int);
  if (settings_.damped()) d.damping_work -= 0.5 * du.dot(damping0 + s.damping);
  d.time = t;
  s.platen = motion;
  ++d.macro_steps;
  ++s.macro_steps;
  const double ratio = out_of_balance(s.f_int, s.f_ext, s.fixed).ratio();
  s.largest_ratio = std::max(s.largest_ratio, ratio);
  return ratio;
}

bool ExplicitDynamics::load_row(MaterialPoints& points, Step& s, DynamicState& d,
                                double final_strain) const {
  if (!settings_.settle_rows) {
    const PlatenRamp ramp(settings_.strain_rate, settings_.ramp_strain);
    do {
      advance(points, s, d, ramp.at(d.time + d.time_step), settings_.local_damping);
    } while (s.platen.strain < d.next_output && s.platen.strain < final_strain);
    return s.largest_ratio <= settings_.equilibrium_ratio;
  }
  const SettledRowPlaten row(settings_.strain_rate, d.time, s.platen.strain,
                             std::min(d.next_output, final_strain));
  while (d.time < row.end_time())
    advance(points, s, d, row.at(d.time + d.time_step), settings_.local_damping);
  return settle(points, s, d, row.at(row.end_time()));
}

bool ExplicitDynamics::settle(MaterialPoints& points, Step& s, DynamicState& d,
                              const PlatenMotion& rest) const {
  int quiet = 0;
  for (s.settle_steps = 0; s.settle_steps < settings_.settle_max_steps; ++s.settle_steps) {
    const double ratio = advance(points, s, d, rest, settings_.settle_damping);
    quiet = ratio <= settings_.equilibrium_ratio ? quiet + 1 : 0;
    if (quiet == settings_.settle_window) {
      ++s.settle_steps;
      return true;
    }
  }
  return false;
}

CurveRow ExplicitDynamics::record_row(Step& s, MacroState& state, bool equilibrium) const {
  DynamicState& d = state.dynamics;
  const double level = s.platen.strain;
  const Eigen::VectorXd reaction = s.f_int - s.f_ext + s.mass.cwiseProduct(s.a);
  CurveRow row = test_.measure_row(reaction, s.u, level);
  row.step = ++state.step;
  row.newton_iterations = static_cast<int>(s.macro_steps);
  row.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - s.row_start).count();
  row.dem_steps = s.dem_steps;
  row.dem_evaluations = s.advances;
  // The row's own state's ratio, as tools/check_equilibrium recomputes it from fields.h5; the
  // row is in equilibrium only when every macro step since the last row was (settle_rows:
  // every step of the window that ended its hold).
  row.residual_ratio = out_of_balance(s.f_int, s.f_ext, s.fixed).ratio();
  row.equilibrium = equilibrium ? 1 : 0;
  row.settle_steps = s.settle_steps;
  row.time = d.time;
  row.kinetic_energy = 0.5 * s.v.dot(s.mass.cwiseProduct(s.v));
  const EquilibriumProblem& problem = test_.problem();
  for (std::size_t gp = 0; gp < s.responses.size(); ++gp)
    row.ve_kinetic_energy += s.responses[gp].stats.kinetic_energy_density * s.F[gp].determinant() *
                             problem.geometry(int(gp / 4))[gp % 4].weight;
  row.external_work = d.external_work;
  row.internal_work = d.internal_work;
  row.damping_work = d.damping_work;
  state.axial_strain = row.axial_strain;
  state.displacements = to_std(s.u);
  state.curve.push_back(row);
  d.velocities = to_std(s.v);
  d.accelerations = to_std(s.a);
  d.internal_force = to_std(s.f_int);
  d.boundary_force = to_std(s.f_boundary);
  if (settings_.damped()) d.damping_force = to_std(s.damping);
  while (d.next_output <= level) d.next_output += settings_.output_interval;
  s.macro_steps = s.dem_steps = s.advances = s.settle_steps = 0;
  s.largest_ratio = 0.0;
  s.row_start = std::chrono::steady_clock::now();
  return row;
}

RunStatus ExplicitDynamics::run(MaterialPoints& points, BiaxialObserver& observer,
                                const std::optional<MacroState>& start) const {
  RunStatus status;
  status.state = start ? *start : test_.initial_state();
  MacroState& state = status.state;
  const StructuredMesh& mesh = test_.mesh();
  if (points.size() != static_cast<std::size_t>(mesh.gauss_point_count()) ||
      state.displacements.size() != static_cast<std::size_t>(mesh.dof_count()))
    throw std::invalid_argument(
        "ExplicitDynamics: the points or the start state do not fit "
        "the mesh");
  if (!state.dynamics.started()) begin(points, state);
  const DynamicState& d = state.dynamics;
  // The time step was chosen for the run's damping (its limit falls by √(1 + α)), and a damped
  // run's state carries the damping force: a restart keeps the damping on, or off.
  const bool damped = settings_.damped();
  if (damped == d.damping_force.empty())
    throw std::invalid_argument(
        std::string("solver.local_damping, solver.settle_rows: the start state's run was ") +
        (damped ? "undamped" : "damped") + ", and a restart cannot turn the mesh's damping " +
        (damped ? "on" : "off") + " (its time step was chosen for it)");
  Step s;
  s.u = to_vector(state.displacements);
  s.v = to_vector(d.velocities);
  s.a = to_vector(d.accelerations);
  s.f_int = to_vector(d.internal_force);
  s.f_boundary = to_vector(d.boundary_force);
  s.damping = damped ? to_vector(d.damping_force) : Eigen::VectorXd::Zero(s.u.size());
  if (s.damping.size() != s.u.size())
    throw std::invalid_argument(
        "ExplicitDynamics: the start state's damping force does not fit "
        "the mesh");
  s.f_ext = test_.problem().external_force(s.u);
  s.mass = lumped_mass(mesh, d.density);
  s.reference.resize(mesh.dof_count());
  for (int node = 0; node < mesh.node_count(); ++node)
    s.reference.segment<2>(2 * node) = mesh.node(node);
  const DirichletConditions at_zero = test_.boundary_conditions(0.0);
  const DirichletConditions at_one = test_.boundary_conditions(1.0);
  s.fixed = at_zero.dofs;
  s.fixed_at_zero = to_vector(at_zero.values);
  s.fixed_rate = to_vector(at_one.values) - s.fixed_at_zero;
  s.F = test_.problem().deformation_gradients(s.u);
  // A start or restart is at rest (the first row) or at a row (settle_rows: on the platen's
  // stop, exactly at the row's strain).
  s.platen = settings_.settle_rows
                 ? PlatenMotion{std::abs(state.axial_strain), 0.0, 0.0}
                 : PlatenRamp(settings_.strain_rate, settings_.ramp_strain).at(d.time);
  const double final_strain = test_.settings().final_axial_strain;
  while (s.platen.strain < final_strain) {
    const bool equilibrium = load_row(points, s, state.dynamics, final_strain);
    const CurveRow row = record_row(s, state, equilibrium);
    observer.on_step({row, state, mesh, s.u, s.F, s.responses, NewtonReport{}});
  }
  const std::string steps = std::to_string(d.macro_steps) + " explicit steps";
  return completed_run(std::move(status), observer, steps);
}

}  // namespace csm::macro
