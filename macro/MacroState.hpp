#pragma once
/// The restartable state of the macro solve and the curve it has produced so far.
///
/// Plain data the driver exports after every converged step and can start from; comm/ writes
/// it into the checkpoint. Together with the committed material-point states it determines the
/// rest of the run bit for bit.
#include <cstdint>
#include <vector>

namespace csm::macro {

/// One converged load step of the biaxial test, geomechanics signs (compression positive).
struct CurveRow {
  int step = 0;
  double axial_strain = 0.0;       ///< -u_y(top)/height: > 0 in compression, < 0 in extension
  double q = 0.0;                  ///< sigma1 - sigma3 (< 0 in extension)
  double p = 0.0;                  ///< (sigma1 + sigma3)/2, the 2D mean stress of the plane
  double sigma1 = 0.0;             ///< axial stress: -(platen reaction)/(current top width), Pa
  double sigma3 = 0.0;             ///< the confining pressure, Pa
  double volumetric_strain = 0.0;  ///< -(A - A0)/A0 from the deformed boundary
  int newton_iterations = 0;       ///< of the converged attempt, its rupture passes included
  double wall_s = 0.0;             ///< wall time of the step, failed attempts included
  /// The VE work of the step, failed attempts included: DEM steps over all gps, and the gp
  /// evaluations that ran any (answers from a cached trial or a linearisation cost none).
  std::int64_t dem_steps = 0;
  std::int64_t dem_evaluations = 0;
  /// ‖R_free‖/‖f_boundary‖ of the accepted state (macro/OutOfBalance.hpp), and 1 when it met
  /// the equilibrium test (0 for a step accepted on its correction alone, and for the rows of
  /// a checkpoint written before csm measured it, whose ratio is NaN).
  double residual_ratio = 0.0;
  int equilibrium = 0;
  /// Rupture passes of the converged attempt (solver.max_rupture_passes): solves after the
  /// first that broke the bonds overloaded at the solution before solving again.
  int rupture_passes = 0;
  /// Negative eigenvalues of the symmetric part of the macro tangent on the free dofs at the
  /// accepted state (SnesNewton::negative_pivots; −1: undetermined). 0 while Hill's
  /// second-order work is positive. Read with the sign of the platen's change: a count that
  /// rises as the platen reverses is a limit point, one that rises while it goes on a
  /// bifurcation.
  int negative_pivots = 0;
  /// Under dem.solver implicit or auto: the gp evaluations the implicit increment answered,
  /// its Newton corrections, and the evaluations that fell back on dynamic relaxation (whose
  /// DEM steps are dem_steps). Failed attempts included, as dem_steps.
  std::int64_t implicit_evaluations = 0;
  std::int64_t implicit_iterations = 0;
  std::int64_t fallbacks = 0;
  /// Evaluations that avalanched and became their step's start (dem.avalanche_windows),
  /// failed attempts included: the accepted state of such a row depends on the iterate that met
  /// the avalanche, as a rupture set depends on the passes.
  std::int64_t avalanches = 0;
  /// Explicit scheme (0 under the implicit one): the time reached (s); the kinetic energy of the
  /// mesh, ½vᵀMv, and of the VEs' grain fluctuations, Σ_gp k_gp J_gp w_gp; the work of the
  /// external forces (confining pressure and supports) and of the internal ones since the start,
  /// all per unit thickness (J/m), and the work the mesh's damping (solver.local_damping)
  /// took out. Energy balance: external_work = internal_work + kinetic_energy + damping_work.
  double time = 0.0;
  double kinetic_energy = 0.0;
  double ve_kinetic_energy = 0.0;
  double external_work = 0.0;
  double internal_work = 0.0;
  double damping_work = 0.0;
  /// Explicit scheme with solver.settle_rows: the macro steps of the row's hold, the platen at
  /// rest at the row's strain while the specimen settled (among newton_iterations' macro steps).
  std::int64_t settle_steps = 0;
};

/// What the explicit scheme needs beyond the displacements to continue bit for bit: the nodal
/// velocities, accelerations and forces of the last macro step, its time step and the sums it
/// carries (empty vectors and zeros under the implicit scheme).
struct DynamicState {
  std::vector<double> velocities, accelerations;  ///< per dof, at the last macro step
  std::vector<double> internal_force;             ///< f_int per dof, at the last macro step
  std::vector<double> boundary_force;             ///< f_ext + support reactions, per dof
  std::vector<double> damping_force;              ///< the mesh's damping per dof (empty: undamped)
  double time = 0.0;                              ///< s
  double time_step = 0.0;                         ///< s, fixed at the start of the run
  double density = 0.0;                           ///< kg/m³ of the mesh, fixed at the start
  double external_work = 0.0, internal_work = 0.0;  ///< J/m since the start
  double damping_work = 0.0;                        ///< J/m the damping took out
  double next_output = 0.0;                         ///< axial strain of the next curve row
  std::int64_t macro_steps = 0;
  [[nodiscard]] bool started() const { return time_step > 0.0; }
};

struct MacroState {
  std::vector<double> displacements;  ///< nodal (u_x, u_y), dof 2n + i, last converged step
  /// The displacements one converged step earlier (empty before the second step): with the
  /// curve they give the last step's increment, which the secant predictor extrapolates.
  std::vector<double> previous_displacements;
  double axial_strain = 0.0;  ///< signed, as in CurveRow
  double increment = 0.0;     ///< next increment to try (axial strain magnitude)
  /// Under path following: the next control-strain increment to try (0: the last step's
  /// change of the measure).
  double control_increment = 0.0;
  int step = 0;                 ///< converged steps so far (explicit: curve rows so far)
  std::vector<CurveRow> curve;  ///< one row per converged step (explicit: per output interval)
  DynamicState dynamics;        ///< the explicit scheme's, empty under the implicit one
};

}  // namespace csm::macro
