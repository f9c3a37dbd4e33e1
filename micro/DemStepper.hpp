#pragma once
/// One DEM step of a VE with Gear dynamics or FIRE relaxation, the cell moved to a given H
/// (owns the integrator's constants and FIRE's adaptive state; the VE owns the grains).
#include "micro/ContactForces.hpp"
#include "micro/FireRelaxation.hpp"
#include "micro/GearPredictorCorrector.hpp"
#include "micro/Settings.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

#include <optional>

namespace csm::micro {

class DemStepper {
 public:
  /// `dt` is Gear's step and FIRE's first step (cut to FIRE's largest, 0.15·dt_unit);
  /// `dt_unit` = √(m_min/kn).
  DemStepper(const VolumeElement& ve, const DynamicsSettings& s, double dt, double dt_unit);

  /// Moves the cell to H_new (affinely, grains keep their reduced coordinates), updates the
  /// contact forces with the velocity gradient of that move and advances the grains.
  void step(VolumeElement& ve, ContactForces& forces, const Eigen::Matrix2d& H_new);

 private:
  std::optional<GearPredictorCorrector> gear_;
  std::optional<FireRelaxation> fire_;
};

}  // namespace csm::micro
