#include "macro/AnalyticalPoints.hpp"

#include <Eigen/LU>

#include <stdexcept>

namespace csm::macro {

IsotropicElasticity IsotropicElasticity::from_young_poisson(double young, double poisson) {
  if (!(young > 0.0) || !(poisson > -1.0 && poisson < 0.5)) {
    throw std::invalid_argument("IsotropicElasticity: need E > 0 and -1 < nu < 0.5");
  }
  return {young * poisson / ((1.0 + poisson) * (1.0 - 2.0 * poisson)),
          young / (2.0 * (1.0 + poisson))};
}

AnalyticalPoints::AnalyticalPoints(std::size_t count, const Tensor2& prestress)
    : count_(count), prestress_(prestress) {}

void AnalyticalPoints::evaluate(const std::vector<Tensor2>& F_trial, bool want_tangent,
                                std::vector<PointResponse>& out) {
  if (F_trial.size() != count_) {
    throw std::invalid_argument("AnalyticalPoints::evaluate: got " +
                                std::to_string(F_trial.size()) + " deformation gradients for " +
                                std::to_string(count_) + " points");
  }
  out.resize(count_);
  for (std::size_t gp = 0; gp < count_; ++gp) out[gp] = respond(F_trial[gp], want_tangent);
}

void AnalyticalPoints::advance(const std::vector<Tensor2>& L, double dt,
                               std::vector<PointResponse>& out) {
  if (L.size() != count_)
    throw std::invalid_argument("AnalyticalPoints::advance: got " + std::to_string(L.size()) +
                                " velocity gradients for " + std::to_string(count_) + " points");
  advanced_F_.resize(count_, Tensor2::Identity());
  out.resize(count_);
  const Tensor2 I = Tensor2::Identity();
  for (std::size_t gp = 0; gp < count_; ++gp) {
    advanced_F_[gp] = (I - 0.5 * dt * L[gp]).inverse() * (I + 0.5 * dt * L[gp]) * advanced_F_[gp];
    out[gp] = respond(advanced_F_[gp], false);
  }
}

// The prestress term P0 = J sigma0 F^-T, P0_ij = J sigma0_im Finv_jm, has the derivative
// dP0_ij/dF_kl = J sigma0_im (Finv_lk Finv_jm - Finv_jk Finv_lm).
PointResponse AnalyticalPoints::respond(const Tensor2& F, bool want_tangent) const {
  PointResponse r;
  const double J = F.determinant();
  if (!(J > 0.0)) {
    r.ok = false;
    r.failure = "det F = " + std::to_string(J) + " <= 0";
    return r;
  }
  law(F, want_tangent, r);
  const Tensor2 Finv = F.inverse();
  r.cauchy += prestress_;
  r.piola += J * prestress_ * Finv.transpose();
  if (want_tangent) {
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        for (int k = 0; k < 2; ++k) {
          for (int l = 0; l < 2; ++l) {
            double sum = 0.0;
            for (int m = 0; m < 2; ++m) {
              sum += prestress_(i, m) * (Finv(l, k) * Finv(j, m) - Finv(j, k) * Finv(l, m));
            }
            r.tangent(2 * i + j, 2 * k + l) += J * sum;
          }
        }
      }
    }
  }
  r.has_tangent = want_tangent;
  return r;
}

}  // namespace csm::macro
