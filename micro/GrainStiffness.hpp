#pragma once
/// The stiffness of a VE's grains against their fluctuations, and its coupling to the cell's
/// deformation, at the contacts' current status (owns K and K_F; GrainLu factorises K).
///
/// Unknowns per grain: the fluctuation displacement w = H·ds (m) and the fluctuation rotation
/// scaled by the mean radius, ⟨a⟩·dφ (m), so that every column has the units of a force per
/// length and the LU pivots are comparable. With q the free unknowns and dF the change of the
/// cell's deformation gradient (components 2k+l of ∂/∂F_kl), the linearised balance of the
/// grains' forces and torques is K·q + K_F·dF = 0, with
///   K = −Σ_c B_cᵀ C_c B_c,   K_F = −Σ_c B_cᵀ C_c B_F,c
/// (C_c from ContactLinearisation.hpp, B_c the contact's kinematics in q, B_F,c in dF: the affine
/// branch change dF·L and the affine spin ½(G₂₁ − G₁₂), G = dF·F⁻¹).
///
/// Zero-stiffness modes are taken out before the factorisation: the two rigid translations of
/// the periodic cell by fixing the translation of one load-carrying grain (the one with the most
/// contacts, the first on a tie), rattlers and floating clusters (their contacts are given the
/// open status by exclude_rattlers and exclude_floating_clusters) and any unknown whose diagonal
/// vanishes (a grain's rotation when all its contacts slide on both caps). Fixed unknowns stay
/// zero.
#include "micro/ContactLinearisation.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace csm::micro {

/// Marks as open every contact of a rattler, a grain with no bond and fewer than two touching
/// contacts, repeatedly (removing one can make another a rattler). Returns the rattler count.
int exclude_rattlers(std::vector<LinearisedContact>& contacts, std::size_t grain_count);

/// Marks as open every contact outside the largest cluster of grains joined by touching
/// contacts (the first on a tie, by lowest grain): the other clusters, bonded dimers and chains
/// cut off by ruptures, float in the cell's pores, carry no load in equilibrium and would give
/// K their rigid-body modes. Returns the number of grains so cut off.
int exclude_floating_clusters(std::vector<LinearisedContact>& contacts, std::size_t grain_count);

/// The kinematics of contact c in the grains' unknowns: rows (dl_x, dl_y, dθ_i, dθ_j), columns
/// (w_i, ⟨a⟩φ_i, w_j, ⟨a⟩φ_j) of the two grains.
using ContactKinematics = Eigen::Matrix<double, 4, 6>;

class GrainStiffness {
 public:
  /// Assembles K and K_F of `ve` from its linearised contacts (open ones are left out).
  GrainStiffness(const VolumeElement& ve, const std::vector<LinearisedContact>& contacts);

  /// Index of unknown `component` (0, 1: w; 2: ⟨a⟩φ) of grain g among the free ones, or −1.
  [[nodiscard]] int free_index(std::size_t g, int component) const {
    return free_index_[3 * g + static_cast<std::size_t>(component)];
  }
  [[nodiscard]] int free_count() const { return free_count_; }
  [[nodiscard]] const Eigen::SparseMatrix<double>& matrix() const { return K_; }
  [[nodiscard]] const Eigen::MatrixXd& coupling() const { return K_F_; }
  [[nodiscard]] double rotation_scale() const { return rotation_scale_; }
  [[nodiscard]] const ContactKinematics& kinematics() const { return B_; }
  /// B_F of contact c: rows as ContactKinematics, columns dF_kl at 2k+l.
  [[nodiscard]] Eigen::Matrix4d cell_kinematics(const LinearisedContact& c) const;

 private:
  /// Fixes the pinned grain's translation and the unknowns without stiffness; `count` holds
  /// each grain's touching contacts.
  void choose_free_unknowns(const std::vector<int>& count, const Eigen::VectorXd& diagonal);
  /// −B_cᵀ C_c B_c: contact c's block of K over the unknowns of its two grains.
  [[nodiscard]] Eigen::Matrix<double, 6, 6> grain_block(const LinearisedContact& c) const;

  std::size_t grains_ = 0;
  double rotation_scale_ = 1.0;  ///< ⟨a⟩
  Eigen::Matrix2d F_inverse_ = Eigen::Matrix2d::Identity();
  ContactKinematics B_ = ContactKinematics::Zero();
  std::vector<int> free_index_;
  int free_count_ = 0;
  Eigen::SparseMatrix<double> K_;
  Eigen::MatrixXd K_F_;
};

}  // namespace csm::micro
