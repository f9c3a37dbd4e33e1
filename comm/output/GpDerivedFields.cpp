#include "comm/output/GpDerivedFields.hpp"

#include "comm/output/StrainMeasures.hpp"

namespace csm::output {
namespace {

Table flatten(const std::vector<Eigen::Matrix2d>& tensors) {
  Table table(Eigen::Index(tensors.size()), 4);
  for (Eigen::Index i = 0; i < table.rows(); ++i) {
    const Eigen::Matrix2d& t = tensors[std::size_t(i)];
    table.row(i) << t(0, 0), t(0, 1), t(1, 0), t(1, 1);
  }
  return table;
}

}  // namespace

GpDerivedFields derive_gp_fields(const GaussPointFields& gp) {
  GpDerivedFields out;
  out.F = flatten(gp.F);
  out.cauchy = flatten(gp.cauchy);
  const Eigen::Index n = Eigen::Index(gp.F.size());
  out.green_lagrange.resize(n, 3);
  out.von_mises_strain.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Matrix2d E = green_lagrange(gp.F[std::size_t(i)]);
    out.green_lagrange.row(i) << E(0, 0), E(1, 1), E(0, 1);
    out.von_mises_strain(i) = von_mises_strain(E);
  }
  return out;
}

}  // namespace csm::output
