#pragma once
/// A synthetic run for the output tests: a structured Q8 mesh and a displacement field with a
/// straight shear band of known angle, from which every gp field follows analytically.
///
/// Displacement u(X) = -c·Y·e_y + g·h(s)·t, with t the band's unit direction (angle θ to the
/// horizontal), n its normal, s = (X - X_c)·n and h a tanh step of half-width w: the band is where
/// h' is large. Then F = I - c e_y⊗e_y + g·h'(s) t⊗n exactly, and e, Zc follow h'(s)/h'(0).
#include "comm/output/FieldSnapshot.hpp"

namespace csm::test {

/// The specimen and band geometry of a synthetic run.
struct SyntheticBand {
  double width = 0.05;  ///< specimen width (m)
  double height = 0.1;  ///< specimen height (m)
  int nx = 5;
  int ny = 10;
  double angle_deg = 51.0;    ///< band direction to the horizontal
  double half_width = 0.004;  ///< w of the tanh profile (m)
};

/// The nx x ny Q8 mesh of the rectangle [0, width] x [0, height] (team node/gp conventions).
[[nodiscard]] output::MeshView structured_q8_mesh(const SyntheticBand& band);

/// The snapshot of `step` with axial compression `compression` (c) and band slip `slip` (g, m).
[[nodiscard]] output::FieldSnapshot synthetic_snapshot(const SyntheticBand& band,
                                                       const output::MeshView& mesh,
                                                       std::int64_t step, double compression,
                                                       double slip);

}  // namespace csm::test
