#include "macro/Q8Element.hpp"

#include <Eigen/LU>

#include <cmath>
#include <stdexcept>

namespace csm::macro {

namespace {
constexpr std::array<double, 8> kNodeXi = {-1.0, 1.0, 1.0, -1.0, 0.0, 1.0, 0.0, -1.0};
constexpr std::array<double, 8> kNodeEta = {-1.0, -1.0, 1.0, 1.0, -1.0, 0.0, 1.0, 0.0};
constexpr std::array<double, 4> kGaussXi = {-1.0, 1.0, 1.0, -1.0};
constexpr std::array<double, 4> kGaussEta = {-1.0, -1.0, 1.0, 1.0};
}  // namespace

Eigen::Vector4d flatten(const Tensor2& T) { return {T(0, 0), T(0, 1), T(1, 0), T(1, 1)}; }

Eigen::Vector2d Q8Element::node_natural(int a) {
  return {kNodeXi[static_cast<std::size_t>(a)], kNodeEta[static_cast<std::size_t>(a)]};
}

Eigen::Vector2d Q8Element::gauss_natural(int k) {
  const double g = 1.0 / std::sqrt(3.0);
  return {g * kGaussXi[static_cast<std::size_t>(k)], g * kGaussEta[static_cast<std::size_t>(k)]};
}

// Corner nodes: N = (1 + xi xi_a)(1 + eta eta_a)(xi xi_a + eta eta_a - 1)/4; mid-side nodes on
// xi_a = 0: N = (1 - xi^2)(1 + eta eta_a)/2, on eta_a = 0: N = (1 + xi xi_a)(1 - eta^2)/2.
ShapeValues Q8Element::shape(double xi, double eta) {
  ShapeValues N;
  for (int a = 0; a < 8; ++a) {
    const double xa = kNodeXi[static_cast<std::size_t>(a)];
    const double ea = kNodeEta[static_cast<std::size_t>(a)];
    if (a < 4) {
      N(a) = 0.25 * (1.0 + xi * xa) * (1.0 + eta * ea) * (xi * xa + eta * ea - 1.0);
    } else if (xa == 0.0) {
      N(a) = 0.5 * (1.0 - xi * xi) * (1.0 + eta * ea);
    } else {
      N(a) = 0.5 * (1.0 + xi * xa) * (1.0 - eta * eta);
    }
  }
  return N;
}

ShapeGradients Q8Element::shape_gradients(double xi, double eta) {
  ShapeGradients G;
  for (int a = 0; a < 8; ++a) {
    const double xa = kNodeXi[static_cast<std::size_t>(a)];
    const double ea = kNodeEta[static_cast<std::size_t>(a)];
    if (a < 4) {
      G(a, 0) = 0.25 * xa * (1.0 + eta * ea) * (2.0 * xi * xa + eta * ea);
      G(a, 1) = 0.25 * ea * (1.0 + xi * xa) * (xi * xa + 2.0 * eta * ea);
    } else if (xa == 0.0) {
      G(a, 0) = -xi * (1.0 + eta * ea);
      G(a, 1) = 0.5 * (1.0 - xi * xi) * ea;
    } else {
      G(a, 0) = 0.5 * xa * (1.0 - eta * eta);
      G(a, 1) = -eta * (1.0 + xi * xa);
    }
  }
  return G;
}

ElementGeometry Q8Element::geometry(const NodalCoordinates& X) {
  ElementGeometry geometry;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d g = gauss_natural(k);
    const ShapeGradients dN_dxi = shape_gradients(g(0), g(1));
    const Eigen::Matrix2d J0 = X.transpose() * dN_dxi;  // J0(i, alpha) = dX_i/dxi_alpha
    const double det = J0.determinant();
    if (!(det > 0.0)) {
      throw std::invalid_argument(
          "Q8Element: det J0 <= 0 at a Gauss point (inverted or "
          "degenerate element in the reference mesh)");
    }
    auto& gp = geometry[static_cast<std::size_t>(k)];
    gp.dN_dX = dN_dxi * J0.inverse();
    gp.weight = det;  // both Gauss weights are 1
  }
  return geometry;
}

GradientOperator Q8Element::gradient_operator(const ShapeGradients& dN_dX) {
  GradientOperator B = GradientOperator::Zero();
  for (int a = 0; a < 8; ++a) {
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) B(2 * i + j, 2 * a + i) = dN_dX(a, j);
    }
  }
  return B;
}

Tensor2 Q8Element::deformation_gradient(const GaussPointGeometry& gp, const NodalCoordinates& u) {
  return Tensor2::Identity() + u.transpose() * gp.dN_dX;
}

ElementVector Q8Element::internal_force(const ElementGeometry& geometry,
                                        const std::array<Tensor2, 4>& piola) {
  ElementVector f = ElementVector::Zero();
  for (std::size_t k = 0; k < 4; ++k) {
    f += geometry[k].weight * gradient_operator(geometry[k].dN_dX).transpose() * flatten(piola[k]);
  }
  return f;
}

ElementMatrix Q8Element::stiffness(const ElementGeometry& geometry,
                                   const std::array<Tangent4, 4>& tangent) {
  ElementMatrix K = ElementMatrix::Zero();
  for (std::size_t k = 0; k < 4; ++k) {
    const GradientOperator B = gradient_operator(geometry[k].dN_dX);
    K += geometry[k].weight * B.transpose() * tangent[k] * B;
  }
  return K;
}

}  // namespace csm::macro
