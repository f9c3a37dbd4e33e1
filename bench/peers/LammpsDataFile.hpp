#pragma once
/// A csm VE written as a LAMMPS data file (atom_style sphere, 2D, periodic), so that LAMMPS
/// runs the very same disks in the very same cell.
///
/// LAMMPS wants the cell's first vector along x and a tilt |xy| ≤ lx/2: the cell is rotated
/// rigidly to put H's first column on x, the second column is reduced by whole multiples of the
/// first (the same lattice), and every grain is wrapped into that cell. An orthogonal cell
/// (the prepared VE's) comes out unchanged, without a tilt line. The box is 1 m thick in z, so
/// LAMMPS's pressures read per unit thickness, as csm's stresses do. The density column holds
/// ρ; read_data turns it into a sphere's mass, so the input must reset the masses to disks'
/// ρπr² with `set ... density/disc` (gran2d-ve400.in does).
#include "micro/VolumeElement.hpp"

#include <ostream>

namespace csm::bench {

/// Writes the grains of `ve` (diameter, density, position; at rest) to `out`.
void write_lammps_data(const micro::VolumeElement& ve, std::ostream& out);

}  // namespace csm::bench
