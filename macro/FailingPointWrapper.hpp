#pragma once
/// Wraps material points and fails one chosen gp whenever its trial moves too far.
///
/// Stands in for a VE that cannot reach equilibrium within its budget when the load increment
/// is too large: the chosen gp reports ok = false when |F_trial - F_committed| (Frobenius)
/// exceeds a limit. The wrapper owns only that gp's committed F; the wrapped points own the rest.
#include "macro/MaterialPoints.hpp"

namespace csm::macro {

class FailingPointWrapper : public MaterialPoints {
 public:
  FailingPointWrapper(MaterialPoints& inner, std::size_t failing_gp, double max_step);

  [[nodiscard]] std::size_t size() const override { return inner_.size(); }
  void evaluate(const std::vector<Tensor2>& F_trial, bool want_tangent,
                std::vector<PointResponse>& out) override;
  void commit() override;
  void rollback() override;
  std::int64_t break_overloaded_bonds() override { return inner_.break_overloaded_bonds(); }
  std::int64_t allow_avalanche_starts() override { return inner_.allow_avalanche_starts(); }

  /// How many trials of the chosen gp were failed on purpose.
  [[nodiscard]] int failures() const { return failures_; }

 private:
  MaterialPoints& inner_;
  std::size_t failing_gp_;
  double max_step_;
  Tensor2 committed_F_ = Tensor2::Identity();
  Tensor2 trial_F_ = Tensor2::Identity();
  int failures_ = 0;
};

}  // namespace csm::macro
