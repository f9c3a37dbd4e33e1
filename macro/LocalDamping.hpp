#pragma once
/// Cundall's local (non-viscous) damping of the mesh's nodes under the explicit scheme: the law
/// the VEs' grains follow under dem.local_damping, per nodal dof, and like theirs acting on the
/// motion about the homogeneous one (free functions).
///
/// Each dof's unbalanced force f gets d = −α|f|·sgn(w), w its velocity less the specimen's
/// homogeneous motion v̄ + L̄(x − x̄) (the VE damps its grains' velocities less the cell's affine
/// motion). A ringing dof loses energy on every swing: in the half where f drives the swing it
/// pushes with (1 − α)|f|, in the half where it brakes with (1 + α)|f|, so a linear
/// oscillator's amplitude falls by √((1 − α)/(1 + α)) per half period, whatever its frequency.
/// The sign is the swing's, not the absolute velocity's: a dof carried along by the loading at
/// a steady velocity while it rings would otherwise be braked on the ringing's every half swing
/// and driven on none, a drag on the loading that lags the mesh behind it. The braking half
/// stiffens the swing by 1 + α: the stable step shrinks by √(1 + α).
#include <Eigen/Core>

namespace csm::macro {

/// d_i = −α|f_i|·sgn(w_i) (0 where w_i = 0) for the unbalanced forces f and velocities w.
[[nodiscard]] Eigen::VectorXd local_damping_force(const Eigen::VectorXd& unbalanced,
                                                  const Eigen::VectorXd& velocity, double alpha);

/// The homogeneous motion v̄ + L̄(x − x̄) at nodal positions x (dof 2n + i), with v̄ and x̄ the
/// mass-weighted means of the nodal velocities v and of x, and L̄ the mean velocity gradient.
[[nodiscard]] Eigen::VectorXd homogeneous_velocity(const Eigen::VectorXd& positions,
                                                   const Eigen::VectorXd& velocity,
                                                   const Eigen::VectorXd& mass,
                                                   const Eigen::Matrix2d& mean_gradient);

/// The stable limit of a mesh whose undamped limit is `undamped_step`, under damping α.
[[nodiscard]] double damped_stable_step(double undamped_step, double alpha);

}  // namespace csm::macro
