// The Newton iteration of one implicit sub-increment (the grains K leaves out: LeftOutGrains.cpp).
#include "micro/SubIncrement.hpp"

#include "micro/CellRamp.hpp"
#include "micro/ContactLinearisation.hpp"
#include "micro/GrainStiffness.hpp"
#include "micro/LeftOutGrains.hpp"
#include "micro/QuasiStaticDriver.hpp"

#include <algorithm>
#include <cmath>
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

}  // namespace

/// Solves the equilibrium of `ve` moved from its state to the cell H_end; on success `ve` is
/// the end state, otherwise ctx.failure says why. With a `warm` start holding a solve, the
/// iteration starts from its grains and active set, otherwise from the affine motion and the
/// start's caps; the springs are loaded from the start either way. On success `warm` (if given)
/// holds this solve.
bool solve_sub_increment(VolumeElement& ve, const Eigen::Matrix2d& H_end, IncrementContext& ctx,
                         std::optional<WarmStart>* warm) {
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

}  // namespace csm::micro
