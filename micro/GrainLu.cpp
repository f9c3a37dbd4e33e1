#include "micro/GrainLu.hpp"

#include <algorithm>

namespace csm::micro {

GrainLu::GrainLu() { klu_defaults(&common_); }

GrainLu::~GrainLu() { clear(); }

void GrainLu::clear() {
  if (numeric_ != nullptr) klu_free_numeric(&numeric_, &common_);
  if (symbolic_ != nullptr) klu_free_symbolic(&symbolic_, &common_);
  outer_.clear();
  inner_.clear();
  reused_ = false;
}

bool GrainLu::same_pattern(const Eigen::SparseMatrix<double>& K) const {
  const auto n = static_cast<std::size_t>(K.cols());
  return numeric_ != nullptr && outer_.size() == n + 1 &&
         std::equal(outer_.begin(), outer_.end(), K.outerIndexPtr()) &&
         std::equal(inner_.begin(), inner_.end(), K.innerIndexPtr());
}

bool GrainLu::factorise(const Eigen::SparseMatrix<double>& K, bool reuse) {
  const int* p = K.outerIndexPtr();
  const int* i = K.innerIndexPtr();
  // klu_refactor keeps the pivots and reports a zero one; a failed refactorisation falls
  // through to a fresh factorisation.
  reused_ = reuse && same_pattern(K) &&
            klu_refactor(const_cast<int*>(p), const_cast<int*>(i),
                         const_cast<double*>(K.valuePtr()), symbolic_, numeric_, &common_) == 1;
  if (reused_) return true;
  clear();
  const int n = static_cast<int>(K.cols());
  symbolic_ = klu_analyze(n, const_cast<int*>(p), const_cast<int*>(i), &common_);
  if (symbolic_ == nullptr) return false;
  numeric_ = klu_factor(const_cast<int*>(p), const_cast<int*>(i), const_cast<double*>(K.valuePtr()),
                        symbolic_, &common_);
  if (numeric_ == nullptr || common_.status != KLU_OK) {
    clear();
    return false;
  }
  outer_.assign(p, p + n + 1);
  inner_.assign(i, i + K.nonZeros());
  return true;
}

Eigen::MatrixXd GrainLu::solve(const Eigen::MatrixXd& rhs) {
  Eigen::MatrixXd x = rhs;
  klu_solve(symbolic_, numeric_, static_cast<int>(x.rows()), static_cast<int>(x.cols()), x.data(),
            &common_);
  return x;
}

}  // namespace csm::micro
