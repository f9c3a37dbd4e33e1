#pragma once
/// The one-line progress report of a converged load step, for the terminal and the log.
#include "macro/BiaxialObserver.hpp"
#include "macro/MacroState.hpp"

#include <ostream>
#include <string>

namespace csm::macro {

/// "step 12  axial 1.2000e-02  q 3.210e+07 Pa  Newton 4  wall 1.23 s  elapsed 45.6 s  left ~80 s".
/// Elapsed is the sum of the rows' wall times of `state`; the time left extrapolates it
/// linearly in axial strain to final_axial_strain (a magnitude).
std::string progress_line(const CurveRow& row, const MacroState& state, double final_axial_strain);

/// An observer printing a progress line per step, a line per failed attempt and the stop
/// message to a borrowed stream (the terminal or the log).
class ProgressReporter : public BiaxialObserver {
 public:
  ProgressReporter(std::ostream& out, double final_axial_strain)
      : out_(out), final_axial_strain_(final_axial_strain) {}
  void on_step(const StepSnapshot& s) override;
  void on_failed_attempt(const FailedAttempt& attempt) override;
  void on_stop(const RunStatus& status) override;

 private:
  std::ostream& out_;
  double final_axial_strain_;
};

}  // namespace csm::macro
