#pragma once
/// Quasi-static driving of a VE to a target deformation gradient: constant-rate ramp, then hold
/// to equilibrium (stateless functions; the caller owns the VE, which is advanced in place).
///
/// The cell goes from its current H_c to H_t = F·H0 along H(τ) = R(τφ)·(I + τ(U − I))·H_c,
/// with ΔF = H_t H_c⁻¹ = R(φ)U its polar decomposition, so an imposed rotation is rigid all
/// along. Gear ramps over n = max(min_steps, |ΔF − I|/(ε̇ dt)) steps with ε̇ = I·√(σ/ρ)/⟨a⟩ (σ the
/// current mean stress magnitude); FIRE ramps over min_steps (its time is fictitious). Then the
/// cell is held until, over each hold window, the stress changes by less than stress_tolerance
/// (relative to ‖σ‖, or to the skeleton floor 1e-4·kn when ‖σ‖ is below it) and the unbalanced
/// force ratio (against the mean contact force, or the floor's 1e-4·kn·⟨a⟩ when that is larger)
/// is below force_tolerance, or max_steps are spent.
#include "micro/ContactParameters.hpp"
#include "micro/NeighbourList.hpp"
#include "micro/Settings.hpp"
#include "micro/VeResponse.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>

namespace csm::micro {

class ContactForces;

/// Mixed control: components k = 2i+j of F that a proportional servo adjusts, each step, so
/// that the Cauchy component σ_ij reaches its target: ΔF_k = gain·(target − σ_ij)·compliance_k.
/// Held to within 10·stress_tolerance of max(|target|, ‖σ‖) at equilibrium.
struct StressControl {
  std::array<bool, 4> controlled{false, false, false, false};
  Eigen::Matrix2d target = Eigen::Matrix2d::Zero();      ///< Pa, tension positive
  Eigen::Vector4d compliance = Eigen::Vector4d::Zero();  ///< estimate of ∂F_k/∂σ_k (1/Pa)
  double gain = 0.1;  ///< fraction of the error corrected per step
};

/// Largest time_step_factor α accepted for Gear on `ve`: ω_max·dt < √2 with a Gershgorin bound
/// of the stiffest mode of a packing with at most 6 contacts per grain, its rolling springs on
/// its smallest grain included (docs/micro.md).
double max_time_step_factor(const ContactParameters& contact, const VolumeElement& ve);

/// "time_step_factor α is at or beyond the Gear stability limit α_max" when α ≥
/// max_time_step_factor(contact, ve), else nothing: the one check of drive_to, the explicit
/// advance and the preparation, each prefixing its own context.
std::optional<std::string> unstable_time_step(double alpha, const ContactParameters& contact,
                                              const VolumeElement& ve);

/// The stress scale of a VE that has lost its load-bearing skeleton (no contacts, or a few
/// rattling clusters): 1e-4·kn, the stress of a 1e-4 overlap. Below it, a relative stress test
/// would ask a near-empty VE (a band VE at Z ≈ 1 carries kPa) for ever smaller fluctuations.
double skeleton_stress_floor(double kn);

/// The hold test's stress part: ‖current − previous‖ / max(‖current‖, floor) < tolerance.
bool stress_settled(const Eigen::Matrix2d& previous, const Eigen::Matrix2d& current,
                    double tolerance, double floor);

/// dt = α·√(m_min/kn) of this VE.
double time_step(const VolumeElement& ve, const ContactParameters& contact, double alpha);

/// Why no solver can drive `ve` to F·H0, or nothing: F not finite, det F <= 0, or, for an F
/// prescribed whole (no `control`), a target cell too narrow for the grains' neighbour search
/// (narrow_cell), which a diverging Newton iterate of the macro solve can ask for. Both solvers
/// answer such a trial as a failed evaluation at once, so the macro side cuts the step instead
/// of the run ending. The end cell decides for the whole ramp: between its two ends the
/// CellRamp path was never narrower than both (18 313 random pairs of cells, 201 points each,
/// a scratch check). Under a servo the end cell is not known before the run: a cell that
/// narrows that far on the way still throws (csm ve exits 1, naming it).
std::optional<std::string> inadmissible_trial(const VolumeElement& ve, const Eigen::Matrix2d& F,
                                              const StressControl* control);

/// Drives `ve` to F·H0 and holds it to equilibrium. Components under `control` follow their
/// servo instead of F. With `list`, the run starts from that Verlet list of the VE's grains
/// (ContactForces) and leaves its last one there; a failed run may leave it empty. With
/// `fluctuation` (3 per grain: the reduced position change ds and the rotation dθ predicted at
/// F, as grain_fluctuation_rates·dF), a Gear run starts the grains moving along it at the
/// ramp's pace, ds/(n_ramp·dt), and stops them where the ramp ends: grains that follow the
/// linearised response arrive near their balance instead of lagging the cell from rest. Never
/// throws on physics: a failure comes back in the response, at once (no DEM step, `ve`
/// untouched) for an inadmissible trial or when the ramp alone would exceed max_steps.
VeResponse drive_to(VolumeElement& ve, const Eigen::Matrix2d& F, const ContactParameters& contact,
                    const DynamicsSettings& dynamics, const StressControl* control = nullptr,
                    NeighbourList* list = nullptr, const Eigen::VectorXd* fluctuation = nullptr);

/// Fills σ, P (at the VE's F), e, Z, Zc, broken bonds and the unbalanced force ratio of `r`
/// from the VE and the forces of its last compute().
void fill_statistics(VeResponse& r, const VolumeElement& ve, const ContactForces& forces);

/// Response of the VE as it stands (forces recomputed without moving anything). With
/// `hold_bonds`, bonds whose ζ exceeds 1 stay intact (held ruptures); otherwise they break.
VeResponse measure(VolumeElement& ve, const ContactParameters& contact, bool hold_bonds = false);

}  // namespace csm::micro
