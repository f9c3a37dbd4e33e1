#pragma once
/// Parameters of the plane-strain biaxial test and of its adaptive load stepping.
///
/// Plain structs filled by the scene loader (config/ converts the scene into them); macro/
/// validates them itself and names the offending field in the error.
#include "macro/SnesNewton.hpp"

#include <string>

namespace csm::macro {

enum class BiaxialLoading { compression, extension };
enum class PlatenFriction { smooth, rough };

/// The scene's names of the choices ("compression" | "extension", "smooth" | "rough",
/// "bt" | "basic" | "l2"); std::invalid_argument listing the accepted names otherwise.
BiaxialLoading loading_from_name(const std::string& name);
PlatenFriction platen_from_name(const std::string& name);
LineSearch line_search_from_name(const std::string& name);
CorrectionReference correction_reference_from_name(const std::string& name);
Acceptance acceptance_from_name(const std::string& name);

/// The first Newton iterate of a load step: the last field plus a uniform axial strain
/// increment, or plus the last step's displacement increment scaled to the new step (secant).
enum class StepPredictor { axial, secant };
StepPredictor predictor_from_name(const std::string& name);

/// The specimen, its mesh and the loading programme.
struct BiaxialSettings {
  double width = 0.011;   ///< m
  double height = 0.022;  ///< m, the axial (y) direction
  int nx = 5;
  int ny = 10;
  BiaxialLoading loading = BiaxialLoading::compression;
  /// sigma3 in Pa on the lateral faces; > 0, or exactly 0 for an unconfined (uniaxial) test.
  double confining_pressure = 7e6;
  /// Magnitude of the axial strain to reach (> 0 in compression and in extension).
  double final_axial_strain = 0.08;
  PlatenFriction platen = PlatenFriction::smooth;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// What a load step prescribes: the platen displacement (displacement control), or a measure
/// of the specimen's deformation that keeps growing through the peak and a snap-back, the
/// platen displacement being found by the solve (indirect displacement control):
/// - lateral: the lateral expansion, mean u_x of the right face minus that of the left face
///   (the circumferential-strain control of laboratory tests on brittle rock);
/// - gauge: the axial shortening between two node lines (an extensometer across a zone).
/// Both are reversed in extension, so that the measure grows as the test goes on.
enum class PathControl { platen, lateral, gauge };
PathControl path_control_from_name(const std::string& name);

/// The path-following settings of the biaxial test. Increments are of the control strain, the
/// measure's change over its length (the width for lateral, the gauge length for gauge); the
/// first step of a run is always displacement controlled, and sets the first increment.
struct PathFollowing {
  PathControl control = PathControl::platen;
  double gauge_bottom = 0.0;  ///< m, reference height of the gauge's lower node line
  double gauge_top = 0.0;     ///< m, of its upper one
  double min_increment = 1e-7;
  double max_increment = 1e-3;

  /// Throws std::invalid_argument naming the first bad field (gauge lines inside the specimen).
  void validate(const BiaxialSettings& specimen) const;
};

/// Adaptive load stepping and the Newton tolerances of every step. Increments are in axial
/// strain (magnitude).
struct LoadStepping {
  double initial_increment = 1e-3;
  double min_increment = 1e-6;  ///< below this the run stops (checkpointable state)
  double max_increment = 5e-3;
  double growth_factor = 1.5;  ///< after a step with <= easy_iterations Newton iterations per solve
  double cut_factor = 0.5;     ///< after a failed step
  int easy_iterations = 4;
  int max_iterations = 12;
  int tangent_every = 1;        ///< see NewtonSettings
  double residual_rtol = 1e-8;  ///< of ‖f_boundary‖ (see NewtonSettings)
  double residual_atol = 1e-6;  ///< N/m
  double correction_rtol = 0.0;
  LineSearch line_search = LineSearch::bt;
  CorrectionReference correction_reference = CorrectionReference::displacement;
  StepPredictor predictor = StepPredictor::axial;
  Acceptance acceptance = Acceptance::equilibrium;
  /// Rupture passes after a converged solve (MaterialPoints::break_overloaded_bonds), at most
  /// this many per attempt; 0: none (the points break their bonds inside their trials).
  int max_rupture_passes = 0;
  /// With rupture passes: an attempt whose first solve leaves a bond at ζ > 1 +
  /// rupture_overshoot is cut before its ruptures, while the cut increment stays above the
  /// least, so that bonds break near where they reach their strength rather than all at the
  /// end of a long step, loaded by an intact skeleton. 0: no such cut.
  double rupture_overshoot = 0.0;
  /// With rupture_overshoot: the test also runs at every iterate of the first solve, the
  /// predictor included, so that an attempt whose iterates already overload a bond ends there
  /// rather than after a whole solve. It cuts every attempt the test at the solution cuts, and
  /// those whose iterates pass the limit on their way (a stricter rule, never a looser one).
  bool overshoot_at_iterates = false;
  /// See NewtonSettings::stagnation_window; 0: the cap alone ends a solve.
  int stagnation_window = 0;
  /// The points' trials start from the step's last trial (`dem.trial_start: last_trial`), so an
  /// accepted state depends on the path of the Newton iterates: its row is marked equilibrium 0
  /// whatever its residual.
  bool path_dependent_trials = false;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
  [[nodiscard]] NewtonSettings newton() const {
    NewtonSettings s{residual_rtol, residual_atol, correction_rtol,      max_iterations,
                     line_search,   tangent_every, correction_reference, acceptance};
    s.stagnation_window = stagnation_window;
    return s;
  }
};

}  // namespace csm::macro
