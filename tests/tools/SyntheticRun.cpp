#include "tests/tools/SyntheticRun.hpp"

#include <cmath>
#include <numbers>

namespace csm::test {
namespace {

/// Node ids of the structured Q8 mesh: even node rows hold 2nx+1 nodes, odd rows nx+1.
struct NodeNumbering {
  int nx;
  [[nodiscard]] std::int64_t row_start(int row) const {
    return std::int64_t(row / 2) * (3 * nx + 2) + (row % 2) * (2 * nx + 1);
  }
  /// Node at half-element position (i, row): i in 0..2nx on even rows, even i on odd rows.
  [[nodiscard]] std::int64_t id(int i, int row) const {
    return row_start(row) + (row % 2 == 0 ? i : i / 2);
  }
};

struct BandFrame {
  Eigen::Vector2d centre, t, n;
};

BandFrame band_frame(const SyntheticBand& band) {
  const double a = band.angle_deg * std::numbers::pi / 180.0;
  return {Eigen::Vector2d(0.5 * band.width, 0.5 * band.height),
          Eigen::Vector2d(std::cos(a), std::sin(a)), Eigen::Vector2d(-std::sin(a), std::cos(a))};
}

/// h'(s)/h'(0) for h = tanh(s/w)/2: the band profile, 1 on the axis.
double band_profile(double s, double w) {
  const double c = std::cosh(s / w);
  return 1.0 / (c * c);
}

Eigen::Vector2d displacement(const SyntheticBand& band, const BandFrame& f,
                             const Eigen::Vector2d& X, double compression, double slip) {
  const double s = (X - f.centre).dot(f.n);
  return Eigen::Vector2d(0.0, -compression * X.y()) +
         slip * 0.5 * std::tanh(s / band.half_width) * f.t;
}

}  // namespace

output::MeshView structured_q8_mesh(const SyntheticBand& band) {
  output::MeshView mesh;
  mesh.nx = band.nx;
  mesh.ny = band.ny;
  const NodeNumbering number{band.nx};
  const double hx = band.width / (2.0 * band.nx), hy = band.height / (2.0 * band.ny);
  mesh.nodes.resize(number.row_start(2 * band.ny + 1), 2);
  for (int row = 0; row <= 2 * band.ny; ++row)
    for (int i = 0; i <= 2 * band.nx; i += (row % 2 == 0 ? 1 : 2))
      mesh.nodes.row(number.id(i, row)) << i * hx, row * hy;
  mesh.elements.resize(band.nx * band.ny, 8);
  mesh.gauss_points.resize(4 * band.nx * band.ny, 2);
  const double g = 1.0 / std::sqrt(3.0);
  const double xi[4][2] = {{-g, -g}, {g, -g}, {g, g}, {-g, g}};
  for (int iy = 0; iy < band.ny; ++iy)
    for (int ix = 0; ix < band.nx; ++ix) {
      const int e = iy * band.nx + ix, i = 2 * ix, r = 2 * iy;
      mesh.elements.row(e) << number.id(i, r), number.id(i + 2, r), number.id(i + 2, r + 2),
          number.id(i, r + 2), number.id(i + 1, r), number.id(i + 2, r + 1),
          number.id(i + 1, r + 2), number.id(i, r + 1);
      for (int k = 0; k < 4; ++k)
        mesh.gauss_points.row(4 * e + k) << (i + 1 + xi[k][0]) * hx, (r + 1 + xi[k][1]) * hy;
    }
  return mesh;
}

output::FieldSnapshot synthetic_snapshot(const SyntheticBand& band, const output::MeshView& mesh,
                                         std::int64_t step, double compression, double slip) {
  const BandFrame f = band_frame(band);
  output::FieldSnapshot s;
  s.step = step;
  s.axial_strain = compression;
  s.q = 1e7 * step;
  s.p = 7e6 + s.q / 2.0;
  s.displacement.resize(mesh.node_count(), 2);
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i)
    s.displacement.row(i) = displacement(band, f, mesh.nodes.row(i).transpose(), compression, slip);
  const Eigen::Index n = mesh.gp_count();
  auto& gp = s.gp;
  gp.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2d X = mesh.gauss_points.row(i).transpose();
    const double s_band = (X - f.centre).dot(f.n);
    const double profile = band_profile(s_band, band.half_width);
    gp.current.row(i) = X + displacement(band, f, X, compression, slip);
    Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
    F(1, 1) -= compression;
    F += slip / (2.0 * band.half_width) * profile * f.t * f.n.transpose();
    gp.F.push_back(F);
    gp.cauchy.push_back(
        (Eigen::Matrix2d() << -7e6, 1e6 * profile, 1e6 * profile, -7e6 - s.q).finished());
    const double damage = slip > 0.0 ? profile : 0.0;
    gp.void_ratio(i) = 0.24 + 0.06 * damage;
    gp.coordination(i) = 3.05 - 0.5 * damage;
    gp.cohesive_coordination(i) = 3.0 - 2.0 * damage;
    gp.broken_bonds(i) = std::int64_t(std::lround(400.0 * damage));
    gp.cost_s(i) = 1.0 + damage;
  }
  return s;
}

}  // namespace csm::test
