#pragma once
/// The diagonal (lumped) mass of a Q8 mesh for the explicit scheme, and the stable time step of
/// central differences on it (stateless functions; the caller owns the vectors).
///
/// Lumping: HRZ (Hinton–Rock–Zienkiewicz). Each element's consistent diagonal ∫ρN_a² dA (3×3
/// Gauss, exact for the quartic N_a² of an affine element) is scaled so that the element's
/// diagonal sums to its mass ∫ρ dA. Unlike row sums, which give the Q8 corners a negative
/// mass (−1/12 of the element's each on a rectangle), HRZ is positive: on a rectangle each
/// corner takes 3/76 of the element mass and each mid-side node 16/76. Both dofs of a node carry
/// its mass.
///
/// Stable step: central differences are stable for ω_max·dt ≤ 2. The largest frequency of the
/// mesh is bounded by the largest of its elements' (the element eigenvalue inequality, Irons
/// and Treharne), each the largest eigenvalue of M_e^{-1/2} K_e M_e^{-1/2} with K_e the
/// symmetric part of the element stiffness from the gps' tangents. The follower pressure's load
/// stiffness (σ3/h against moduli of GPa) is left out.
#include "macro/EquilibriumProblem.hpp"
#include "macro/MaterialPoints.hpp"

#include <Eigen/Core>

#include <vector>

namespace csm::macro {

/// The HRZ-lumped nodal masses of the mesh for a uniform density ρ (kg/m³, per unit thickness),
/// one value per dof (2n + i).
[[nodiscard]] Eigen::VectorXd lumped_mass(const StructuredMesh& mesh, double density);

/// The HRZ weights of one element's nodes (summing to 1) for its reference coordinates X.
[[nodiscard]] Eigen::Matrix<double, 8, 1> hrz_weights(const NodalCoordinates& X);

/// 2/ω_max of the mesh of `problem` lumped at density ρ, with the gps' tangents (each
/// response's A, has_tangent required): the largest stable step of central differences (s),
/// from each element's own lumped mass.
/// Throws std::invalid_argument when a tangent is missing or no element has stiffness.
[[nodiscard]] double stable_time_step(const EquilibriumProblem& problem, double density,
                                      const std::vector<PointResponse>& responses);

}  // namespace csm::macro
