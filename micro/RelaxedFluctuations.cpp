#include "micro/RelaxedFluctuations.hpp"

#include <Eigen/LU>

namespace csm::micro {
namespace {

/// Solutions whose residual ‖K·X + K_F‖ exceeds this fraction of ‖K_F‖ come from a K that is
/// singular to working precision, although its LU found no zero pivot.
constexpr double kSolveTolerance = 1.0e-8;

}  // namespace

std::optional<RelaxedFluctuations> relaxed_fluctuations(const VolumeElement& ve,
                                                        const ContactParameters& contact,
                                                        GrainLu* factors) {
  std::vector<LinearisedContact> contacts = linearise_contacts(ve, contact);
  exclude_rattlers(contacts, ve.grain_count());
  exclude_floating_clusters(contacts, ve.grain_count());
  GrainStiffness K(ve, contacts);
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
  return RelaxedFluctuations{std::move(contacts), std::move(K), std::move(X)};
}

std::optional<Eigen::MatrixXd> grain_fluctuation_rates(const VolumeElement& ve,
                                                       const ContactParameters& contact) {
  const std::optional<RelaxedFluctuations> f = relaxed_fluctuations(ve, contact);
  if (!f) return std::nullopt;
  const auto n = static_cast<Eigen::Index>(ve.grain_count());
  const Eigen::Matrix2d H_inverse = ve.cell.inverse();
  Eigen::MatrixXd rates = Eigen::MatrixXd::Zero(3 * n, 4);
  for (Eigen::Index g = 0; g < n; ++g) {
    const auto unknown = [&](int component) {
      const int u = f->stiffness.free_index(static_cast<std::size_t>(g), component);
      return u >= 0 ? Eigen::Matrix<double, 1, 4>(f->X.row(u))
                    : Eigen::Matrix<double, 1, 4>::Zero();
    };
    Eigen::Matrix<double, 2, 4> w;
    w << unknown(0), unknown(1);
    rates.middleRows<2>(3 * g) = H_inverse * w;
    rates.row(3 * g + 2) = unknown(2) / f->stiffness.rotation_scale();
  }
  return rates;
}

}  // namespace csm::micro
