#pragma once
/// FIRE, the fast inertial relaxation engine (Bitzek et al., PRL 97, 170201, 2006), as a
/// quasi-static alternative to Gear dynamics (owns its adaptive step and mixing state only).
///
/// Semi-implicit Euler in fictitious time on the grains' fluctuations, with the velocity mixed
/// toward the force, v ← (1−α)v + α|v|F̂, while the power F·v stays positive, the step growing
/// to dt_max; on a negative power the grains stop, the step halves and α resets. Rotations join
/// the global vectors as r·ω and T/r, so every degree of freedom is a length rate and a force.
#include "micro/InverseMasses.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

#include <vector>

namespace csm::micro {

class FireRelaxation {
 public:
  FireRelaxation(const VolumeElement& ve, double dt_start, double dt_max);

  /// Advances positions and rotations by the current velocities (before the force update).
  void move(GrainArrays& g) const;
  /// Velocity update from the forces, FIRE mixing and step adaptation.
  void accelerate(GrainArrays& g, const Eigen::Matrix2d& H, const std::vector<double>& fx,
                  const std::vector<double>& fy, const std::vector<double>& torque);

  [[nodiscard]] double dt() const { return dt_; }

 private:
  double dt_, dt_max_, alpha_;
  int positive_steps_ = 0;
  InverseMasses inverse_;
};

}  // namespace csm::micro
