#pragma once
/// Placing the grains the implicit increment's stiffness leaves out (rattlers, floating clusters).
#include "micro/IncrementForces.hpp"
#include "micro/VolumeElement.hpp"

#include <vector>

namespace csm::micro {

/// Grains without a contact in K (rattlers, floating clusters) keep their shape and orientation
/// in real space: each cluster of them (joined by the bonds of `forces`' last compute) follows
/// its first grain, which keeps its reduced position (the affine motion, and any earlier push).
/// A loose grain (no bond, and left out of K or touching nothing at `forces`' last compute:
/// its pairs lost, or left open by the grazing rule, since K was built) that overlaps exactly
/// one grain among `candidates` (sorted pairs of a valid Verlet list of `end`) is moved out of
/// it: it is tested on the positions as they are, after the last correction moved its
/// neighbours, so the next residual holds no force of it and the DEM's own test of the end
/// state sees none either. Returns whether a grain moved.
bool place_left_out_grains(VolumeElement& end, const VolumeElement& start,
                           const std::vector<bool>& left_out, const IncrementForces& forces,
                           double spin, const std::vector<IncrementForces::GrainPair>& candidates);

}  // namespace csm::micro
