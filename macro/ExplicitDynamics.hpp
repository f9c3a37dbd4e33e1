#pragma once
/// The explicit scheme of the biaxial test: lumped-mass Q8 and central differences at the macro
/// scale, each gp's material point advancing its own dynamics under the gp's velocity gradient
/// (MaterialPoints::advance). No Newton, no tangent, no rupture pass: bonds break in the VEs'
/// dynamics in the order the loading brings them.
///
/// Borrows a BiaxialTest for what the two schemes share: mesh, assembly of ∫BᵀP, follower
/// confining pressure, boundary conditions (bottom and platen, smooth or rough) and the
/// measures of a curve row. The platen moves by PlatenRamp. Per macro step (velocity Verlet,
/// the central-difference scheme):
///   v½ = v + ½dt·a,  u₊ = u + dt·v½ (the platen's dofs prescribed),
///   L = (F₊ − F)·(½(F₊ + F))⁻¹/dt at each gp,  P₊ = advance(L, dt),
///   a₊ = M⁻¹(f₊ + d₊) on the free dofs, f₊ = f_ext(u₊) − f_int(P₊),  v₊ = v½ + ½dt·a₊,
/// with d₊ = −α|f₊|·sgn(w), w = v½ less the specimen's homogeneous motion, the mesh's local
/// damping (LocalDamping.hpp; α = 0: none, and nothing of it computed).
/// M is lumped (LumpedMass.hpp, HRZ) at the specimen's density, ρ_s/(1 + ē) with ē the gps'
/// mean void ratio at the start (ρ_s for a material that reports none), times mesh_mass_scale;
/// dt is the safety factor times the mesh's stable limit 2/ω_max from the gps' tangents at the
/// start (for VEs, the contact tangent: the stiffness of a fast, affine deformation), divided by
/// √(1 + α) for the damping, or a given step, refused above that limit. Both are fixed for the
/// run and kept in its checkpoints.
///
/// A curve row every output_interval of axial strain: the measures of the implicit rows, with
/// the platen reaction f_int − f_ext + M·a, the out-of-balance ratio ‖R_free‖/‖f_boundary‖ of
/// its state (f_int − f_ext on the free dofs: the inertia and the damping force), the energies
/// (the damping's work among them), and the macro steps (newton_iterations
/// column), DEM steps and gp advances since the last row. A row is in equilibrium when that
/// ratio is at most equilibrium_ratio at every macro step since the last row, or, with
/// settle_rows, at every step of the settle_window that ended the row's hold.
#include "macro/BiaxialObserver.hpp"
#include "macro/BiaxialTest.hpp"
#include "macro/MacroState.hpp"
#include "macro/MaterialPoints.hpp"
#include "macro/PlatenRamp.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

namespace csm::macro {

/// A time step the mesh cannot take (above its stable limit): bad input, named by its key.
struct TimeStepError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Settings of the explicit scheme (the scene's loading.* rate keys and solver.time_step_*).
struct ExplicitSettings {
  double strain_rate = 0.0;           ///< ε̇ after the start, 1/s, > 0
  double ramp_strain = 1.0e-3;        ///< axial strain over which the rate rises (PlatenRamp)
  double safety = 0.5;                ///< dt = safety · 2/ω_max, in (0, 1]
  double time_step = 0.0;             ///< s; > 0: this step, refused above 2/ω_max
  double output_interval = 5.0e-4;    ///< axial strain between curve rows, > 0
  double solid_density = 2650.0;      ///< ρ_s, kg/m³
  double equilibrium_ratio = 1.0e-2;  ///< largest inertia ratio of a row in equilibrium
  double local_damping = 0.0;         ///< α of the mesh's local damping, in [0, 1)
  /// The mesh's lumped mass over the specimen's, > 0. The mesh alone: the material points keep
  /// their own inertia, so below 1 the mesh is nearer its quasi-static path at a given rate.
  double mesh_mass_scale = 1.0;
  /// Settled rows: the platen stops at each row's strain (SettledRowPlaten) and stays while the
  /// mesh is damped by settle_damping, until the ratio has stayed at most equilibrium_ratio for
  /// settle_window macro steps in a row, or for settle_max_steps (the row is then recorded out
  /// of equilibrium). false: the platen moves on, and a row is its moment's state.
  bool settle_rows = false;
  double settle_damping = 0.7;            ///< α of the mesh's damping while it settles, [0, 1)
  int settle_window = 500;                ///< macro steps, >= 1
  std::int64_t settle_max_steps = 20000;  ///< macro steps of one hold, >= settle_window

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
  /// The largest α the mesh's damping takes in the run (the stable step is divided by √(1 + α)).
  [[nodiscard]] double largest_damping() const {
    return settle_rows ? std::max(local_damping, settle_damping) : local_damping;
  }
  /// Whether the run's state carries the mesh's damping force.
  [[nodiscard]] bool damped() const { return largest_damping() > 0.0; }
};

class ExplicitDynamics {
 public:
  /// Borrows `test` (it must outlive this); validates the settings.
  ExplicitDynamics(const BiaxialTest& test, const ExplicitSettings& settings);

  /// Loads to the test's final_axial_strain from `start` (default: the unloaded state at
  /// rest). The points' committed states must match `start`. Throws std::invalid_argument on
  /// a time step above the limit, mismatched sizes or a start state whose run was damped where
  /// this one is not (or the reverse), std::runtime_error when a gp fails.
  RunStatus run(MaterialPoints& points, BiaxialObserver& observer,
                const std::optional<MacroState>& start = std::nullopt) const;

  /// The stable limit 2/ω_max (s) and the mesh's density (the specimen's times mesh_mass_scale)
  /// for `points` at rest at F = I (one evaluation with tangents, rolled back).
  struct StartMeasures {
    double stable_step = 0.0;
    double density = 0.0;
  };
  [[nodiscard]] StartMeasures measure_start(MaterialPoints& points) const;

 private:
  struct Step;  // the working vectors of one run (ExplicitDynamics.cpp)
  void begin(MaterialPoints& points, MacroState& state) const;
  /// One macro step to the platen's `motion` at d.time + dt, the mesh damped by `damping`;
  /// returns the new state's ratio ‖R_free‖/‖f_boundary‖.
  double advance(MaterialPoints& points, Step& s, DynamicState& d, const PlatenMotion& motion,
                 double damping) const;
  /// Advances until the platen's row ends (settle_rows: and the specimen has settled); returns
  /// whether the row is in equilibrium.
  bool load_row(MaterialPoints& points, Step& s, DynamicState& d, double final_strain) const;
  bool settle(MaterialPoints& points, Step& s, DynamicState& d, const PlatenMotion& rest) const;
  CurveRow record_row(Step& s, MacroState& state, bool equilibrium) const;

  const BiaxialTest& test_;
  ExplicitSettings settings_;
};

}  // namespace csm::macro
