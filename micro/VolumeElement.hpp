#pragma once
/// The complete state of one DEM volume element: periodic cell, grains, contacts (owned by value).
///
/// Grains are stored as structure-of-arrays in reduced coordinates s ∈ ℝ² of the cell H
/// (x = H·s; s is not wrapped into [0,1): periodic images are resolved when needed). The Gear
/// derivatives are kept unscaled: reduced velocity, acceleration and jerk, and the same for the
/// rotation θ (the grain's spin relative to the cell's affine spin). Contacts are kept sorted by
/// (i, j) with i < j, each with its tangential spring force (a scalar in the contact's local
/// frame n, t) and rolling moment, so the state is objective and a copy continues bit-for-bit.
#include "micro/FlatState.hpp"

#include <Eigen/Core>
#include <Eigen/LU>
#include <boost/serialization/vector.hpp>

#include <cstdint>
#include <vector>

namespace csm::micro {

/// Grain arrays, one entry per grain (SoA).
struct GrainArrays {
  std::vector<double> radius;
  std::vector<double> sx, sy;  ///< reduced position
  std::vector<double> vx, vy;  ///< reduced velocity ds/dt (fluctuation only: s is affine-invariant)
  std::vector<double> ax, ay;  ///< reduced acceleration
  std::vector<double> bx, by;  ///< reduced jerk (third Gear value)
  std::vector<double> theta, omega, alpha, beta;  ///< rotation and its derivatives, fluctuation

  [[nodiscard]] std::size_t size() const { return radius.size(); }
  void resize(std::size_t n);
  /// Brings every grain to rest: velocities and the higher Gear derivatives to zero, positions
  /// and rotations kept.
  void stop();

  template <class Archive>
  void serialize(Archive& ar, unsigned /*version*/) {
    ar& radius& sx& sy& vx& vy& ax& ay& bx& by& theta& omega& alpha& beta;
  }
};

/// Persistent contacts, one entry per touching (or bonded) pair, sorted by (i, j), i < j.
struct ContactArrays {
  std::vector<std::int32_t> i, j;
  std::vector<std::uint8_t> bonded;  ///< 1 while the cement bond is intact; never set back once 0
  std::vector<double> ft;            ///< tangential spring force on j along t = ẑ × n (N/m)
  std::vector<double> moment;        ///< rolling moment on j (N), −moment on i

  [[nodiscard]] std::size_t size() const { return i.size(); }
  void clear();
  void push_back(std::int32_t a, std::int32_t b, bool is_bonded, double f_t, double m);

  template <class Archive>
  void serialize(Archive& ar, unsigned /*version*/) {
    ar& i& j& bonded& ft& moment;
  }
};

/// One VE: cell H (columns are the cell vectors), reference cell H0, grains and contacts.
class VolumeElement {
 public:
  Eigen::Matrix2d cell = Eigen::Matrix2d::Identity();            ///< H, m
  Eigen::Matrix2d reference_cell = Eigen::Matrix2d::Identity();  ///< H0: F = H·H0⁻¹
  double density = 0.0;                                          ///< ρ, kg/m³
  double time = 0.0;              ///< simulated time since creation, s
  std::int64_t steps = 0;         ///< DEM steps since creation
  std::int64_t broken_bonds = 0;  ///< bonds broken since bonding
  GrainArrays grains;
  ContactArrays contacts;

  [[nodiscard]] std::size_t grain_count() const { return grains.size(); }
  [[nodiscard]] double area() const { return cell.determinant(); }
  [[nodiscard]] double mean_radius() const;
  /// The smallest grain's radius (+∞ without grains).
  [[nodiscard]] double min_radius() const;
  [[nodiscard]] double min_mass() const;
  [[nodiscard]] double mass(std::size_t g) const;
  [[nodiscard]] double solid_area() const;
  /// e = (A − Σπr²)/Σπr².
  [[nodiscard]] double void_ratio() const;
  /// Z = 2·contacts/N over all grains (rattlers included); a contact is any stored pair.
  [[nodiscard]] double coordination() const;
  /// Zc = 2·bonded contacts/N.
  [[nodiscard]] double cohesive_coordination() const;
  [[nodiscard]] std::int64_t bonded_count() const;
  /// The branch vector from grain i to grain j's nearest periodic image (m).
  [[nodiscard]] Eigen::Vector2d branch(std::size_t i, std::size_t j) const;
  /// Deformation gradient of the cell relative to the reference cell, F = H·H0⁻¹.
  [[nodiscard]] Eigen::Matrix2d deformation_gradient() const;
  /// Adopts the current cell as the reference cell (F = I from now on).
  void set_reference_to_current() { reference_cell = cell; }

  /// The state as typed columns (bit-exact round trip with unflatten).
  [[nodiscard]] FlatState flatten() const;
  /// Rebuilds a VE from flatten()'s columns; throws std::invalid_argument on a missing column,
  /// a wrong length or an inconsistent contact (bad grain index, unsorted pairs).
  static VolumeElement unflatten(const FlatState& flat);

  /// Throws std::invalid_argument when arrays disagree in length or contacts are not sorted.
  void check_consistency() const;

  template <class Archive>
  void serialize(Archive& ar, unsigned /*version*/) {
    ar& cell(0, 0) & cell(0, 1) & cell(1, 0) & cell(1, 1);
    ar& reference_cell(0, 0) & reference_cell(0, 1) & reference_cell(1, 0) & reference_cell(1, 1);
    ar& density& time& steps& broken_bonds& grains& contacts;
  }
};

}  // namespace csm::micro
