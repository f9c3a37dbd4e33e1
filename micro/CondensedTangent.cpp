#include "micro/CondensedTangent.hpp"

#include "micro/ContactLinearisation.hpp"
#include "micro/GrainStiffness.hpp"

#include <Eigen/LU>

namespace csm::micro {
namespace {

/// Solutions whose residual ‖K·X + K_F‖ exceeds this fraction of ‖K_F‖ come from a K that is
/// singular to working precision, although its LU found no zero pivot.
constexpr double kSolveTolerance = 1.0e-8;

/// The fluctuations of the two grains of c per unit dF (rows as ContactKinematics' columns).
Eigen::Matrix<double, 6, 4> grain_fluctuations(const GrainStiffness& K, const Eigen::MatrixXd& X,
                                               const LinearisedContact& c) {
  Eigen::Matrix<double, 6, 4> local = Eigen::Matrix<double, 6, 4>::Zero();
  for (int m = 0; m < 6; ++m) {
    const int u = K.free_index(static_cast<std::size_t>(m < 3 ? c.i : c.j), m % 3);
    if (u >= 0) local.row(m) = X.row(u);
  }
  return local;
}

}  // namespace

std::optional<Eigen::Matrix4d> condensed_tangent(const VolumeElement& ve,
                                                 const ContactParameters& contact,
                                                 GrainLu* factors) {
  std::vector<LinearisedContact> contacts = linearise_contacts(ve, contact);
  exclude_rattlers(contacts, ve.grain_count());
  exclude_floating_clusters(contacts, ve.grain_count());
  const GrainStiffness K(ve, contacts);
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(K.free_count(), 4);
  if (K.free_count() > 0) {
    GrainLu own;
    GrainLu& lu = factors != nullptr ? *factors : own;
    const auto solved = [&] {
      X = lu.solve(-K.coupling());
      const double misfit = (K.matrix() * X + K.coupling()).norm();
      return X.allFinite() && misfit <= kSolveTolerance * K.coupling().norm();
    };
    // Kept pivots that no longer suit the matrix show as a misfit: factorise afresh then.
    const bool ok = lu.factorise(K.matrix(), true) &&
                    (solved() || (lu.reused() && lu.factorise(K.matrix(), false) && solved()));
    if (!ok) return std::nullopt;
  }
  const Eigen::Matrix2d F_inverse = ve.deformation_gradient().inverse();
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  for (const LinearisedContact& c : contacts) {
    if (c.status == ContactStatus::open) continue;
    const Eigen::Matrix4d fluctuation = K.kinematics() * grain_fluctuations(K, X, c);
    const Eigen::Matrix4d response = c.response * (K.cell_kinematics(c) + fluctuation);
    const Eigen::Matrix<double, 2, 4> dL = F_inverse * fluctuation.topRows<2>();
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        A.row(2 * a + b) += response.row(a) * c.reference_branch(b) + c.force(a) * dL.row(b);
  }
  return A * (-1.0 / ve.reference_cell.determinant());
}

}  // namespace csm::micro
