#pragma once
/// The answer of one VE evaluation: stresses, tangent and micro statistics (plain value type).
#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace csm::micro {

/// Which solver answered an evaluation: the DEM's dynamic relaxation, the implicit increment, or
/// the dynamic relaxation after the implicit increment did not converge.
enum class SolverPath : std::uint8_t { dynamic = 0, implicit = 1, fallback = 2 };

struct VeResponse {
  Eigen::Matrix2d cauchy = Eigen::Matrix2d::Zero();   ///< σ, tension positive (Pa)
  Eigen::Matrix2d piola = Eigen::Matrix2d::Zero();    ///< P = J σ F⁻ᵀ (Pa)
  Eigen::Matrix4d tangent = Eigen::Matrix4d::Zero();  ///< A(2i+j, 2k+l) = ∂P_ij/∂F_kl
  Eigen::Matrix2d deformation_gradient = Eigen::Matrix2d::Identity();  ///< F reached
  bool has_tangent = false;
  double void_ratio = 0.0;
  double coordination = 0.0;           ///< Z = 2·contacts/N
  double cohesive_coordination = 0.0;  ///< Zc = 2·bonded/N
  std::int64_t broken_bonds = 0;       ///< since bonding
  double unbalanced_force_ratio = 0.0;
  std::int64_t dem_steps = 0;            ///< DEM steps of this evaluation (tangent included)
  std::int64_t hold_steps = 0;           ///< of them, the dynamic relaxation's after its ramp
  std::int64_t implicit_iterations = 0;  ///< Newton corrections of its implicit increment
  SolverPath path = SolverPath::dynamic;
  bool avalanche = false;  ///< the trial avalanched and is its step's start from now (VolumePoint)
  /// The largest rupture index ζ of the intact bonds at the end, with held bonds (above 1 where
  /// the trial overloads a bond); 0 when the bonds break inside the trial.
  double largest_rupture_index = 0.0;
  /// Kinetic energy of the grains' fluctuations per unit area of the cell (J/m³), after an
  /// advance (CellFlow.hpp); 0 after an evaluation, which ends at rest or near it.
  double kinetic_energy_density = 0.0;
  bool converged = false;
  double wall_s = 0.0;
  std::string failure;  ///< why converged is false; empty otherwise
};

}  // namespace csm::micro
