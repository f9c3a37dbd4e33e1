#include "LammpsDataFile.hpp"

#include <Eigen/LU>

#include <cmath>
#include <iomanip>

namespace csm::bench {
namespace {

/// The rotation R that puts H's first column on x, and LAMMPS's box B: R·H with its second
/// column reduced to |xy| ≤ lx/2.
struct LammpsFrame {
  explicit LammpsFrame(const Eigen::Matrix2d& H) {
    const double angle = std::atan2(H(1, 0), H(0, 0));
    R << std::cos(angle), std::sin(angle), -std::sin(angle), std::cos(angle);
    B = R * H;
    B(1, 0) = 0.0;  // zero up to rounding by construction
    B(0, 1) -= std::round(B(0, 1) / B(0, 0)) * B(0, 0);
  }
  Eigen::Matrix2d R, B;
};

}  // namespace

void write_lammps_data(const micro::VolumeElement& ve, std::ostream& out) {
  const LammpsFrame frame(ve.cell);
  const Eigen::Matrix2d& B = frame.B;
  // csm's reduced coordinates → real space, rotated → reduced coordinates of LAMMPS's box.
  const Eigen::Matrix2d to_box = B.inverse() * frame.R * ve.cell;
  const auto& g = ve.grains;
  out << std::setprecision(17);
  out << "LAMMPS data file: csm VE, " << g.size() << " disks, periodic cell, 1 m thick\n\n";
  out << g.size() << " atoms\n1 atom types\n\n";
  out << 0.0 << ' ' << B(0, 0) << " xlo xhi\n";
  out << 0.0 << ' ' << B(1, 1) << " ylo yhi\n";
  out << -0.5 << ' ' << 0.5 << " zlo zhi\n";
  if (B(0, 1) != 0.0) out << B(0, 1) << " 0 0 xy xz yz\n";
  out << "\nAtoms # sphere\n\n";
  for (std::size_t k = 0; k < g.size(); ++k) {
    Eigen::Vector2d s = to_box * Eigen::Vector2d(g.sx[k], g.sy[k]);
    s = s.array() - s.array().floor();
    const Eigen::Vector2d x = B * s;
    out << k + 1 << " 1 " << 2.0 * g.radius[k] << ' ' << ve.density << ' ' << x.x() << ' ' << x.y()
        << " 0\n";
  }
}

}  // namespace csm::bench
