#pragma once
/// Base of the history-free analytical materials used to test the FEM without DEM.
///
/// Every gp follows the same law, written by the subclass for one F. An optional constant
/// Cauchy prestress sigma0 is added consistently on top of the law: sigma += sigma0,
/// P += J sigma0 F^-T and its exact derivative in A. With sigma0 = -sigma3 I the biaxial
/// specimen is in equilibrium at u = 0 under the confining pressure, as a prepared VE is.
/// There is no history, so commit() and rollback() have nothing to do; under the explicit scheme
/// the points keep the F their advances reached.
#include "macro/MaterialPoints.hpp"

namespace csm::macro {

/// Isotropic elastic constants (Lame lambda, shear modulus mu) in Pa.
struct IsotropicElasticity {
  double lambda = 0.0;
  double mu = 0.0;
  static IsotropicElasticity from_young_poisson(double young, double poisson);
};

class AnalyticalPoints : public MaterialPoints {
 public:
  AnalyticalPoints(std::size_t count, const Tensor2& prestress);

  [[nodiscard]] std::size_t size() const override { return count_; }
  void evaluate(const std::vector<Tensor2>& F_trial, bool want_tangent,
                std::vector<PointResponse>& out) override;
  /// The explicit step: each gp's F follows L for dt by the Cayley map (I − dtL/2)⁻¹(I + dtL/2),
  /// which takes F to F₊ exactly when L is the midpoint rate (F₊ − F)·(½(F₊ + F))⁻¹/dt the
  /// explicit scheme passes; the answer is the law's at the new F.
  void advance(const std::vector<Tensor2>& L, double dt, std::vector<PointResponse>& out) override;
  void commit() override {}
  void rollback() override {}

  /// The full response (law plus prestress) at one F, as evaluate gives it for every gp.
  [[nodiscard]] PointResponse respond(const Tensor2& F, bool want_tangent) const;

 protected:
  /// The law alone at F (det F > 0 guaranteed): sigma, P and, if asked, A = dP/dF.
  virtual void law(const Tensor2& F, bool want_tangent, PointResponse& r) const = 0;

 private:
  std::size_t count_;
  Tensor2 prestress_;
  std::vector<Tensor2> advanced_F_;  ///< per gp, the F the explicit steps reached (I at first)
};

}  // namespace csm::macro
