#include "macro/BiaxialSettings.hpp"

#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>

namespace csm::macro {

namespace {
void require(bool ok, const std::string& owner, const std::string& field, const std::string& rule,
             double value) {
  if (!ok) {
    throw std::invalid_argument(owner + "." + field + " must be " + rule + " (got " +
                                std::to_string(value) + ")");
  }
}

template <class Choice>
Choice choose(const std::string& what, const std::string& name,
              std::initializer_list<std::pair<const char*, Choice>> choices) {
  std::string accepted;
  for (const auto& [key, value] : choices) {
    if (name == key) return value;
    accepted += accepted.empty() ? key : std::string(" | ") + key;
  }
  throw std::invalid_argument("unknown " + what + " '" + name + "' (expected " + accepted + ")");
}
}  // namespace

BiaxialLoading loading_from_name(const std::string& name) {
  return choose<BiaxialLoading>(
      "loading", name,
      {{"compression", BiaxialLoading::compression}, {"extension", BiaxialLoading::extension}});
}

PlatenFriction platen_from_name(const std::string& name) {
  return choose<PlatenFriction>(
      "platen", name, {{"smooth", PlatenFriction::smooth}, {"rough", PlatenFriction::rough}});
}

LineSearch line_search_from_name(const std::string& name) {
  return choose<LineSearch>(
      "line search", name,
      {{"bt", LineSearch::bt}, {"basic", LineSearch::basic}, {"l2", LineSearch::l2}});
}

CorrectionReference correction_reference_from_name(const std::string& name) {
  return choose<CorrectionReference>(
      "correction reference", name,
      {{"displacement", CorrectionReference::displacement}, {"step", CorrectionReference::step}});
}

Acceptance acceptance_from_name(const std::string& name) {
  return choose<Acceptance>(
      "acceptance", name,
      {{"equilibrium", Acceptance::equilibrium}, {"correction", Acceptance::correction}});
}

StepPredictor predictor_from_name(const std::string& name) {
  return choose<StepPredictor>(
      "predictor", name, {{"axial", StepPredictor::axial}, {"secant", StepPredictor::secant}});
}

PathControl path_control_from_name(const std::string& name) {
  return choose<PathControl>("path control", name,
                             {{"platen", PathControl::platen},
                              {"lateral", PathControl::lateral},
                              {"gauge", PathControl::gauge}});
}

void PathFollowing::validate(const BiaxialSettings& specimen) const {
  const std::string s = "PathFollowing";
  require(min_increment > 0.0, s, "min_increment", "> 0", min_increment);
  require(max_increment >= min_increment, s, "max_increment", ">= min_increment", max_increment);
  if (control != PathControl::gauge) return;
  require(gauge_bottom >= 0.0, s, "gauge_bottom", ">= 0", gauge_bottom);
  require(gauge_top > gauge_bottom, s, "gauge_top", "> gauge_bottom", gauge_top);
  require(gauge_top <= specimen.height, s, "gauge_top", "<= the specimen's height", gauge_top);
}

void BiaxialSettings::validate() const {
  const std::string s = "BiaxialSettings";
  require(width > 0.0 && std::isfinite(width), s, "width", "> 0", width);
  require(height > 0.0 && std::isfinite(height), s, "height", "> 0", height);
  require(nx >= 1, s, "nx", ">= 1", nx);
  require(ny >= 1, s, "ny", ">= 1", ny);
  require(confining_pressure >= 0.0 && std::isfinite(confining_pressure), s, "confining_pressure",
          ">= 0", confining_pressure);
  require(final_axial_strain > 0.0 && final_axial_strain < 1.0, s, "final_axial_strain",
          "in (0, 1)", final_axial_strain);
}

void LoadStepping::validate() const {
  const std::string s = "LoadStepping";
  require(min_increment > 0.0, s, "min_increment", "> 0", min_increment);
  require(max_increment >= min_increment, s, "max_increment", ">= min_increment", max_increment);
  require(initial_increment >= min_increment && initial_increment <= max_increment, s,
          "initial_increment", "within [min_increment, max_increment]", initial_increment);
  require(growth_factor >= 1.0, s, "growth_factor", ">= 1", growth_factor);
  require(cut_factor > 0.0 && cut_factor < 1.0, s, "cut_factor", "in (0, 1)", cut_factor);
  require(easy_iterations >= 0, s, "easy_iterations", ">= 0", easy_iterations);
  require(max_iterations >= 1, s, "max_iterations", ">= 1", max_iterations);
  require(tangent_every >= 0, s, "tangent_every", ">= 0", tangent_every);
  require(residual_rtol >= 0.0, s, "residual_rtol", ">= 0", residual_rtol);
  require(residual_atol >= 0.0, s, "residual_atol", ">= 0", residual_atol);
  require(correction_rtol >= 0.0, s, "correction_rtol", ">= 0", correction_rtol);
  require(residual_rtol > 0.0 || residual_atol > 0.0, s, "residual_rtol or residual_atol",
          "> 0 for one of them at least", 0.0);
  require(acceptance == Acceptance::equilibrium || correction_rtol > 0.0, s, "correction_rtol",
          "> 0 with the correction acceptance", correction_rtol);
  require(max_rupture_passes >= 0, s, "max_rupture_passes", ">= 0", max_rupture_passes);
  require(rupture_overshoot >= 0.0, s, "rupture_overshoot", ">= 0", rupture_overshoot);
  require(rupture_overshoot == 0.0 || max_rupture_passes > 0, s, "rupture_overshoot",
          "0 without rupture passes (max_rupture_passes 0)", rupture_overshoot);
  require(!overshoot_at_iterates || rupture_overshoot > 0.0, s, "overshoot_at_iterates",
          "false without a rupture_overshoot", rupture_overshoot);
  require(stagnation_window >= 0, s, "stagnation_window", ">= 0", stagnation_window);
}

}  // namespace csm::macro
