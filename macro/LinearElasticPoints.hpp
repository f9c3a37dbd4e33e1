#pragma once
/// Small-strain isotropic linear elastic material points in plane strain, history-free.
///
/// eps = sym(F - I), sigma = lambda tr(eps) I + 2 mu eps, and P = sigma (geometrically linear),
/// so A_ijkl = lambda d_ij d_kl + mu (d_ik d_jl + d_il d_jk). The patch-test material.
#include "macro/AnalyticalPoints.hpp"

namespace csm::macro {

class LinearElasticPoints : public AnalyticalPoints {
 public:
  LinearElasticPoints(std::size_t count, const IsotropicElasticity& elasticity,
                      const Tensor2& prestress = Tensor2::Zero())
      : AnalyticalPoints(count, prestress), elasticity_(elasticity) {}

 protected:
  void law(const Tensor2& F, bool want_tangent, PointResponse& r) const override;

 private:
  IsotropicElasticity elasticity_;
};

}  // namespace csm::macro
