// flatten/unflatten of VolumePoint: the committed VE's columns plus the settings as one-row
// columns of the `ve` table, so a checkpointed point is self-contained.
#include "micro/FlatColumns.hpp"
#include "micro/VolumePoint.hpp"

#include <array>
#include <string_view>

namespace csm::micro {
namespace {

/// Settings whose columns older checkpoints lack.
bool optional_setting(std::string_view name) { return name == "dynamics_implicit_substep"; }

}  // namespace

template <class Point>
auto VolumePoint::real_settings(Point& p) {
  auto& c = p.contact_;
  auto& d = p.dynamics_;
  return std::array{std::pair{"contact_kn", &c.kn},
                    std::pair{"contact_kt", &c.kt},
                    std::pair{"contact_kr", &c.kr},
                    std::pair{"contact_mu", &c.mu},
                    std::pair{"contact_fnc", &c.fnc},
                    std::pair{"contact_ftc", &c.ftc},
                    std::pair{"contact_Mc", &c.Mc},
                    std::pair{"contact_lr", &c.lr},
                    std::pair{"contact_nf", &c.nf},
                    std::pair{"dynamics_time_step_factor", &d.time_step_factor},
                    std::pair{"dynamics_local_damping", &d.local_damping},
                    std::pair{"dynamics_viscous_damping", &d.viscous_damping},
                    std::pair{"dynamics_inertial_number", &d.inertial_number},
                    std::pair{"dynamics_stress_tolerance", &d.stress_tolerance},
                    std::pair{"dynamics_force_tolerance", &d.force_tolerance},
                    std::pair{"dynamics_implicit_substep", &d.implicit_substep},
                    std::pair{"tangent_perturbation", &p.tangent_.perturbation}};
}

FlatState VolumePoint::flatten() const {
  FlatState flat = committed_.flatten();
  for (auto [name, value] : real_settings(*this))
    flat.reals.push_back({StateTable::ve, name, {*value}});
  const auto add_int = [&](const char* name, std::int64_t value) {
    flat.ints.push_back({StateTable::ve, name, {value}});
  };
  add_int("dynamics_integrator", static_cast<std::int64_t>(dynamics_.integrator));
  add_int("dynamics_min_steps_per_increment", dynamics_.min_steps_per_increment);
  add_int("dynamics_hold_window", dynamics_.hold_window);
  add_int("dynamics_max_steps", dynamics_.max_steps);
  add_int("dynamics_trial_start", static_cast<std::int64_t>(dynamics_.trial_start));
  add_int("dynamics_hold_ruptures", dynamics_.hold_ruptures ? 1 : 0);
  add_int("dynamics_solver", static_cast<std::int64_t>(dynamics_.solver));
  add_int("dynamics_implicit_max_iterations", dynamics_.implicit_max_iterations);
  add_int("dynamics_avalanche_windows", dynamics_.avalanche_windows);
  add_int("tangent_kind", static_cast<std::int64_t>(tangent_.kind));
  add_int("tangent_scheme", static_cast<std::int64_t>(tangent_.scheme));
  return flat;
}

VolumePoint VolumePoint::unflatten(const FlatState& flat) {
  VolumePoint p;
  p.committed_ = VolumeElement::unflatten(flat);
  // Columns added after format version 3's first checkpoints are optional: a point without them
  // keeps the defaults (the dynamic solver), as it ran.
  for (auto [name, value] : real_settings(p))
    if (has_column(flat.reals, StateTable::ve, name) || !optional_setting(name))
      *value = find_column(flat.reals, StateTable::ve, name, 1).front();
  const auto get = [&](const char* name) {
    return find_column(flat.ints, StateTable::ve, name, 1).front();
  };
  const auto integrator = get("dynamics_integrator"), kind = get("tangent_kind"),
             scheme = get("tangent_scheme"), trial_start = get("dynamics_trial_start");
  require(integrator == 0 || integrator == 1, "unflatten: dynamics_integrator must be 0 or 1");
  require(kind >= 0 && kind <= 2, "unflatten: tangent_kind must be 0, 1 or 2");
  require(trial_start >= 0 && trial_start <= 2,
          "unflatten: dynamics_trial_start must be 0, 1 or 2");
  require(scheme == 0 || scheme == 1, "unflatten: tangent_scheme must be 0 or 1");
  p.dynamics_.integrator = static_cast<Integrator>(integrator);
  p.dynamics_.min_steps_per_increment = static_cast<int>(get("dynamics_min_steps_per_increment"));
  p.dynamics_.hold_window = static_cast<int>(get("dynamics_hold_window"));
  p.dynamics_.max_steps = get("dynamics_max_steps");
  p.dynamics_.trial_start = static_cast<TrialStart>(trial_start);
  p.dynamics_.hold_ruptures = has_column(flat.ints, StateTable::ve, "dynamics_hold_ruptures") &&
                              get("dynamics_hold_ruptures") == 1;
  if (has_column(flat.ints, StateTable::ve, "dynamics_solver")) {
    const auto solver = get("dynamics_solver");
    require(solver >= 0 && solver <= 2, "unflatten: dynamics_solver must be 0, 1 or 2");
    p.dynamics_.solver = static_cast<VeSolver>(solver);
    p.dynamics_.implicit_max_iterations = static_cast<int>(get("dynamics_implicit_max_iterations"));
  }
  if (has_column(flat.ints, StateTable::ve, "dynamics_avalanche_windows"))
    p.dynamics_.avalanche_windows = static_cast<int>(get("dynamics_avalanche_windows"));
  p.tangent_.kind = static_cast<TangentKind>(kind);
  p.tangent_.scheme = static_cast<DifferenceScheme>(scheme);
  p.contact_.validate();
  p.dynamics_.validate();
  p.tangent_.validate();
  return p;
}

}  // namespace csm::micro
