#pragma once
/// The scene turned into each layer's own parameter structs (stateless conversions).
///
/// config/ holds the user's dimensionless, validated numbers; micro/ and macro/ take their own
/// dimensional structs. This is the one place that knows both, so the conversion of DESIGN.md's
/// normalisation (σ0 = preparation.pressure, ⟨a⟩ = grains.mean_radius) is written once.
#include "comm/MpiFarm.hpp"
#include "config/Scene.hpp"
#include "macro/BiaxialSettings.hpp"
#include "macro/ExplicitDynamics.hpp"
#include "micro/ContactParameters.hpp"
#include "micro/Settings.hpp"

namespace csm::app {

macro::BiaxialSettings biaxial_settings(const config::Scene& scene);
macro::LoadStepping load_stepping(const config::Scene& scene);
macro::PathFollowing path_following(const config::Scene& scene);
/// The explicit scheme's settings (solver.scheme explicit): the platen's rate from
/// loading.inertial_number or loading.axial_strain_rate, the time step, the row interval.
macro::ExplicitSettings explicit_settings(const config::Scene& scene);

/// The contact law of the scene's VEs; `bond_strength_factor` scales fnc, ftc and Mc (the
/// weakened element of the localisation trigger), leaving stiffnesses and friction alone.
micro::ContactParameters contact_parameters(const config::Scene& scene,
                                            double bond_strength_factor = 1.0);
micro::DynamicsSettings dynamics_settings(const config::Scene& scene);
micro::TangentSettings tangent_settings(const config::Scene& scene);
micro::PackingSettings packing_settings(const config::Scene& scene);
micro::PreparationSettings preparation_settings(const config::Scene& scene);
comm::FarmSettings farm_settings(const config::Scene& scene);

}  // namespace csm::app
