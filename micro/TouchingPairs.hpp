#pragma once
/// A block of the touching (or bonded) pairs of one force evaluation, structure of arrays (owned
/// by ContactForces, refilled block after block at every step): what the pair loop gathered per
/// pair, and the contact kinematics computed from it in one branch-free pass.
///
/// The pass is separate from the gathering and from the contact law so that its square root and
/// three divisions per pair run as vector instructions, independent pair after pair, instead of
/// one dependent chain per contact; every operation is the one the single loop did, in the same
/// order, so the results are bit for bit those of that loop (no contraction into fused
/// multiply-adds: the micro library is compiled with -ffp-contract=off).
#include <cstddef>
#include <cstdint>

namespace csm::micro {

struct TouchingPairs {
  /// Pairs per block: the arrays of a block take 14 kB, in the first-level cache, and being
  /// members of fixed size they are all addressed from one pointer (no register per array).
  static constexpr std::size_t kCapacity = 128;

  /// Contact frame and increments of the first `count` pairs: d = |l|, n = l/d, t = ẑ × n,
  /// overlap r_i + r_j − d, ω_n = (v·t)/d, Δu_t = [ω_n (r_i + r_j) − (ω_i + w) r_i −
  /// (ω_j + w) r_j]·dt, Δθ_r = (ω_j − ω_i)·dt and v·n; `w` is the cell's affine spin.
  void kinematics(double w, double dt);

  std::size_t count = 0;
  std::int32_t pair[kCapacity];  ///< index into the candidate list
  // Gathered: branch l = x_j − x_i (nearest image), radii, relative velocity of j's centre,
  // spins. |l|² is computed again by kinematics(): a store less per candidate in the scalar
  // gathering costs more than two products in the vector pass (measured).
  double lx[kCapacity], ly[kCapacity], ri[kCapacity], rj[kCapacity], vx[kCapacity], vy[kCapacity],
      omega_i[kCapacity], omega_j[kCapacity];
  // Computed by kinematics().
  double nx[kCapacity], ny[kCapacity], overlap[kCapacity], dut[kCapacity], dtheta[kCapacity],
      vn[kCapacity];
};

}  // namespace csm::micro
