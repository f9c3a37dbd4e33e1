#include "comm/app/VePoint.hpp"

#include "comm/app/FaultInjection.hpp"

namespace csm::app {

macro::PointResponse to_point_response(const micro::VeResponse& r) {
  macro::PointResponse out;
  out.cauchy = r.cauchy;
  out.piola = r.piola;
  out.tangent = r.tangent;
  out.has_tangent = r.has_tangent;
  out.stats.void_ratio = r.void_ratio;
  out.stats.coordination = r.coordination;
  out.stats.cohesive_coordination = r.cohesive_coordination;
  out.stats.broken_bonds = r.broken_bonds;
  out.stats.unbalanced_force_ratio = r.unbalanced_force_ratio;
  out.stats.dem_steps = r.dem_steps;
  out.stats.implicit_iterations = r.implicit_iterations;
  out.stats.implicit = r.path == micro::SolverPath::implicit;
  out.stats.fallback = r.path == micro::SolverPath::fallback;
  out.stats.avalanche = r.avalanche;
  out.stats.largest_rupture_index = r.largest_rupture_index;
  out.stats.kinetic_energy_density = r.kinetic_energy_density;
  out.stats.converged = r.converged;
  out.stats.wall_s = r.wall_s;
  out.ok = r.converged;
  out.failure = r.converged ? std::string() : "VE did not reach equilibrium: " + r.failure;
  return out;
}

macro::PointResponse VePoint::evaluate(const macro::Tensor2& F, bool want_tangent) {
  macro::PointResponse response = to_point_response(point_.evaluate(F, want_tangent));
  const auto& fault = injected_ve_fault();
  if (fault && fault->fires(point_.committed().deformation_gradient())) fault->apply(response);
  return response;
}

macro::PointResponse VePoint::advance(const macro::Tensor2& L, double dt) {
  const micro::VeResponse r = point_.advance(L, dt);
  macro::PointResponse response = to_point_response(r);
  if (!r.converged) response.failure = "VE could not advance: " + r.failure;
  return response;
}

}  // namespace csm::app
