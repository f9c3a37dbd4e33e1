#include "micro/VolumeElement.hpp"

#include "micro/PeriodicCell.hpp"
#include "micro/Require.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <limits>
#include <numbers>
#include <string>

namespace csm::micro {

void GrainArrays::resize(std::size_t n) {
  for (auto* column :
       {&radius, &sx, &sy, &vx, &vy, &ax, &ay, &bx, &by, &theta, &omega, &alpha, &beta})
    column->assign(n, 0.0);
}

void GrainArrays::stop() {
  for (auto* column : {&vx, &vy, &ax, &ay, &bx, &by, &omega, &alpha, &beta})
    std::fill(column->begin(), column->end(), 0.0);
}

void ContactArrays::clear() {
  i.clear();
  j.clear();
  bonded.clear();
  ft.clear();
  moment.clear();
}

void ContactArrays::push_back(std::int32_t a, std::int32_t b, bool is_bonded, double f_t,
                              double m) {
  i.push_back(a);
  j.push_back(b);
  bonded.push_back(is_bonded ? 1 : 0);
  ft.push_back(f_t);
  moment.push_back(m);
}

double VolumeElement::mean_radius() const {
  double sum = 0.0;
  for (double r : grains.radius) sum += r;
  return grains.size() ? sum / static_cast<double>(grains.size()) : 0.0;
}

double VolumeElement::mass(std::size_t g) const {
  return density * std::numbers::pi * grains.radius[g] * grains.radius[g];
}

double VolumeElement::min_radius() const {
  const auto& radius = grains.radius;
  return radius.empty() ? std::numeric_limits<double>::infinity()
                        : *std::min_element(radius.begin(), radius.end());
}

double VolumeElement::min_mass() const {
  const double r = min_radius();
  return density * std::numbers::pi * r * r;
}

double VolumeElement::solid_area() const {
  double sum = 0.0;
  for (double r : grains.radius) sum += std::numbers::pi * r * r;
  return sum;
}

double VolumeElement::void_ratio() const {
  const double solid = solid_area();
  return (area() - solid) / solid;
}

double VolumeElement::coordination() const {
  return 2.0 * static_cast<double>(contacts.size()) / static_cast<double>(grain_count());
}

std::int64_t VolumeElement::bonded_count() const {
  return std::count(contacts.bonded.begin(), contacts.bonded.end(), std::uint8_t{1});
}

double VolumeElement::cohesive_coordination() const {
  return 2.0 * static_cast<double>(bonded_count()) / static_cast<double>(grain_count());
}

Eigen::Vector2d VolumeElement::branch(std::size_t i, std::size_t j) const {
  double dsx = grains.sx[j] - grains.sx[i], dsy = grains.sy[j] - grains.sy[i];
  nearest_image(dsx, dsy);
  return cell * Eigen::Vector2d(dsx, dsy);
}

Eigen::Matrix2d VolumeElement::deformation_gradient() const {
  return cell * reference_cell.inverse();
}

void VolumeElement::check_consistency() const {
  const std::size_t n = grains.size();
  for (const auto* column :
       {&grains.sx, &grains.sy, &grains.vx, &grains.vy, &grains.ax, &grains.ay, &grains.bx,
        &grains.by, &grains.theta, &grains.omega, &grains.alpha, &grains.beta})
    require(column->size() == n, "VolumeElement: grain columns differ in length");
  const std::size_t m = contacts.size();
  require(contacts.j.size() == m && contacts.bonded.size() == m && contacts.ft.size() == m &&
              contacts.moment.size() == m,
          "VolumeElement: contact columns differ in length");
  for (std::size_t c = 0; c < m; ++c) {
    const auto a = contacts.i[c], b = contacts.j[c];
    require(a >= 0 && a < b && static_cast<std::size_t>(b) < n,
            "VolumeElement: contact " + std::to_string(c) + " joins grains " + std::to_string(a) +
                " and " + std::to_string(b) + " (need 0 <= i < j < " + std::to_string(n) + ")");
    require(c == 0 || std::pair(contacts.i[c - 1], contacts.j[c - 1]) < std::pair(a, b),
            "VolumeElement: contacts are not sorted by (i, j) at contact " + std::to_string(c));
    require(contacts.bonded[c] <= 1, "VolumeElement: contact bond flag must be 0 or 1");
  }
  require(std::isfinite(cell.determinant()) && cell.determinant() > 0.0,
          "VolumeElement: the cell matrix must have a positive determinant");
  require(reference_cell.determinant() > 0.0,
          "VolumeElement: the reference cell must have a positive determinant");
}

}  // namespace csm::micro
