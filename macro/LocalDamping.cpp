// LocalDamping: Cundall's local damping of the mesh's dofs, the homogeneous motion it acts
// about, and its stable step.
#include "macro/LocalDamping.hpp"

#include <cmath>

namespace csm::macro {

Eigen::VectorXd local_damping_force(const Eigen::VectorXd& unbalanced,
                                    const Eigen::VectorXd& velocity, double alpha) {
  const Eigen::ArrayXd sign =
      (velocity.array() > 0.0).cast<double>() - (velocity.array() < 0.0).cast<double>();
  return (-alpha * unbalanced.array().abs() * sign).matrix();
}

Eigen::VectorXd homogeneous_velocity(const Eigen::VectorXd& positions,
                                     const Eigen::VectorXd& velocity, const Eigen::VectorXd& mass,
                                     const Eigen::Matrix2d& mean_gradient) {
  const auto nodes = positions.size() / 2;
  const auto per_node = [nodes](const Eigen::VectorXd& dofs) {
    return Eigen::Map<const Eigen::Matrix2Xd>(dofs.data(), 2, nodes);
  };
  const Eigen::Matrix2Xd x = per_node(positions), v = per_node(velocity), m = per_node(mass);
  const Eigen::Vector2d total = m.rowwise().sum();
  const Eigen::Vector2d mean_x = x.cwiseProduct(m).rowwise().sum().cwiseQuotient(total);
  const Eigen::Vector2d mean_v = v.cwiseProduct(m).rowwise().sum().cwiseQuotient(total);
  Eigen::VectorXd result(positions.size());
  Eigen::Map<Eigen::Matrix2Xd>(result.data(), 2, nodes) =
      (mean_gradient * (x.colwise() - mean_x)).colwise() + mean_v;
  return result;
}

double damped_stable_step(double undamped_step, double alpha) {
  return undamped_step / std::sqrt(1.0 + alpha);
}

}  // namespace csm::macro
