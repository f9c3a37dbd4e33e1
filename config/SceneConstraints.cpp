// The scene's cross-key rules: defaults that follow from other keys, and constraints between keys.
#include "config/SceneConstraints.hpp"

#include "config/SceneText.hpp"
#include "config/ShortestNumber.hpp"

#include <array>
#include <cmath>
#include <string>
#include <utility>

namespace csm::config {
namespace {

/// min_increment <= initial_increment <= max_increment. The message blames the key the file gave,
/// so a user who only set initial_increment is pointed at it.
void order_increments(const SolverParams& solver, const ReadContext& ctx) {
  const auto blame = [&](const std::string& bound) {
    return ctx.given(bound) ? bound : std::string("solver.initial_increment");
  };
  const std::string values = " (min " + shortest_text(solver.min_increment) + ", initial " +
                             shortest_text(solver.initial_increment) + ", max " +
                             shortest_text(solver.max_increment) + ")";
  if (solver.min_increment > solver.initial_increment)
    ctx.fail_given(blame("solver.min_increment"),
                   "solver.min_increment must not exceed solver.initial_increment" + values);
  if (solver.max_increment < solver.initial_increment)
    ctx.fail_given(blame("solver.max_increment"),
                   "solver.max_increment must not be below solver.initial_increment" + values);
}

/// The gauge of path.control gauge: two node lines, the upper above the lower, in the specimen.
void check_gauge(const Scene& s, const ReadContext& ctx) {
  const PathParams& p = s.path;
  if (p.min_increment > p.max_increment)
    ctx.fail_given(ctx.given("path.min_increment") ? "path.min_increment" : "path.max_increment",
                   "path.min_increment must not exceed path.max_increment (min " +
                       shortest_text(p.min_increment) + ", max " + shortest_text(p.max_increment) +
                       ")");
  if (p.control != PathControl::gauge) return;
  if (!ctx.given("path.gauge_top") || !(p.gauge_top > p.gauge_bottom))
    ctx.fail_given(ctx.given("path.gauge_top") ? "path.gauge_top" : "path.control",
                   "path.control gauge needs path.gauge_top above path.gauge_bottom (got " +
                       shortest_text(p.gauge_bottom) + " and " + shortest_text(p.gauge_top) + ")");
  const double spacing = s.specimen.height / (2.0 * s.specimen.ny);
  for (const auto& [key, y] :
       {std::pair{"path.gauge_bottom", p.gauge_bottom}, std::pair{"path.gauge_top", p.gauge_top}}) {
    const double line = y / spacing;
    if (y > s.specimen.height || std::abs(line - std::round(line)) > 1e-9 * (2.0 * s.specimen.ny))
      ctx.fail_given(key, "must lie on a node line of the mesh, a multiple of height / (2 ny) = " +
                              shortest_text(spacing) + " m up to the height " +
                              shortest_text(s.specimen.height) + " m, got " + shortest_text(y));
  }
}

/// The settled rows' own keys, each with whether the scene moved it from its default.
std::array<std::pair<const char*, bool>, 3> settle_keys(const SolverParams& solver) {
  const SolverParams d;
  return {{{"solver.settle_damping", solver.settle_damping != d.settle_damping},
           {"solver.settle_window", solver.settle_window != d.settle_window},
           {"solver.settle_max_steps", solver.settle_max_steps != d.settle_max_steps}}};
}

/// The settled rows' keys: their own only with solver.settle_rows, which ramps the rate within
/// each row in place of loading.rate_ramp_strain.
void check_settled_rows(const Scene& s, const ReadContext& ctx) {
  const Scene d;
  const SolverParams& solver = s.solver;
  if (!solver.settle_rows) {
    for (const auto& [key, differs] : settle_keys(solver))
      if (differs) ctx.fail_given(key, "is read only with solver.settle_rows true");
    return;
  }
  if (s.loading.rate_ramp_strain != d.loading.rate_ramp_strain)
    ctx.fail_given("loading.rate_ramp_strain",
                   "cannot be used with solver.settle_rows: the platen's rate rises and falls "
                   "within each row, over its first and last quarter");
  if (solver.settle_max_steps < solver.settle_window)
    ctx.fail_given(
        ctx.given("solver.settle_max_steps") ? "solver.settle_max_steps" : "solver.settle_window",
        "solver.settle_max_steps (" + std::to_string(solver.settle_max_steps) +
            ") must not be below solver.settle_window (" + std::to_string(solver.settle_window) +
            ")");
}

/// The keys of one scheme refused under the other, and the explicit scheme's rate.
void check_scheme(const Scene& s, const ReadContext& ctx) {
  const bool explicit_scheme = s.solver.scheme == MacroScheme::explicit_dynamics;
  const std::string scheme = explicit_scheme ? "explicit" : "implicit";
  const auto refuse = [&](const std::string& key, const std::string& why) {
    ctx.fail_given(key, "cannot be used with solver.scheme " + scheme + ": " + why);
  };
  if (!explicit_scheme) {
    // Refused when set to other than the default: a resolved scene (a checkpoint's, `csm
    // check`'s output) lists every key with its value.
    const Scene d;
    for (const auto& [key, differs] :
         {std::pair{"loading.inertial_number", s.loading.inertial_number != 0.0},
          std::pair{"loading.axial_strain_rate", s.loading.axial_strain_rate != 0.0},
          std::pair{"loading.rate_ramp_strain",
                    s.loading.rate_ramp_strain != d.loading.rate_ramp_strain},
          std::pair{"solver.time_step_safety",
                    s.solver.time_step_safety != d.solver.time_step_safety},
          std::pair{"solver.time_step", s.solver.time_step != 0.0},
          std::pair{"solver.local_damping", s.solver.local_damping != 0.0},
          std::pair{"solver.mesh_mass_scale", s.solver.mesh_mass_scale != d.solver.mesh_mass_scale},
          std::pair{"solver.settle_rows", s.solver.settle_rows}})
      if (differs) refuse(key, "it is the explicit scheme's");
    for (const auto& [key, differs] : settle_keys(s.solver))
      if (differs) refuse(key, "it is the explicit scheme's");
    if (s.output.strain_interval != d.output.strain_interval)
      refuse("output.strain_interval", "it is the explicit scheme's");
    return;
  }
  const bool by_number = s.loading.inertial_number > 0.0,
             by_rate = s.loading.axial_strain_rate > 0.0;
  if (by_number && by_rate)
    ctx.fail_given("loading.axial_strain_rate",
                   "give the platen's rate once: loading.inertial_number or "
                   "loading.axial_strain_rate, not both");
  if (!by_number && !by_rate)
    ctx.fail_given(
        ctx.given("loading.inertial_number") ? "loading.inertial_number" : "solver.scheme",
        "the explicit scheme needs the platen's rate: loading.inertial_number > 0 or "
        "loading.axial_strain_rate > 0");
  if (s.solver.max_rupture_passes > 0)
    refuse("solver.max_rupture_passes", "bonds break inside the VEs' dynamics (set it to 0)");
  if (s.solver.rupture_overshoot > 0.0) refuse("solver.rupture_overshoot", "no rupture passes");
  if (s.path.control != PathControl::platen)
    refuse("path.control", "the platen moves at the loading's rate (set it to platen)");
  if (s.dem.integrator != Integrator::gear)
    refuse("dem.integrator", "FIRE's time is fictitious (set it to gear)");
  check_settled_rows(s, ctx);
}

}  // namespace

void resolve(Scene& s, const ReadContext& ctx, const std::string& default_name) {
  if (!ctx.given("name")) s.name = default_name;
  // The name becomes a folder name (the default output folder out/<name>).
  // 255 bytes: NAME_MAX of the common file systems (ext4, XFS, NTFS, APFS).
  if (s.name.empty() || s.name == "." || s.name == ".." || s.name.size() > 255 ||
      s.name.find_first_of("/\\") != std::string::npos)
    ctx.fail_given("name",
                   "must be usable as a folder name (not empty, no '/', at most 255 bytes), got '" +
                       excerpt(s.name) + "'");
  if (!ctx.given("preparation.pressure")) s.preparation.pressure = s.loading.confining_pressure;

  order_increments(s.solver, ctx);
  // The default rupture passes are the implicit scheme's; the explicit one breaks bonds in the
  // VEs' dynamics, and refuses passes only where the scene asks for them.
  if (s.solver.scheme == MacroScheme::explicit_dynamics && !ctx.given("solver.max_rupture_passes"))
    s.solver.max_rupture_passes = 0;
  check_scheme(s, ctx);
  check_gauge(s, ctx);
  // The correction acceptance with no correction test would be the equilibrium one in disguise.
  if (s.solver.acceptance == Acceptance::correction && s.solver.correction_rtol == 0.0)
    ctx.fail_given(
        ctx.given("solver.correction_rtol") ? "solver.correction_rtol" : "solver.acceptance",
        "the correction acceptance needs solver.correction_rtol > 0 (got 0)");
  // The overshoot is of bonds the VEs hold for the rupture passes; without passes none is held.
  if (s.solver.rupture_overshoot > 0.0 && s.solver.max_rupture_passes == 0)
    ctx.fail_given(
        ctx.given("solver.rupture_overshoot") ? "solver.rupture_overshoot"
                                              : "solver.max_rupture_passes",
        "an overshoot of " + shortest_text(s.solver.rupture_overshoot) +
            " needs solver.max_rupture_passes > 0: it is of the bonds the VEs hold for the "
            "rupture passes (got 0 passes)");
  if (s.tangent.reuse_while_status_holds && s.tangent.kind == TangentKind::numerical)
    ctx.fail_given("tangent.reuse_while_status_holds",
                   "is for the analytical tangents (tangent.kind contact or condensed), not for "
                   "numerical");
  if (s.solver.overshoot_at_iterates && s.solver.rupture_overshoot == 0.0)
    ctx.fail_given("solver.overshoot_at_iterates",
                   "is a test of solver.rupture_overshoot, which is 0: set both or neither");

  const auto& [ix, iy] = s.localisation.element;
  const std::string mesh = " the mesh of " + std::to_string(s.specimen.nx) + " x " +
                           std::to_string(s.specimen.ny) + " elements";
  if (ix >= s.specimen.nx || iy >= s.specimen.ny)
    ctx.fail_given("localisation.element", std::string("[") + std::to_string(ix) + ", " +
                                               std::to_string(iy) + "] lies outside" + mesh +
                                               " (0-based indices)");
  const auto& [across, up] = s.localisation.block;
  if (across > s.specimen.nx - ix || up > s.specimen.ny - iy)  // ix < nx and iy < ny here
    ctx.fail_given(ctx.given("localisation.block") ? "localisation.block" : "localisation.element",
                   "a block of " + std::to_string(across) + " x " + std::to_string(up) +
                       " elements from [" + std::to_string(ix) + ", " + std::to_string(iy) +
                       "] reaches past" + mesh);
}

}  // namespace csm::config
