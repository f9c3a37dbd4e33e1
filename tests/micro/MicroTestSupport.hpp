#pragma once
/// Small hand-built VEs and parameter sets shared by the micro tests.
#include "micro/ContactForces.hpp"
#include "micro/ContactParameters.hpp"
#include "micro/Preparation.hpp"
#include "micro/Settings.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace csm::micro::testing {

/// The message of the std::invalid_argument that `call` throws, or "" when it returns.
template <class Call>
std::string invalid_argument_message(Call&& call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

constexpr double kRadius = 1.0e-4;   // m
constexpr double kDensity = 2650.0;  // kg/m³
constexpr double kSigma0 = 7.0e6;    // Pa

/// The DESIGN.md Table 1 reading at σ0 = 7 MPa, ⟨a⟩ = kRadius.
inline ContactParameters table1(double nf = 2.0) {
  return ContactParameters::from_dimensionless(750.0, 1.0, 0.5, 6.0, 6.0, 0.1, nf, kSigma0,
                                               kRadius);
}

/// F of an axial shortening by `strain` (F22 = 1 − strain), the rest the identity.
inline Eigen::Matrix2d axial(double strain) {
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  F(1, 1) -= strain;
  return F;
}

/// A VE of disks at real positions (x, y) with radius r in the cell H, no contacts yet.
inline VolumeElement disks(const Eigen::Matrix2d& H, const std::vector<Eigen::Vector3d>& xyr) {
  VolumeElement ve;
  ve.cell = H;
  ve.reference_cell = H;
  ve.density = kDensity;
  ve.grains.resize(xyr.size());
  const Eigen::Matrix2d Hinv = H.inverse();
  for (std::size_t g = 0; g < xyr.size(); ++g) {
    const Eigen::Vector2d s = Hinv * xyr[g].head<2>();
    ve.grains.sx[g] = s.x();
    ve.grains.sy[g] = s.y();
    ve.grains.radius[g] = xyr[g].z();
  }
  return ve;
}

/// Two equal disks on the x axis at centre distance d, in a large square cell.
inline VolumeElement two_disks(double d) {
  const Eigen::Matrix2d H = 40.0 * kRadius * Eigen::Matrix2d::Identity();
  return disks(H,
               {{10 * kRadius, 10 * kRadius, kRadius}, {10 * kRadius + d, 10 * kRadius, kRadius}});
}

/// A regular hexagonal lattice of touching equal disks, nx columns × 2·ny rows, periodic.
inline VolumeElement hexagonal_lattice(int nx, int ny) {
  const double d = 2.0 * kRadius, h = std::sqrt(3.0) * kRadius;
  Eigen::Matrix2d H;
  H << nx * d, 0.0, 0.0, 2 * ny * h;
  std::vector<Eigen::Vector3d> xyr;
  for (int row = 0; row < 2 * ny; ++row)
    for (int col = 0; col < nx; ++col)
      xyr.emplace_back((col + 0.5 * (row % 2) + 0.25) * d, (row + 0.5) * h, kRadius);
  return disks(H, xyr);
}

/// Bonds every touching pair of `ve` (gap below 1e-6 r) and stores the contacts.
inline void bond_touching(VolumeElement& ve, const ContactParameters& p) {
  ContactForces forces(ve, p, 0.0);
  forces.bond_touching(1.0e-6 * kRadius);
  forces.compute(Eigen::Matrix2d::Zero(), 0.0);
  forces.store_contacts();
}

/// Quiet quasi-static dynamics for small test VEs.
inline DynamicsSettings quasi_static() {
  DynamicsSettings s;
  s.time_step_factor = 0.1;
  s.local_damping = 0.7;
  s.inertial_number = 1.0e-3;
  s.max_steps = 200000;
  s.stress_tolerance = 1.0e-6;
  s.force_tolerance = 1.0e-6;
  return s;
}

/// A prepared, bonded 100-grain VE at σ0 (Z target 3.3), built once per test process.
inline const VolumeElement& prepared_ve() {
  static const VolumeElement ve = [] {
    PackingSettings packing;
    packing.count = 100;
    packing.mean_radius = kRadius;
    packing.seed = 7;
    PreparationSettings prep;
    prep.pressure = kSigma0;
    prep.target_coordination = 3.3;
    return prepare_volume_element(packing, prep, table1(), DynamicsSettings{});
  }();
  return ve;
}

}  // namespace csm::micro::testing
