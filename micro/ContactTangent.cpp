#include "micro/ContactTangent.hpp"

#include <Eigen/LU>

namespace csm::micro {

Eigen::Matrix4d contact_tangent(const VolumeElement& ve, const ContactParameters& contact) {
  const Eigen::Matrix2d F_inverse = ve.deformation_gradient().inverse();
  const auto& c = ve.contacts;
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  for (std::size_t p = 0; p < c.size(); ++p) {
    const Eigen::Vector2d l =
        ve.branch(static_cast<std::size_t>(c.i[p]), static_cast<std::size_t>(c.j[p]));
    const Eigen::Vector2d n = l.normalized(), t(-n.y(), n.x());
    const Eigen::Vector2d L = F_inverse * l;
    const Eigen::Matrix2d K = contact.kn * n * n.transpose() + contact.kt * t * t.transpose();
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        for (int k = 0; k < 2; ++k)
          for (int m = 0; m < 2; ++m) A(2 * a + b, 2 * k + m) += K(a, k) * L(b) * L(m);
  }
  return A / ve.reference_cell.determinant();
}

}  // namespace csm::micro
