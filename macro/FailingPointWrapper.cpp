#include "macro/FailingPointWrapper.hpp"

#include <stdexcept>
#include <string>

namespace csm::macro {

FailingPointWrapper::FailingPointWrapper(MaterialPoints& inner, std::size_t failing_gp,
                                         double max_step)
    : inner_(inner), failing_gp_(failing_gp), max_step_(max_step) {
  if (failing_gp >= inner.size()) {
    throw std::invalid_argument("FailingPointWrapper: gp " + std::to_string(failing_gp) +
                                " out of range (" + std::to_string(inner.size()) + " points)");
  }
}

void FailingPointWrapper::evaluate(const std::vector<Tensor2>& F_trial, bool want_tangent,
                                   std::vector<PointResponse>& out) {
  inner_.evaluate(F_trial, want_tangent, out);
  trial_F_ = F_trial[failing_gp_];
  const double step = (trial_F_ - committed_F_).norm();
  if (step > max_step_) {
    PointResponse& r = out[failing_gp_];
    r.ok = false;
    r.failure = "trial step |dF| = " + std::to_string(step) + " above the limit " +
                std::to_string(max_step_) + " (failed on purpose)";
    ++failures_;
  }
}

void FailingPointWrapper::commit() {
  inner_.commit();
  committed_F_ = trial_F_;
}

void FailingPointWrapper::rollback() {
  inner_.rollback();
  trial_F_ = committed_F_;
}

}  // namespace csm::macro
