#pragma once
/// Small prepared VEs at an extreme material setting, and the drained biaxial path that loads them.
#include "micro/ContactParameters.hpp"
#include "micro/MixedControl.hpp"
#include "micro/Preparation.hpp"
#include "micro/Settings.hpp"
#include "micro/VeResponse.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace csm::micro::extremes {

constexpr double kRadius = 1.3e-4;  // m, the scene default ⟨a⟩

/// The scene's dimensionless contact law (docs/scene-reference.md defaults) with the knobs the
/// extremes turn: σ0, κ, μ and the bond strengths fnc/(σ0⟨a⟩) = ftc/(σ0⟨a⟩).
struct Material {
  double sigma0 = 7.0e6;
  double kappa = 750.0;
  double friction = 0.5;
  double strength = 6.0;

  [[nodiscard]] ContactParameters contact() const {
    return ContactParameters::from_dimensionless(kappa, 1.0, friction, strength, strength, 0.1, 2.0,
                                                 sigma0, kRadius);
  }
};

inline PackingSettings packing(int grains, std::uint64_t seed = 1) {
  PackingSettings p;
  p.count = grains;
  p.mean_radius = kRadius;
  p.seed = seed;
  return p;
}

/// The scene's default preparation at σ0.
inline PreparationSettings preparation(const Material& m) {
  PreparationSettings p;
  p.pressure = m.sigma0;
  return p;
}

/// A VE of `grains` disks compacted to σ0 and bonded, with the scene's default preparation.
inline VolumeElement prepared(int grains, const Material& m, const DynamicsSettings& dynamics = {},
                              std::uint64_t seed = 1) {
  return prepare_volume_element(packing(grains, seed), preparation(m), m.contact(), dynamics);
}

/// Mean pressure p = −tr σ / 2 of a Cauchy stress (compression positive).
inline double pressure(const Eigen::Matrix2d& cauchy) { return -0.5 * cauchy.trace(); }

/// Drained biaxial compression along 2 under σ11 = −σ3: `rows` rows of axial strain `increment`
/// (F22 = 1 − k·increment), F12 = F21 = 0.
inline std::vector<PathRow> drained_compression(double sigma3, double increment, int rows) {
  std::vector<PathRow> path;
  for (int k = 1; k <= rows; ++k) {
    PathRow row;
    row.stress_controlled = {true, false, false, false};
    row.value = {-sigma3, 0.0, 0.0, 1.0 - increment * k};
    path.push_back(row);
  }
  return path;
}

/// Axial deviator σ_a − σ_r = σ11 − σ22 of compression along 2 (compression positive).
inline double axial_deviator(const Eigen::Matrix2d& cauchy) { return cauchy(0, 0) - cauchy(1, 1); }

/// q = σ1 − σ3 and sin φ = q/(σ1 + σ3) of a Cauchy stress (compression positive principal values).
struct StressRatio {
  double q = 0.0;
  double sin_phi = 0.0;
  double sigma_min = 0.0;  ///< smaller principal compression (negative = tension)
};

inline StressRatio stress_ratio(const Eigen::Matrix2d& cauchy) {
  const Eigen::Matrix2d s = -0.5 * (cauchy + cauchy.transpose());
  const double centre = 0.5 * s.trace();
  const double radius = std::hypot(0.5 * (s(0, 0) - s(1, 1)), s(0, 1));
  return {2.0 * radius, centre > 0.0 ? radius / centre : 0.0, centre - radius};
}

/// Every response converged with a finite stress (NaN never leaves a VE).
inline ::testing::AssertionResult all_converged_and_finite(const std::vector<VeResponse>& path) {
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (!path[k].converged)
      return ::testing::AssertionFailure() << "row " << k + 1 << ": " << path[k].failure;
    if (!path[k].cauchy.allFinite() || !path[k].deformation_gradient.allFinite())
      return ::testing::AssertionFailure() << "row " << k + 1 << ": non-finite stress or F";
  }
  return ::testing::AssertionSuccess();
}

}  // namespace csm::micro::extremes
