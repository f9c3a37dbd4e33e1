#pragma once
/// The 1 × 2 Q8 specimen (10 mm × 20 mm) of the load-stepping tests, confined at 7 MPa and
/// loaded to 0.8 % unless a test says otherwise.
#include "macro/BiaxialSettings.hpp"

namespace csm::macro::testing {

inline BiaxialSettings small_specimen() {
  BiaxialSettings s;
  s.width = 0.01;
  s.height = 0.02;
  s.nx = 1;
  s.ny = 2;
  s.confining_pressure = 7e6;
  s.final_axial_strain = 0.008;
  return s;
}

}  // namespace csm::macro::testing
