#pragma once
/// The checks of a VE state read back from a file (VolumeElement::unflatten): the state must be
/// one csm could have written, so that a damaged or hand-made file is refused with its first
/// absurd value named instead of running, diverging or crashing. Stateless.
#include "micro/VolumeElement.hpp"

namespace csm::micro {

/// How far from its cell, in cell vectors, a restored grain's reduced position may lie. csm
/// never wraps s (VolumeElement.hpp), but a grain's fluctuation over a run is a few grain
/// sizes; at 10⁴ cells a reduced position still keeps 12 significant digits of its place.
inline constexpr double kMaxReducedPosition = 1.0e4;

/// Throws std::invalid_argument naming the first of: fewer than two grains, a non-finite
/// number (cell, reference cell, density, time, a grain's value, a contact's force or moment),
/// a density or radius <= 0, a reference cell with det <= 0, a grain farther than
/// kMaxReducedPosition from its cell, a grain whose centre lies inside another grain (a
/// penetration no contact law of the scene's range reaches).
void check_restored_state(const VolumeElement& ve);

}  // namespace csm::micro
