// curve.csv, the progress line, and the validation of the settings.
#include "macro/BiaxialSettings.hpp"
#include "macro/CurveCsvWriter.hpp"
#include "macro/ProgressLine.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace csm::macro {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(CurveCsvWriter, WritesFullPrecisionAndRefusesToOverwrite) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("csm_macro_csv_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "curve.csv").string();
  const CurveRow previous{1, 0.1, 2.0, 3.0, 4.0, 5.0, 6.0, 3, 0.5, 12345678901, 800, 2.5e-4, 1};
  {
    CurveCsvWriter writer(path, {previous});
    const CurveRow row{2, 1.0 / 3.0, -1e7, 2e6, 7e6 + 0.125, 7e6, -2e-3, 4, 1.25, 0, 0, 0.25, 0};
    MacroState state;
    const StructuredMesh mesh(1.0, 1.0, 1, 1);
    const Eigen::VectorXd u;
    const NewtonReport report;
    writer.on_step({row, state, mesh, u, {}, {}, report});
  }
  std::ifstream in(path);
  std::string header, first, second;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(header,
            "step,axial_strain,q,p,sigma1,sigma3,volumetric_strain,newton_iterations,wall_s,"
            "dem_steps,dem_evaluations,residual_ratio,equilibrium,rupture_passes,negative_pivots,"
            "implicit_evaluations,implicit_iterations,fallbacks,avalanches");
  EXPECT_EQ(first,
            "1,0.10000000000000001,2,3,4,5,6,3,0.5,12345678901,800,0.00025000000000000001,1,0,0,"
            "0,0,0,0");
  EXPECT_EQ(
      second,
      "2,0.33333333333333331,-10000000,2000000,7000000.125,7000000,-0.002,4,1.25,0,0,0.25,0,0,0,"
      "0,0,0,0");
  const std::string message = error_of([&] { CurveCsvWriter again(path); });
  EXPECT_NE(message.find("refusing to overwrite"), std::string::npos) << message;
  std::filesystem::remove_all(dir);
}

TEST(ProgressLine, SaysTheTimeLeftIsNotKnownBeforeThePeak) {
  MacroState state;
  state.curve = {CurveRow{1, 0.01, 1e6, 0, 0, 0, 0, 3, 2.0},
                 CurveRow{2, 0.02, 2e6, 0, 0, 0, 0, 4, 2.0, 0, 0, 2.5e-4, 1}};
  const std::string line = progress_line(state.curve.back(), state, 0.08);
  EXPECT_NE(line.find("Newton 4  |R|/|f| 2.50e-04  wall"), std::string::npos) << line;
  EXPECT_NE(progress_line(state.curve.front(), state, 0.08).find("(not in equilibrium)"),
            std::string::npos);
  EXPECT_NE(line.find("step 2"), std::string::npos) << line;
  EXPECT_NE(line.find("Newton 4"), std::string::npos) << line;
  EXPECT_NE(line.find("elapsed 4 s"), std::string::npos) << line;
  // q still rises: no estimate, and for information 4 s for 0.02 of strain, 0.06 to go.
  EXPECT_NE(line.find("left ? until 3 rows past the peak (~12 s at the cost so far)"),
            std::string::npos)
      << line;
}

// An explicit row counts macro steps, not Newton iterations, and has no Newton table.
TEST(ProgressReporter, AnExplicitRowCountsMacroStepsAndHasNoNewtonTable) {
  std::ostringstream out;
  ProgressReporter reporter(out, 0.04, true);
  MacroState state;
  state.dynamics.time_step = 1.0e-9;
  state.curve = {CurveRow{1, 0.02, 1e6, 0, 0, 0, 0, 5407, 2.0, 0, 0, 2.73e-4, 0}};
  const StructuredMesh mesh(1.0, 1.0, 1, 1);
  const Eigen::VectorXd u;
  reporter.on_step({state.curve[0], state, mesh, u, {}, {}, NewtonReport{}});
  EXPECT_EQ(out.str().rfind("step 1  axial 2.0000e-02  q 1.0000e+06 Pa  macro steps 5407  |R|/|f| "
                            "2.73e-04 (not in equilibrium)  wall 2 s",
                            0),
            0U)
      << out.str();
  EXPECT_EQ(out.str().find("Newton"), std::string::npos) << out.str();
  // A settled row (solver.settle_rows) says how many of them its hold took.
  CurveRow settled{2, 0.0205, 2e6, 0, 0, 0, 0, 2170, 1.0, 0, 0, 1.53e-4, 1};
  settled.settle_steps = 1271;
  state.curve.push_back(settled);
  reporter.on_step({settled, state, mesh, u, {}, {}, NewtonReport{}});
  EXPECT_NE(out.str().find("step 2  axial 2.0500e-02  q 2.0000e+06 Pa  macro steps 2170 (hold "
                           "1271)  |R|/|f| 1.53e-04  wall 1 s"),
            std::string::npos)
      << out.str();
}

TEST(ProgressReporter, PrintsStepsFailuresAndTheStop) {
  std::ostringstream out;
  ProgressReporter reporter(out, 0.04);
  MacroState state;
  state.curve = {CurveRow{1, 0.02, 1e6, 0, 0, 0, 0, 3, 2.0}};
  const StructuredMesh mesh(1.0, 1.0, 1, 1);
  const Eigen::VectorXd u;
  const NewtonReport report;
  reporter.on_failed_attempt({1, 0.04, "DIVERGED_MAX_IT", {}, true});
  reporter.on_failed_attempt({1, 0.04, "DIVERGED_FUNCTION_DOMAIN, gp 7: VE out of budget", {}});
  reporter.on_step({state.curve[0], state, mesh, u, {}, {}, report});
  RunStatus status;
  status.message = "reached the end";
  reporter.on_stop(status);
  EXPECT_EQ(
      out.str(),
      "step 1  increment 4.0000e-02 failed, trying it again with avalanches: DIVERGED_MAX_IT\n"
      "step 1  increment 4.0000e-02 failed, cutting back: DIVERGED_FUNCTION_DOMAIN, gp 7: VE "
      "out of budget\n" +
          progress_line(state.curve[0], state, 0.04) + "\nreached the end\n");
  EXPECT_NE(out.str().find("(~2 s at the cost so far)"), std::string::npos) << out.str();
}

// The log's table: a header, then iteration, residual ratio, correction ratio and λ per
// iterate, iteration 0 without a correction; it precedes the step's progress line.
TEST(ProgressReporter, WritesTheNewtonTableOfEachStepAndFailedAttempt) {
  std::ostringstream out;
  ProgressReporter reporter(out, 0.04, true);
  MacroState state;
  state.curve = {CurveRow{1, 0.02, 1e6, 0, 0, 0, 0, 1, 2.0}};
  const StructuredMesh mesh(1.0, 1.0, 1, 1);
  const Eigen::VectorXd u;
  NewtonReport report;
  report.iterates = {{0, 0.25, 0.0, 0.0}, {1, 3.5e-4, 0.125, 1.0}};
  reporter.on_failed_attempt(
      {1, 0.04, "DIVERGED_MAX_IT", {{0, 0.5, 0.0, 0.0}, {1, 0.75, 2.0, 0.5}}});
  reporter.on_step({state.curve[0], state, mesh, u, {}, {}, report});
  const std::string header = "  Newton  |R_free|/|f_bnd|  |du|/|u-u_n|  lambda\n";
  EXPECT_EQ(out.str(), header +
                           "       0       5.0000e-01             -       -\n"
                           "       1       7.5000e-01    2.0000e+00     0.5\n"
                           "step 1  increment 4.0000e-02 failed, cutting back: DIVERGED_MAX_IT\n" +
                           header +
                           "       0       2.5000e-01             -       -\n"
                           "       1       3.5000e-04    1.2500e-01       1\n" +
                           progress_line(state.curve[0], state, 0.04) + "\n");
}

TEST(Settings, ValidationNamesTheField) {
  BiaxialSettings s;
  s.confining_pressure = -1.0;
  EXPECT_NE(error_of([&] { s.validate(); }).find("confining_pressure"), std::string::npos);
  s = BiaxialSettings{};
  s.final_axial_strain = 0.0;
  EXPECT_NE(error_of([&] { s.validate(); }).find("final_axial_strain"), std::string::npos);
  s = BiaxialSettings{};
  s.nx = 0;
  EXPECT_NE(error_of([&] { s.validate(); }).find("nx"), std::string::npos);
  EXPECT_EQ(error_of([] { BiaxialSettings{}.validate(); }), "");
  LoadStepping l;
  l.cut_factor = 1.5;
  EXPECT_NE(error_of([&] { l.validate(); }).find("cut_factor"), std::string::npos);
  l = LoadStepping{};
  l.initial_increment = 1.0;
  EXPECT_NE(error_of([&] { l.validate(); }).find("initial_increment"), std::string::npos);
  EXPECT_EQ(error_of([] { LoadStepping{}.validate(); }), "");
  l = LoadStepping{};
  l.acceptance = Acceptance::correction;  // with correction_rtol 0: no test at all
  EXPECT_NE(error_of([&] { l.validate(); }).find("correction_rtol"), std::string::npos);
  l.correction_rtol = 1e-2;
  EXPECT_EQ(error_of([&] { l.validate(); }), "");
}

TEST(Settings, ChoicesFromTheirSceneNames) {
  EXPECT_EQ(loading_from_name("extension"), BiaxialLoading::extension);
  EXPECT_EQ(platen_from_name("rough"), PlatenFriction::rough);
  EXPECT_EQ(line_search_from_name("l2"), LineSearch::l2);
  EXPECT_EQ(error_of([] { line_search_from_name("cp"); }),
            "unknown line search 'cp' (expected bt | basic | l2)");
  EXPECT_EQ(correction_reference_from_name("step"), CorrectionReference::step);
  EXPECT_EQ(error_of([] { correction_reference_from_name("increment"); }),
            "unknown correction reference 'increment' (expected displacement | step)");
  EXPECT_NE(error_of([] { platen_from_name("Smooth"); }).find("smooth | rough"), std::string::npos);
  EXPECT_EQ(acceptance_from_name("correction"), Acceptance::correction);
  EXPECT_EQ(error_of([] { acceptance_from_name("residual"); }),
            "unknown acceptance 'residual' (expected equilibrium | correction)");
}

}  // namespace
}  // namespace csm::macro
