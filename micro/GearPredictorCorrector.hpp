#pragma once
/// The third-order (4-value) Gear predictor-corrector for the grains' reduced positions and
/// rotations (Allen & Tildesley); holds its constants and the grains' inverse masses, the VE
/// owns the values.
///
/// Predictor (Taylor series): r += v dt + a dt²/2 + b dt³/6, v += a dt + b dt²/2, a += b dt.
/// Corrector with Δa = a(F) − a_p and the scaled coefficients (1/6, 5/6, 1, 1/3):
///   r += (1/6)(dt²/2)Δa, v += (5/6)(dt/2)Δa, a += Δa, b += (1/3)(3/dt)Δa.
/// The reduced acceleration is H⁻¹F/m: the cell's own acceleration is not fed back on the grains
/// (quasi-static driving, the usual periodic-DEM simplification). On the harmonic oscillator the
/// scheme is stable for ω·dt < √2 (amplification matrix, see docs/micro.md).
#include "micro/InverseMasses.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

#include <vector>

namespace csm::micro {

class GearPredictorCorrector {
 public:
  /// Stability limit of ω·dt on the undamped harmonic oscillator.
  static constexpr double kOmegaDtLimit = 1.4142135623730951;

  /// `local_damping`: Cundall's coefficient c, the force on each degree of freedom becomes
  /// F − c·|F|·sign(velocity) (fluctuating velocity, real space).
  GearPredictorCorrector(const VolumeElement& ve, double dt, double local_damping);

  void predict(GrainArrays& g) const;
  void correct(GrainArrays& g, const Eigen::Matrix2d& H, const std::vector<double>& fx,
               const std::vector<double>& fy, const std::vector<double>& torque);

  [[nodiscard]] double dt() const { return dt_; }

 private:
  double dt_, damping_;
  InverseMasses inverse_;
};

}  // namespace csm::micro
