#include "micro/CondensedTangent.hpp"

#include "micro/ContactLinearisation.hpp"
#include "micro/GrainStiffness.hpp"
#include "micro/RelaxedFluctuations.hpp"

#include <Eigen/LU>

namespace csm::micro {
namespace {

/// The fluctuations of the two grains of c per unit dF (rows as ContactKinematics' columns).
Eigen::Matrix<double, 6, 4> grain_fluctuations(const GrainStiffness& K, const Eigen::MatrixXd& X,
                                               const LinearisedContact& c) {
  Eigen::Matrix<double, 6, 4> local = Eigen::Matrix<double, 6, 4>::Zero();
  for (int m = 0; m < 6; ++m) {
    const int u = K.free_index(static_cast<std::size_t>(m < 3 ? c.i : c.j), m % 3);
    if (u >= 0) local.row(m) = X.row(u);
  }
  return local;
}

}  // namespace

std::optional<Eigen::Matrix4d> condensed_tangent(const VolumeElement& ve,
                                                 const ContactParameters& contact,
                                                 GrainLu* factors) {
  const std::optional<RelaxedFluctuations> relaxed = relaxed_fluctuations(ve, contact, factors);
  if (!relaxed) return std::nullopt;
  const GrainStiffness& K = relaxed->stiffness;
  const Eigen::MatrixXd& X = relaxed->X;
  const Eigen::Matrix2d F_inverse = ve.deformation_gradient().inverse();
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  for (const LinearisedContact& c : relaxed->contacts) {
    if (c.status == ContactStatus::open) continue;
    const Eigen::Matrix4d fluctuation = K.kinematics() * grain_fluctuations(K, X, c);
    const Eigen::Matrix4d response = c.response * (K.cell_kinematics(c) + fluctuation);
    const Eigen::Matrix<double, 2, 4> dL = F_inverse * fluctuation.topRows<2>();
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        A.row(2 * a + b) += response.row(a) * c.reference_branch(b) + c.force(a) * dL.row(b);
  }
  return A * (-1.0 / ve.reference_cell.determinant());
}

}  // namespace csm::micro
