#pragma once
/// The touching (or bonded) pairs of one force evaluation, structure of arrays (owned by
/// ContactForces, refilled at every step): what the pair loop gathered per pair, and the contact
/// kinematics computed from it in one branch-free pass.
///
/// The pass is separate from the gathering and from the contact law so that its square root and
/// three divisions per pair run as vector instructions, independent pair after pair, instead of
/// one dependent chain per contact; every operation is the one the single loop did, in the same
/// order, so the results are bit for bit those of that loop (no contraction into fused
/// multiply-adds: the micro library is compiled with -ffp-contract=off).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace csm::micro {

struct TouchingPairs {
  /// Room for `capacity` pairs (the candidate count bounds the touching count).
  void resize(std::size_t capacity);

  /// Contact frame and increments of the first `count` pairs: d = |l|, n = l/d, t = ẑ × n,
  /// overlap r_i + r_j − d, ω_n = (v·t)/d, Δu_t = [ω_n (r_i + r_j) − (ω_i + w) r_i −
  /// (ω_j + w) r_j]·dt, Δθ_r = (ω_j − ω_i)·dt and v·n; `w` is the cell's affine spin.
  void kinematics(double w, double dt);

  std::size_t count = 0;
  std::vector<std::int32_t> pair;  ///< index into the candidate list
  // Gathered: branch l = x_j − x_i (nearest image), |l|², radii, relative velocity of j's
  // centre, spins.
  std::vector<double> lx, ly, d2, ri, rj, vx, vy, omega_i, omega_j;
  // Computed by kinematics().
  std::vector<double> nx, ny, overlap, dut, dtheta, vn;
};

}  // namespace csm::micro
