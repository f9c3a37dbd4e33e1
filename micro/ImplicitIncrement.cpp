// The implicit VE increment: sub-increment by sub-increment (each solved in SubIncrement.cpp),
// stress-controlled components by a secant iteration, then the DEM's own test of the end state.
#include "micro/ImplicitIncrement.hpp"

#include "micro/CellRamp.hpp"
#include "micro/SubIncrement.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

namespace csm::micro {
namespace {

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
  if (const auto why = inadmissible_trial(ve, F, control)) {
    r.failure = *why;
    return r;
  }
  NeighbourList own(0.0);
  NeighbourList& candidates = list ? *list : own;
  // The DEM's skin, so a list carried between the two solvers stays valid.
  if (candidates.skin() != list_skin(ve)) candidates = NeighbourList(list_skin(ve));
  IncrementContext ctx{contact, dynamics, factors, candidates, 0, {}, {}};
  ve.grains.stop();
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
