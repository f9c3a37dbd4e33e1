#pragma once
/// The material-point contract: how the FEM sees the constitutive law at its Gauss points.
///
/// The macro side owns nothing of the material's history. Implementations own, per Gauss point
/// (gp), a committed state; `evaluate` computes trial responses from the committed state
/// (or, when the VEs are set to `dem.trial_start: last_trial`, from the step's last trial, so
/// that damage done by one Newton iterate stays for the next), `commit` adopts the last trial
/// of every gp, `rollback` discards the trials; under the explicit scheme `advance` moves the
/// committed states themselves. A repeated call at the same F may answer from
/// the last trial (a tangent asked after the stress). Implementations: analytical materials in
/// macro/ (for testing the FEM alone), the local and MPI farms of DEM volume elements in comm/.
#include <Eigen/Core>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace csm::macro {

/// Deformation gradient and stresses in 2D, row-major components (11, 12, 21, 22).
using Tensor2 = Eigen::Matrix2d;
/// A = ∂P/∂F with A(2*i+j, 2*k+l) = ∂P_ij/∂F_kl (indices 0-based).
using Tangent4 = Eigen::Matrix4d;

/// Micro statistics of one gp's trial (zeros for analytical materials).
struct MicroStatistics {
  double void_ratio = 0.0;
  double coordination = 0.0;             ///< contacts per grain, Z
  double cohesive_coordination = 0.0;    ///< bonded contacts per grain, Zc
  std::int64_t broken_bonds = 0;         ///< bonds broken since preparation
  double unbalanced_force_ratio = 0.0;   ///< at the end of the trial
  std::int64_t dem_steps = 0;            ///< DEM steps spent on this trial (tangent included)
  bool converged = true;                 ///< equilibrium reached within the step budget
  double wall_s = 0.0;                   ///< wall time of this trial
  std::int64_t implicit_iterations = 0;  ///< Newton corrections of its implicit increment
  bool implicit = false;   ///< answered by the implicit increment (dem.solver implicit or auto)
  bool fallback = false;   ///< the implicit increment failed and dynamic relaxation answered
  bool avalanche = false;  ///< the trial avalanched: its step's later trials start from it
  /// Largest rupture index ζ of the intact bonds at the end of a trial that holds its bonds
  /// (above 1: the trial overloads a bond, which the next rupture pass breaks); 0 otherwise.
  double largest_rupture_index = 0.0;
  /// Kinetic energy of the VE's grain fluctuations per unit current area (J/m³) at the end of an
  /// advance (explicit scheme); 0 for evaluations and for analytical materials.
  double kinetic_energy_density = 0.0;
};

/// The response of one gp to a trial deformation gradient.
struct PointResponse {
  Tensor2 cauchy = Tensor2::Zero();     ///< σ, tension positive (Pa)
  Tensor2 piola = Tensor2::Zero();      ///< P = J σ F⁻ᵀ (Pa)
  Tangent4 tangent = Tangent4::Zero();  ///< A = ∂P/∂F, valid when has_tangent
  bool has_tangent = false;
  MicroStatistics stats;
  /// False when the point could not produce a physical answer (a VE out of budget, a NaN):
  /// the FEM treats it as a failed trial and cuts the load step. `failure` says why.
  bool ok = true;
  std::string failure;
};

/// The set of material points of a mesh, evaluated as a batch (one call per Newton iteration).
class MaterialPoints {
 public:
  virtual ~MaterialPoints() = default;

  /// Number of gps; gp ids are 0..size()-1 (element-major, 4 gps per Q8 element).
  [[nodiscard]] virtual std::size_t size() const = 0;

  /// Trial evaluation of every gp at F_trial[gp], from its committed state. `out` is resized.
  virtual void evaluate(const std::vector<Tensor2>& F_trial, bool want_tangent,
                        std::vector<PointResponse>& out) = 0;

  /// The explicit scheme's step: every gp's committed state advances under the velocity
  /// gradient L[gp] for the time dt and becomes the new committed state (no trial: `commit` and
  /// `rollback` have nothing to do with it); `out` is resized and holds σ, P and the statistics
  /// at the end. Deterministic as evaluate. Materials without dynamics refuse it.
  virtual void advance(const std::vector<Tensor2>& /*L*/, double /*dt*/,
                       std::vector<PointResponse>& /*out*/) {
    throw std::logic_error("MaterialPoints::advance: this material has no explicit dynamics");
  }

  /// Adopt the last trial of every gp as its committed state (after a converged load step).
  virtual void commit() = 0;

  /// Discard every trial (after a failed load step); committed states are untouched.
  virtual void rollback() = 0;

  /// The rupture pass of a load step, for points whose trials hold their bonds intact
  /// (`dem.hold_ruptures`, set by `solver.max_rupture_passes` > 0): every bond whose rupture
  /// index exceeds 1 at the last trial breaks, in all gps at once, and later trials of the step
  /// start with it broken. Returns the number of bonds broken; materials without bonds break
  /// none. A `rollback` forgets the step's ruptures, a `commit` keeps them.
  virtual std::int64_t break_overloaded_bonds() { return 0; }

  /// After a failed attempt of a load step, before its rollback: until the next `commit`, a
  /// trial that avalanches (`dem.avalanche_windows`) is the start of its point's later trials
  /// in the step. Returns the number of points whose answers this changes: newly allowed, with
  /// a trial in the attempt that held long enough to be an avalanche (0 when all were allowed
  /// already, take no avalanches, or none held so long), so that the caller retries the same
  /// increment only when the retry is not the failed attempt again bit for bit.
  virtual std::int64_t allow_avalanche_starts() { return 0; }
};

}  // namespace csm::macro
