// The implicit VE increment: Newton on the grains' equilibrium, sub-increment by sub-increment,
// with the contact status updated after each solve (the grains K leaves out: LeftOutGrains.cpp).
#include "micro/ImplicitIncrement.hpp"

#include "micro/CellRamp.hpp"
#include "micro/ContactLinearisation.hpp"
#include "micro/GrainStiffness.hpp"
#include "micro/IncrementForces.hpp"
#include "micro/LeftOutGrains.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

namespace csm::micro {
namespace {

/// A kept factorisation is used again while each correction divides the unbalanced force ratio
/// by at least this; a slower contraction (a changed status, a stiffer iterate) refactorises.
constexpr double kKeptFactorsContraction = 0.25;

/// A correction that raises the unbalanced force ratio is halved, at most this many times: the
/// contact forces are only piecewise smooth in the positions (a contact closing or opening, a
/// spring reaching its cap), and a full Newton step across a kink can chatter between two sides.
constexpr int kMaxStepHalvings = 6;

/// Where a solve of a sub-increment starts its iteration: the grains and active set of an
/// earlier solve of the same sub-increment to a nearby cell.
struct WarmStart {
  GrainArrays grains;
  IncrementForces::ActiveSet caps;
};

/// What one implicit solve shares over its sub-increments.
struct IncrementContext {
  const ContactParameters& contact;
  const DynamicsSettings& s;
  GrainLu& factors;
  NeighbourList& list;
  std::int64_t iterations = 0;
  std::string failure;
  Eigen::Matrix2d stress = Eigen::Matrix2d::Zero();  ///< at the last sub-increment's equilibrium
};

void stop_grains(GrainArrays& g) {
  for (auto* v : {&g.vx, &g.vy, &g.ax, &g.ay, &g.bx, &g.by, &g.omega, &g.alpha, &g.beta})
    std::fill(v->begin(), v->end(), 0.0);
}

/// Moves the free grains of `ve` by `fraction` of the correction q of K's unknowns.
void apply_correction(VolumeElement& ve, const GrainStiffness& K, const Eigen::MatrixXd& q,
                      double fraction) {
  const double scale = K.rotation_scale();
  const Eigen::Matrix2d H_inverse = ve.cell.inverse();
  auto& g = ve.grains;
  for (std::size_t k = 0; k < ve.grain_count(); ++k) {
    const int ux = K.free_index(k, 0), uy = K.free_index(k, 1), ur = K.free_index(k, 2);
    const Eigen::Vector2d w(ux >= 0 ? q(ux, 0) : 0.0, uy >= 0 ? q(uy, 0) : 0.0);
    const Eigen::Vector2d ds = H_inverse * (fraction * w);
    g.sx[k] += ds.x();
    g.sy[k] += ds.y();
    if (ur >= 0) g.theta[k] += fraction * q(ur, 0) / scale;
  }
}

/// Solves the equilibrium of `ve` moved from its state to the cell H_end; on success `ve` is
/// the end state, otherwise ctx.failure says why. With a `warm` start holding a solve, the
/// iteration starts from its grains and active set, otherwise from the affine motion and the
/// start's caps; the springs are loaded from the start either way. On success `warm` (if given)
/// holds this solve.
bool solve_sub_increment(VolumeElement& ve, const Eigen::Matrix2d& H_end, IncrementContext& ctx,
                         std::optional<WarmStart>* warm = nullptr) {
  const DynamicsSettings& s = ctx.s;
  const VolumeElement start = ve;
  const double spin = CellRamp(start.cell, H_end).spin();
  IncrementForces forces(start, ctx.contact);
  ve.cell = H_end;
  if (warm && *warm) {
    ve.grains = (*warm)->grains;
    forces.assume((*warm)->caps);
  }
  const double stress_floor = skeleton_stress_floor(ctx.contact.kn);
  const double force_floor = stress_floor * ve.mean_radius();
  std::optional<GrainStiffness> K;
  std::vector<bool> left_out;
  // The grains K leaves out move after every correction, on the positions it gave their
  // neighbours, so that no residual holds a force of theirs that K cannot answer.
  const auto place = [&] {
    if (ctx.list.needs_rebuild(ve.cell, ve.grains)) ctx.list.build(ve.cell, ve.grains);
    return place_left_out_grains(ve, start, left_out, forces, spin, ctx.list.pairs());
  };
  double last_ratio = 0.0;
  std::optional<Eigen::Matrix2d> last_stress;
  bool placed = false;  // the left-out grains were placed since K was built
  GrainArrays before;   // the grains the last correction started from
  Eigen::MatrixXd q;    // and that correction
  int halvings = 0;
  bool corrected = false;  // the grains moved by a correction since the last compute()
  for (int corrections = 0;;) {
    if (ctx.list.needs_rebuild(ve.cell, ve.grains)) ctx.list.build(ve.cell, ve.grains);
    forces.compute(ve, spin, ctx.list.pairs());
    const double ratio = std::max(forces.unbalanced_force_ratio(force_floor),
                                  forces.unbalanced_torque_ratio(force_floor));
    const Eigen::Matrix2d& stress = forces.stress();
    if (!stress.allFinite() || !std::isfinite(ratio)) {
      ctx.failure = "implicit increment: non-finite stress";
      return false;
    }
    const bool after_correction = std::exchange(corrected, false);
    if (after_correction && ratio > last_ratio && ratio > s.force_tolerance &&
        halvings < kMaxStepHalvings && corrections < s.implicit_max_iterations) {
      ve.grains = before;
      apply_correction(ve, *K, q, std::ldexp(1.0, -++halvings));
      place();
      corrected = true;
      ++corrections;
      ++ctx.iterations;
      continue;
    }
    halvings = 0;
    const bool balanced = last_stress && ratio <= s.force_tolerance &&
                          stress_settled(*last_stress, stress, s.stress_tolerance, stress_floor);
    // Balanced at the assumed caps: correct the active set, then the rupture set, and solve
    // again until neither changes.
    if (balanced && (forces.update_active_set() > 0 || forces.release_grazing_contacts() > 0 ||
                     (!s.hold_ruptures && forces.break_overloaded_bonds() > 0))) {
      K.reset();
      last_stress.reset();
      continue;
    }
    if (balanced) {
      forces.store_contacts(ve);
      ctx.stress = stress;
      if (warm) *warm = WarmStart{ve.grains, forces.active_set()};
      return true;
    }
    if (corrections == s.implicit_max_iterations) {
      ctx.failure = "implicit increment: no equilibrium within implicit_max_iterations = " +
                    std::to_string(s.implicit_max_iterations) + " (unbalanced force ratio " +
                    std::to_string(ratio) + ")";
      return false;
    }
    if (!K || (!placed && ratio > kKeptFactorsContraction * last_ratio)) {
      forces.store_contacts(ve);
      const std::vector<CapStatus> caps = forces.caps();
      std::vector<LinearisedContact> linearised = linearise_contacts(ve, ctx.contact, &caps);
      exclude_rattlers(linearised, ve.grain_count());
      exclude_floating_clusters(linearised, ve.grain_count());
      K.emplace(ve, linearised);
      left_out.assign(ve.grain_count(), true);
      for (const LinearisedContact& c : linearised) {
        if (c.status == ContactStatus::open) continue;
        left_out[static_cast<std::size_t>(c.i)] = left_out[static_cast<std::size_t>(c.j)] = false;
      }
      if (K->free_count() > 0 && !ctx.factors.factorise(K->matrix(), true)) {
        ctx.failure = "implicit increment: singular grain stiffness";
        return false;
      }
      if (place()) {
        placed = true;
        continue;
      }
    }
    placed = false;
    // K·q = R: the correction that balances the linearised out-of-balance forces.
    const double scale = K->rotation_scale();
    Eigen::MatrixXd residual = Eigen::MatrixXd::Zero(K->free_count(), 1);
    for (std::size_t g = 0; g < ve.grain_count(); ++g) {
      const double r[3] = {forces.fx()[g], forces.fy()[g], forces.torque()[g] / scale};
      for (int m = 0; m < 3; ++m)
        if (const int u = K->free_index(g, m); u >= 0) residual(u, 0) = r[m];
    }
    q = K->free_count() > 0 ? ctx.factors.solve(residual) : residual;
    before = ve.grains;
    apply_correction(ve, *K, q, 1.0);
    place();
    corrected = true;
    last_ratio = ratio;
    last_stress = stress;
    ++corrections;
    ++ctx.iterations;
  }
}

/// The controlled components' error against 10·stress_tolerance·max(|target|, ‖σ‖).
bool servo_met(const StressControl& control, const Eigen::Matrix2d& stress, double tolerance) {
  for (int k = 0; k < 4; ++k) {
    if (!control.controlled[k]) continue;
    const double target = control.target(k / 2, k % 2);
    const double scale = std::max(std::fabs(target), stress.norm());
    if (std::fabs(stress(k / 2, k % 2) - target) > 10.0 * tolerance * scale) return false;
  }
  return true;
}

/// The sub-increment to the cell F·H0 with the controlled components of F found by a secant
/// iteration per component (the first step from the control's compliance). Each trial is solved
/// from the sub-increment's start, its iteration started from the last trial's grains and
/// active set: the same equations, without finding the same statuses again round by round.
bool solve_controlled(VolumeElement& ve, Eigen::Matrix2d F, const StressControl& control,
                      IncrementContext& ctx) {
  const VolumeElement start = ve;
  Eigen::Vector4d slope_inverse = control.compliance;
  Eigen::Matrix2d last_F = F, last_stress = Eigen::Matrix2d::Zero();
  std::optional<WarmStart> warm;
  for (int trial = 0; trial < ctx.s.implicit_max_iterations; ++trial) {
    ve = start;
    if (!solve_sub_increment(ve, F * ve.reference_cell, ctx, &warm)) return false;
    const Eigen::Matrix2d stress = ctx.stress;
    if (servo_met(control, stress, ctx.s.stress_tolerance)) return true;
    Eigen::Matrix2d next = F;
    for (int k = 0; k < 4; ++k) {
      if (!control.controlled[k]) continue;
      const int i = k / 2, j = k % 2;
      const double dsigma = stress(i, j) - last_stress(i, j), dF = F(i, j) - last_F(i, j);
      if (trial > 0 && dsigma != 0.0 && dF != 0.0) slope_inverse[k] = dF / dsigma;
      next(i, j) += (control.target(i, j) - stress(i, j)) * slope_inverse[k];
    }
    last_F = F;
    last_stress = stress;
    F = next;
  }
  ctx.failure = "implicit increment: stress control not met within implicit_max_iterations";
  return false;
}

}  // namespace

VeResponse implicit_increment(VolumeElement& ve, const Eigen::Matrix2d& F,
                              const ContactParameters& contact, const DynamicsSettings& dynamics,
                              GrainLu& factors, const StressControl* control, NeighbourList* list) {
  VeResponse r;
  r.path = SolverPath::implicit;
  if (!F.allFinite() || F.determinant() <= 0.0) {
    r.failure = "the deformation gradient is not finite or has det F <= 0";
    return r;
  }
  NeighbourList own(0.0);
  NeighbourList& candidates = list ? *list : own;
  // The DEM's skin (ContactForces), so a list carried between the two solvers stays valid.
  if (candidates.skin() != 0.1 * ve.mean_radius())
    candidates = NeighbourList(0.1 * ve.mean_radius());
  IncrementContext ctx{contact, dynamics, factors, candidates, 0, {}, {}};
  stop_grains(ve.grains);
  const Eigen::Matrix2d H0 = ve.reference_cell;
  const CellRamp ramp(ve.cell, F * H0);
  // Sub-increments of at most implicit_substep in F (of the reference cell, as the macro
  // increments are given), not in the ramp's H_end·H⁻¹ − I: a macro increment of 5e-4 from a
  // compressed cell is one sub-increment, not two (up to the rounding of F, 1e-9 of a part).
  const double size = (F - ve.deformation_gradient()).norm();
  const int parts =
      std::max(1, static_cast<int>(std::ceil(size / dynamics.implicit_substep - 1.0e-9)));
  bool ok = true;
  for (int k = 1; k <= parts && ok; ++k) {
    const Eigen::Matrix2d H = ramp.at(static_cast<double>(k) / parts);
    if (control) {
      Eigen::Matrix2d F_sub = H * H0.inverse(), F_now = ve.deformation_gradient();
      for (int c = 0; c < 4; ++c)
        if (control->controlled[c]) F_sub(c / 2, c % 2) = F_now(c / 2, c % 2);
      ok = solve_controlled(ve, F_sub, *control, ctx);
    } else {
      ok = solve_sub_increment(ve, H, ctx);
    }
  }
  if (!ok) {
    r.failure = ctx.failure;
    r.implicit_iterations = ctx.iterations;
    return r;
  }
  r = measure(ve, contact, true);
  r.path = SolverPath::implicit;
  r.implicit_iterations = ctx.iterations;
  // The DEM's own test of the end state, which also sees the pairs the iteration left open.
  if (r.converged && !(r.unbalanced_force_ratio <= dynamics.force_tolerance)) {
    r.converged = false;
    r.failure = "implicit increment: the end state's unbalanced force ratio " +
                std::to_string(r.unbalanced_force_ratio) + " exceeds force_tolerance";
  }
  return r;
}

}  // namespace csm::micro
