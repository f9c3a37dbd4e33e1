#include "macro/LinearElasticPoints.hpp"

namespace csm::macro {

void LinearElasticPoints::law(const Tensor2& F, bool want_tangent, PointResponse& r) const {
  const double lambda = elasticity_.lambda;
  const double mu = elasticity_.mu;
  const Tensor2 H = F - Tensor2::Identity();
  const Tensor2 eps = 0.5 * (H + H.transpose());
  r.cauchy = lambda * eps.trace() * Tensor2::Identity() + 2.0 * mu * eps;
  r.piola = r.cauchy;
  if (!want_tangent) return;
  auto delta = [](int a, int b) { return a == b ? 1.0 : 0.0; };
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      for (int k = 0; k < 2; ++k) {
        for (int l = 0; l < 2; ++l) {
          r.tangent(2 * i + j, 2 * k + l) =
              lambda * delta(i, j) * delta(k, l) +
              mu * (delta(i, k) * delta(j, l) + delta(i, l) * delta(j, k));
        }
      }
    }
  }
}

}  // namespace csm::macro
