#include "micro/GrainStiffness.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace csm::micro {
namespace {

/// Unknowns whose diagonal is below this fraction of the largest one have no stiffness: the
/// entries of a stiff unknown are of order kn, those of a free one exactly zero.
constexpr double kZeroDiagonal = 1.0e-12;

/// The global unknown of local column m (0–2: grain i, 3–5: grain j) of a contact.
std::size_t unknown_of(const LinearisedContact& c, int m) {
  const auto grain = static_cast<std::size_t>(m < 3 ? c.i : c.j);
  return 3 * grain + static_cast<std::size_t>(m % 3);
}

/// Touching (not open) contacts per grain.
std::vector<int> contact_counts(const std::vector<LinearisedContact>& contacts,
                                std::size_t grain_count) {
  std::vector<int> count(grain_count, 0);
  for (const LinearisedContact& c : contacts) {
    if (c.status == ContactStatus::open) continue;
    ++count[static_cast<std::size_t>(c.i)];
    ++count[static_cast<std::size_t>(c.j)];
  }
  return count;
}

}  // namespace

int exclude_rattlers(std::vector<LinearisedContact>& contacts, std::size_t grain_count) {
  std::vector<bool> rattler(grain_count, false);
  int rattlers = 0;
  for (bool changed = true; changed;) {
    changed = false;
    const std::vector<int> count = contact_counts(contacts, grain_count);
    std::vector<bool> bonded(grain_count, false);
    for (const LinearisedContact& c : contacts) {
      if (c.status != ContactStatus::bonded) continue;
      bonded[static_cast<std::size_t>(c.i)] = bonded[static_cast<std::size_t>(c.j)] = true;
    }
    for (std::size_t g = 0; g < grain_count; ++g) {
      if (rattler[g] || bonded[g] || count[g] >= 2 || count[g] == 0) continue;
      rattler[g] = true;
      ++rattlers;
      changed = true;
    }
    for (LinearisedContact& c : contacts)
      if (rattler[static_cast<std::size_t>(c.i)] || rattler[static_cast<std::size_t>(c.j)])
        c.status = ContactStatus::open;
  }
  return rattlers;
}

int exclude_floating_clusters(std::vector<LinearisedContact>& contacts, std::size_t grain_count) {
  // Union–find of the grains over the touching contacts, roots the lowest grain of a cluster.
  std::vector<std::size_t> root(grain_count);
  for (std::size_t g = 0; g < grain_count; ++g) root[g] = g;
  const auto find = [&root](std::size_t g) {
    while (root[g] != g) g = root[g] = root[root[g]];
    return g;
  };
  for (const LinearisedContact& c : contacts) {
    if (c.status == ContactStatus::open) continue;
    const std::size_t a = find(static_cast<std::size_t>(c.i));
    const std::size_t b = find(static_cast<std::size_t>(c.j));
    root[std::max(a, b)] = std::min(a, b);
  }
  std::vector<int> size(grain_count, 0);
  for (std::size_t g = 0; g < grain_count; ++g) ++size[find(g)];
  const auto largest =
      static_cast<std::size_t>(std::max_element(size.begin(), size.end()) - size.begin());
  for (LinearisedContact& c : contacts)
    if (find(static_cast<std::size_t>(c.i)) != largest) c.status = ContactStatus::open;
  int floating = 0;
  for (std::size_t g = 0; g < grain_count; ++g)
    floating += find(g) != largest && size[find(g)] > 1 ? 1 : 0;
  return floating;
}

GrainStiffness::GrainStiffness(const VolumeElement& ve,
                               const std::vector<LinearisedContact>& contacts)
    : grains_(ve.grain_count()),
      rotation_scale_(ve.mean_radius()),
      F_inverse_(ve.deformation_gradient().inverse()) {
  B_.setZero();
  B_(0, 0) = B_(1, 1) = -1.0;
  B_(0, 3) = B_(1, 4) = 1.0;
  B_(2, 2) = B_(3, 5) = 1.0 / rotation_scale_;
  // Two passes over the contacts, the first for the diagonal (which says which unknowns are
  // free), the second inserting into columns reserved from the contact graph: no triplet list,
  // whose fresh megabyte of pages cost more than the assembly on this VM (measured).
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(3 * grains_));
  for (const LinearisedContact& c : contacts) {
    if (c.status == ContactStatus::open) continue;
    const Eigen::Matrix<double, 6, 6> local = grain_block(c);
    for (int a = 0; a < 6; ++a)
      diagonal(static_cast<Eigen::Index>(unknown_of(c, a))) += local(a, a);
  }
  const std::vector<int> count = contact_counts(contacts, grains_);
  choose_free_unknowns(count, diagonal);
  Eigen::VectorXi column_sizes(free_count_);
  for (std::size_t u = 0; u < 3 * grains_; ++u)
    if (free_index_[u] >= 0) column_sizes(free_index_[u]) = 3 * (1 + count[u / 3]);
  K_.resize(free_count_, free_count_);
  K_.reserve(column_sizes);
  K_F_ = Eigen::MatrixXd::Zero(free_count_, 4);
  for (const LinearisedContact& c : contacts) {
    if (c.status == ContactStatus::open) continue;
    const Eigen::Matrix<double, 6, 6> local = grain_block(c);
    const Eigen::Matrix<double, 6, 4> local_coupling =
        -(B_.transpose() * c.response) * cell_kinematics(c);
    for (int a = 0; a < 6; ++a) {
      const int row = free_index_[unknown_of(c, a)];
      if (row < 0) continue;
      K_F_.row(row) += local_coupling.row(a);
      for (int b = 0; b < 6; ++b) {
        const int col = free_index_[unknown_of(c, b)];
        if (col >= 0) K_.coeffRef(row, col) += local(a, b);
      }
    }
  }
  K_.makeCompressed();
}

Eigen::Matrix<double, 6, 6> GrainStiffness::grain_block(const LinearisedContact& c) const {
  return -(B_.transpose() * c.response) * B_;
}

void GrainStiffness::choose_free_unknowns(const std::vector<int>& count,
                                          const Eigen::VectorXd& diagonal) {
  const auto pinned =
      static_cast<std::size_t>(std::max_element(count.begin(), count.end()) - count.begin());
  const double floor = kZeroDiagonal * (diagonal.size() ? diagonal.cwiseAbs().maxCoeff() : 0.0);
  free_index_.assign(3 * grains_, -1);
  free_count_ = 0;
  for (std::size_t u = 0; u < 3 * grains_; ++u) {
    const bool pinned_translation = u / 3 == pinned && u % 3 < 2;
    if (pinned_translation || !(std::fabs(diagonal(static_cast<Eigen::Index>(u))) > floor))
      continue;
    free_index_[u] = free_count_++;
  }
}

Eigen::Matrix4d GrainStiffness::cell_kinematics(const LinearisedContact& c) const {
  Eigen::Matrix4d B_F = Eigen::Matrix4d::Zero();
  for (int a = 0; a < 2; ++a)
    for (int s = 0; s < 2; ++s) B_F(a, 2 * a + s) = c.reference_branch(s);
  // ∂Ω/∂F_rs with Ω = ½(G₂₁ − G₁₂), G = dF·F⁻¹: ½(δ_r1 F⁻¹_s0 − δ_r0 F⁻¹_s1).
  for (int s = 0; s < 2; ++s) {
    B_F(2, 2 + s) = 0.5 * F_inverse_(s, 0);
    B_F(2, s) = -0.5 * F_inverse_(s, 1);
  }
  B_F.row(3) = B_F.row(2);
  return B_F;
}

}  // namespace csm::micro
