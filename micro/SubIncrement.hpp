#pragma once
/// One sub-increment of the implicit VE increment (ImplicitIncrement.hpp): Newton on the grains'
/// fluctuations with the contact status corrected at each balanced iterate (internal to micro/;
/// value types and a stateless function).
#include "micro/ContactParameters.hpp"
#include "micro/GrainLu.hpp"
#include "micro/IncrementForces.hpp"
#include "micro/NeighbourList.hpp"
#include "micro/Settings.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>

namespace csm::micro {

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

/// Solves the equilibrium of `ve` moved from its state to the cell H_end; on success `ve` is
/// the end state, otherwise ctx.failure says why. With a `warm` start holding a solve, the
/// iteration starts from its grains and active set, otherwise from the affine motion and the
/// start's caps; the springs are loaded from the start either way. On success `warm` (if given)
/// holds this solve.
bool solve_sub_increment(VolumeElement& ve, const Eigen::Matrix2d& H_end, IncrementContext& ctx,
                         std::optional<WarmStart>* warm = nullptr);

}  // namespace csm::micro
