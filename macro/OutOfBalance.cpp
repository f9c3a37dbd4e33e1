#include "macro/OutOfBalance.hpp"

#include <algorithm>
#include <limits>

namespace csm::macro {

double OutOfBalance::ratio() const {
  if (boundary_norm > 0.0) return free_norm / boundary_norm;
  return free_norm > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
}

bool OutOfBalance::within(double rtol, double atol) const {
  return free_norm <= std::max(rtol * boundary_norm, atol);
}

OutOfBalance out_of_balance(const Eigen::VectorXd& internal, const Eigen::VectorXd& external,
                            const std::vector<PetscInt>& dirichlet_dofs) {
  Eigen::VectorXd free = internal - external;
  Eigen::VectorXd boundary = external;
  for (const PetscInt d : dirichlet_dofs) {
    const auto dof = static_cast<Eigen::Index>(d);
    free(dof) = 0.0;
    boundary(dof) = internal(dof);
  }
  return {free.norm(), boundary.norm()};
}

}  // namespace csm::macro
