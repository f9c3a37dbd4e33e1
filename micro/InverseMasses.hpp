#pragma once
/// Per-grain inverse mass 1/m and inverse rotational inertia 1/I (I = ½mr², disks per unit
/// thickness) of a VE, computed once by the integrator that owns them.
#include "micro/VolumeElement.hpp"

#include <vector>

namespace csm::micro {

struct InverseMasses {
  explicit InverseMasses(const VolumeElement& ve) {
    const std::size_t n = ve.grain_count();
    mass.resize(n);
    inertia.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double m = ve.mass(k), r = ve.grains.radius[k];
      mass[k] = 1.0 / m;
      inertia[k] = 1.0 / (0.5 * m * r * r);
    }
  }

  std::vector<double> mass, inertia;
};

}  // namespace csm::micro
