#pragma once
/// Compressible neo-Hookean material points in plane strain (F33 = 1), history-free.
///
/// W = mu/2 (tr C - 2 - 2 ln J) + lambda/2 (ln J)^2, so P = mu (F - F^-T) + lambda ln J F^-T,
/// sigma = P F^T / J, and the exact tangent
/// A_ijkl = mu d_ik d_jl + (mu - lambda ln J) Finv_li Finv_jk + lambda Finv_ji Finv_lk.
#include "macro/AnalyticalPoints.hpp"

namespace csm::macro {

class NeoHookeanPoints : public AnalyticalPoints {
 public:
  NeoHookeanPoints(std::size_t count, const IsotropicElasticity& elasticity,
                   const Tensor2& prestress = Tensor2::Zero())
      : AnalyticalPoints(count, prestress), elasticity_(elasticity) {}

 protected:
  void law(const Tensor2& F, bool want_tangent, PointResponse& r) const override;

 private:
  IsotropicElasticity elasticity_;
};

}  // namespace csm::macro
