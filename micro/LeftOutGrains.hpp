#pragma once
/// Placing the grains the implicit increment's stiffness leaves out (rattlers, floating clusters).
#include "micro/IncrementForces.hpp"
#include "micro/VolumeElement.hpp"

#include <vector>

namespace csm::micro {

/// Grains without a contact in K (rattlers, floating clusters) keep their shape and orientation
/// in real space: each cluster of them (joined by bonds) follows its first grain,
/// which keeps its reduced position (the affine motion, and any earlier push), and a grain with
/// a single unbonded contact that presses it is moved out of that contact. Returns whether a
/// grain moved.
bool place_left_out_grains(VolumeElement& end, const VolumeElement& start,
                           const std::vector<bool>& left_out, const IncrementForces& forces,
                           double spin);

}  // namespace csm::micro
