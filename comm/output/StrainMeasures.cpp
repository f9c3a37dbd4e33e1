#include "comm/output/StrainMeasures.hpp"

#include <cmath>

namespace csm::output {

Eigen::Matrix2d green_lagrange(const Eigen::Matrix2d& F) {
  return 0.5 * (F.transpose() * F - Eigen::Matrix2d::Identity());
}

double von_mises_strain(const Eigen::Matrix2d& E) {
  const double mean = E.trace() / 3.0;
  const double d11 = E(0, 0) - mean;
  const double d22 = E(1, 1) - mean;
  const double d33 = -mean;
  const double shear = 0.5 * (E(0, 1) + E(1, 0));
  const double contracted = d11 * d11 + d22 * d22 + d33 * d33 + 2.0 * shear * shear;
  return std::sqrt(2.0 / 3.0 * contracted);
}

}  // namespace csm::output
