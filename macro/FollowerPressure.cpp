#include "macro/FollowerPressure.hpp"

namespace csm::macro {

namespace {
/// Rotation taking the tangent (x', y') to the outward normal (y', -x').
Eigen::Matrix2d outward_rotation() {
  Eigen::Matrix2d R;
  R << 0.0, 1.0, -1.0, 0.0;
  return R;
}
}  // namespace

// f_n = -p sum_g w_g N_n(s_g) R x'(s_g): the traction -p n integrated over the current edge.
EdgeVector FollowerPressure::edge_force(double pressure, const EdgeCoordinates& x) {
  EdgeVector f = EdgeVector::Zero();
  const auto s = EdgeQuadrature::points();
  const auto w = EdgeQuadrature::weights();
  for (std::size_t g = 0; g < 3; ++g) {
    const Eigen::Vector3d N = EdgeQuadrature::shape(s[g]);
    const Eigen::Vector2d tangent = x.transpose() * EdgeQuadrature::shape_derivative(s[g]);
    const Eigen::Vector2d normal = outward_rotation() * tangent;
    for (int n = 0; n < 3; ++n) f.segment<2>(2 * n) -= pressure * w[g] * N(n) * normal;
  }
  return f;
}

// x' is linear in the nodal positions, so d f_n / d x_m = -p sum_g w_g N_n N'_m R.
EdgeMatrix FollowerPressure::edge_load_stiffness(double pressure) {
  EdgeMatrix K = EdgeMatrix::Zero();
  const auto s = EdgeQuadrature::points();
  const auto w = EdgeQuadrature::weights();
  for (std::size_t g = 0; g < 3; ++g) {
    const Eigen::Vector3d N = EdgeQuadrature::shape(s[g]);
    const Eigen::Vector3d dN = EdgeQuadrature::shape_derivative(s[g]);
    for (int n = 0; n < 3; ++n) {
      for (int m = 0; m < 3; ++m) {
        K.block<2, 2>(2 * n, 2 * m) += pressure * w[g] * N(n) * dN(m) * outward_rotation();
      }
    }
  }
  return K;
}

}  // namespace csm::macro
