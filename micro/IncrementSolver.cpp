#include "micro/IncrementSolver.hpp"

#include "micro/ImplicitIncrement.hpp"

#include <optional>
#include <utility>

namespace csm::micro {

VeResponse solve_increment(VolumeElement& ve, const Eigen::Matrix2d& F,
                           const ContactParameters& contact, const DynamicsSettings& dynamics,
                           GrainLu& factors, const StressControl* control, NeighbourList* list,
                           const Eigen::VectorXd* fluctuation) {
  if (dynamics.solver == VeSolver::dynamic)
    return drive_to(ve, F, contact, dynamics, control, list, fluctuation);
  const bool fallback = dynamics.solver == VeSolver::automatic;
  std::optional<VolumeElement> start;
  std::optional<NeighbourList> start_list;
  if (fallback) {
    start = ve;
    if (list) start_list = *list;
  }
  const VeResponse implicit = implicit_increment(ve, F, contact, dynamics, factors, control, list);
  if (implicit.converged || !fallback) return implicit;
  ve = std::move(*start);
  if (list) *list = std::move(*start_list);
  VeResponse r = drive_to(ve, F, contact, dynamics, control, list, fluctuation);
  r.implicit_iterations = implicit.implicit_iterations;
  r.path = SolverPath::fallback;
  return r;
}

}  // namespace csm::micro
