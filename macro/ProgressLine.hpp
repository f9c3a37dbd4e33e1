#pragma once
/// The one-line progress report of a converged load step, for the terminal and the log.
#include "macro/BiaxialObserver.hpp"
#include "macro/MacroState.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace csm::macro {

/// "step 12  axial 1.2000e-02  q 3.210e+07 Pa  Newton 4  |R|/|f| 3.1e-04  wall 1.23 s  elapsed
/// 45.6 s  left ~80 s", "(not in equilibrium)" after the ratio of a row accepted on its
/// correction alone. Under the explicit scheme (a started `state.dynamics`) the count is the
/// row's "macro steps", and "(not in equilibrium)" says that a macro step since the last row
/// was out of balance, where the ratio printed is the row's own.
/// Elapsed is the sum of the rows' wall times of `state`; the time left to final_axial_strain
/// (a magnitude) is macro/TimeLeft.hpp's estimate, "left ? until 3 rows past the peak (~X s at
/// the cost so far)" while it has none.
std::string progress_line(const CurveRow& row, const MacroState& state, double final_axial_strain);

/// The convergence table of one solve, a line per Newton iterate, as deal.II's step-44 prints
/// it: iteration, ‖R_free‖/‖f_boundary‖, ‖du‖/‖u − u_n‖ and the line-search length λ
/// ("-" at iteration 0, which has no correction). Each line ends with a newline.
std::string newton_table(const std::vector<NewtonIterate>& iterates);

/// An observer printing a progress line per step, a line per failed attempt and the stop
/// message to a borrowed stream (the terminal or the log); with `iteration_tables`, each step
/// and each failed attempt is preceded by its Newton convergence table (none for a step
/// without Newton iterates: the explicit scheme's).
class ProgressReporter : public BiaxialObserver {
 public:
  ProgressReporter(std::ostream& out, double final_axial_strain, bool iteration_tables = false)
      : out_(out), final_axial_strain_(final_axial_strain), iteration_tables_(iteration_tables) {}
  void on_step(const StepSnapshot& s) override;
  void on_failed_attempt(const FailedAttempt& attempt) override;
  void on_stop(const RunStatus& status) override;

 private:
  std::ostream& out_;
  double final_axial_strain_;
  bool iteration_tables_;
};

}  // namespace csm::macro
