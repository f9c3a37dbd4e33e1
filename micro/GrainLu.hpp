#pragma once
/// The LU factors of a VE's grain stiffness by SuiteSparse's KLU, kept so that the next matrix
/// of the same pattern reuses their pivot sequence (owns the KLU objects; a copy starts empty:
/// this is a cache, not state).
///
/// KLU's refactorisation skips the ordering and the pivot search, about 3.5 times cheaper on a
/// 400-grain VE (docs/PERFORMANCE.md). Its rounding depends on the pivots kept, so the owner
/// clears the cache wherever results must not depend on what was factorised before: a
/// VolumePoint clears it at every commit and rollback, so the tangents of a load step depend
/// only on the committed state and that step's iterates, on any rank count and after a restart.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <klu.h>

#include <vector>

namespace csm::micro {

class GrainLu {
 public:
  GrainLu();
  ~GrainLu();
  GrainLu(const GrainLu&) : GrainLu() {}
  GrainLu& operator=(const GrainLu& other) {
    if (this != &other) clear();
    return *this;
  }

  /// Factorises K (compressed, column-major): with `reuse` and a kept factorisation of the same
  /// pattern, by refactorisation with its pivots; otherwise from scratch (AMD ordering, partial
  /// pivoting). False when K is singular.
  bool factorise(const Eigen::SparseMatrix<double>& K, bool reuse);
  /// Solves K·X = rhs with the last factors.
  [[nodiscard]] Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs);
  /// Whether the last factorise() reused kept pivots.
  [[nodiscard]] bool reused() const { return reused_; }
  /// Drops the kept factors.
  void clear();

 private:
  [[nodiscard]] bool same_pattern(const Eigen::SparseMatrix<double>& K) const;

  klu_common common_{};
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
  std::vector<int> outer_, inner_;  ///< the pattern factorised
  bool reused_ = false;
};

}  // namespace csm::micro
