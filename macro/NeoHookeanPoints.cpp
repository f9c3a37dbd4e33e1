#include "macro/NeoHookeanPoints.hpp"

#include <Eigen/LU>

#include <cmath>

namespace csm::macro {

void NeoHookeanPoints::law(const Tensor2& F, bool want_tangent, PointResponse& r) const {
  const double mu = elasticity_.mu;
  const double lambda = elasticity_.lambda;
  const double J = F.determinant();
  const double lnJ = std::log(J);
  const Tensor2 Finv = F.inverse();
  r.piola = mu * (F - Finv.transpose()) + lambda * lnJ * Finv.transpose();
  r.cauchy = r.piola * F.transpose() / J;
  if (!want_tangent) return;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      for (int k = 0; k < 2; ++k) {
        for (int l = 0; l < 2; ++l) {
          r.tangent(2 * i + j, 2 * k + l) = mu * (i == k && j == l ? 1.0 : 0.0) +
                                            (mu - lambda * lnJ) * Finv(l, i) * Finv(j, k) +
                                            lambda * Finv(j, i) * Finv(l, k);
        }
      }
    }
  }
}

}  // namespace csm::macro
