#pragma once
/// What the biaxial driver tells its caller: each converged step, each failed attempt, the stop.
///
/// The caller writes curve.csv, fields, checkpoints and progress lines from these calls. The
/// snapshot only borrows the driver's data for the duration of the call. on_step is called
/// after the material points have committed the step, so a checkpoint written there pairs the
/// MacroState with the committed VE states.
#include "macro/MacroState.hpp"
#include "macro/MaterialPoints.hpp"
#include "macro/SnesNewton.hpp"
#include "macro/StructuredMesh.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace csm::macro {

enum class RunOutcome {
  completed,       ///< final_axial_strain reached
  step_too_small,  ///< the increment fell below min_increment: state = last converged step
};

struct RunStatus {
  RunOutcome outcome = RunOutcome::completed;
  std::string message;
  MacroState state;
};

struct StepSnapshot {
  const CurveRow& row;
  const MacroState& state;
  const StructuredMesh& mesh;
  const Eigen::VectorXd& displacements;
  const std::vector<Tensor2>& deformation_gradients;  ///< per gp, gp id = 4 e + k
  const std::vector<PointResponse>& responses;        ///< per gp, the committed trial
  const NewtonReport& newton;                         ///< the converged solve of the step
};

/// A load-step attempt that did not converge (it is rolled back and retried smaller).
struct FailedAttempt {
  int step = 0;                         ///< the step being attempted (state.step + 1)
  double increment = 0.0;               ///< the increment that failed
  std::string reason;                   ///< SNES's reason and the failed gp, if any
  std::vector<NewtonIterate> iterates;  ///< what Newton did before giving up
  bool retried = false;  ///< the same increment is tried again, with avalanches allowed
};

class BiaxialObserver {
 public:
  virtual ~BiaxialObserver() = default;
  virtual void on_step(const StepSnapshot& snapshot) = 0;
  virtual void on_failed_attempt(const FailedAttempt& /*attempt*/) {}
  virtual void on_stop(const RunStatus& /*status*/) {}
};

/// Forwards every call to several observers in order (borrowed, they must outlive it).
class ObserverList : public BiaxialObserver {
 public:
  explicit ObserverList(std::vector<BiaxialObserver*> observers)
      : observers_(std::move(observers)) {}
  void on_step(const StepSnapshot& s) override {
    for (auto* o : observers_) o->on_step(s);
  }
  void on_failed_attempt(const FailedAttempt& a) override {
    for (auto* o : observers_) o->on_failed_attempt(a);
  }
  void on_stop(const RunStatus& s) override {
    for (auto* o : observers_) o->on_stop(s);
  }

 private:
  std::vector<BiaxialObserver*> observers_;
};

/// The end of a run that reached its final strain, under either scheme: the status says so and
/// how many steps it took (`steps`, e.g. "95 steps"), and the observer hears of it.
inline RunStatus completed_run(RunStatus status, BiaxialObserver& observer,
                               const std::string& steps) {
  status.outcome = RunOutcome::completed;
  status.message = "reached the final axial strain " + std::to_string(status.state.axial_strain) +
                   " in " + steps;
  observer.on_stop(status);
  return status;
}

}  // namespace csm::macro
