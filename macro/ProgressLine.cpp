#include "macro/ProgressLine.hpp"

#include "macro/TimeLeft.hpp"

#include <cstdio>

namespace csm::macro {

std::string progress_line(const CurveRow& row, const MacroState& state, double final_axial_strain) {
  double elapsed = 0.0;
  for (const CurveRow& r : state.curve) elapsed += r.wall_s;
  const TimeLeft left = estimate_time_left(state.curve, final_axial_strain);
  char estimate[96];
  if (left.known)
    std::snprintf(estimate, sizeof estimate, "left ~%.3g s", left.seconds);
  else
    std::snprintf(estimate, sizeof estimate,
                  "left ? until %d rows past the peak (~%.3g s at the cost so far)", kRowsAfterPeak,
                  left.at_cost_so_far);
  // The explicit scheme counts its macro steps in the same column: no Newton solve was made.
  // Of those, a settled row's hold (solver.settle_rows).
  const char* counter = state.dynamics.started() ? "macro steps" : "Newton";
  char hold[48] = "";
  if (row.settle_steps > 0)
    std::snprintf(hold, sizeof hold, " (hold %lld)", static_cast<long long>(row.settle_steps));
  char line[360];
  std::snprintf(line, sizeof line,
                "step %d  axial %.4e  q %.4e Pa  %s %d%s  |R|/|f| %.2e%s  wall %.3g s  elapsed "
                "%.4g s  %s",
                row.step, row.axial_strain, row.q, counter, row.newton_iterations, hold,
                row.residual_ratio, row.equilibrium == 1 ? "" : " (not in equilibrium)", row.wall_s,
                elapsed, estimate);
  return line;
}

std::string newton_table(const std::vector<NewtonIterate>& iterates) {
  std::string table = "  Newton  |R_free|/|f_bnd|  |du|/|u-u_n|  lambda\n";
  for (const NewtonIterate& it : iterates) {
    char line[96];
    if (it.iteration == 0)
      std::snprintf(line, sizeof line, "  %6d  %15.4e  %12s  %6s\n", it.iteration,
                    it.residual_ratio, "-", "-");
    else
      std::snprintf(line, sizeof line, "  %6d  %15.4e  %12.4e  %6.3g\n", it.iteration,
                    it.residual_ratio, it.correction_ratio, it.step_length);
    table += line;
  }
  return table;
}

void ProgressReporter::on_step(const StepSnapshot& s) {
  if (iteration_tables_ && !s.newton.iterates.empty()) out_ << newton_table(s.newton.iterates);
  out_ << progress_line(s.row, s.state, final_axial_strain_) << std::endl;
}

void ProgressReporter::on_failed_attempt(const FailedAttempt& a) {
  char line[96];
  std::snprintf(line, sizeof line, "step %d  increment %.4e failed, %s: ", a.step, a.increment,
                a.retried ? "trying it again with avalanches" : "cutting back");
  if (iteration_tables_) out_ << newton_table(a.iterates);
  out_ << line << a.reason << std::endl;
}

void ProgressReporter::on_stop(const RunStatus& status) { out_ << status.message << std::endl; }

}  // namespace csm::macro
