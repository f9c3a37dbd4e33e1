#include "micro/ContactLinearisation.hpp"

#include <Eigen/LU>

#include <cmath>

namespace csm::micro {
namespace {

double sign_of(double x) { return x < 0.0 ? -1.0 : 1.0; }

ContactStatus status_of(bool bonded, double fn, double ft, const ContactParameters& p) {
  if (bonded) return ContactStatus::bonded;
  if (fn <= 0.0) return ContactStatus::open;
  return std::fabs(ft) >= (1.0 - kCapMargin) * p.mu * fn ? ContactStatus::sliding
                                                         : ContactStatus::sticking;
}

/// C of one contact from its frame, radii, forces and status (the header's formulas). Rows and
/// columns are (x, y, i, j): force components on j, then torques; branch components, then
/// rotations.
Eigen::Matrix4d response_matrix(const LinearisedContact& c, double d, double ri, double rj,
                                double fn, double ft, double M, const ContactParameters& p) {
  const Eigen::Vector2d n = c.branch / d, t(-n.y(), n.x());
  using Row = Eigen::RowVector4d;
  const Row along_n(n.x(), n.y(), 0.0, 0.0), along_t(t.x(), t.y(), 0.0, 0.0);
  const Row dfn = -p.kn * along_n;
  const double rho = ri + rj;
  const Row slip = Row(rho / d * t.x(), rho / d * t.y(), -ri, -rj);
  const Row dft =
      c.status == ContactStatus::sliding ? Row(p.mu * sign_of(ft) * dfn) : Row(-p.kt * slip);
  const Row dM = c.rolling_capped ? Row(p.lr * sign_of(M) * dfn) : Row(0.0, 0.0, p.kr, -p.kr);
  const Row normal_part = dfn - ft / d * along_t, tangential_part = dft + fn / d * along_t;
  Eigen::Matrix4d C;
  C.row(0) = normal_part * n.x() + tangential_part * t.x();
  C.row(1) = normal_part * n.y() + tangential_part * t.y();
  C.row(2) = -(ri * dft + dM);
  C.row(3) = dM - rj * dft;
  return C;
}

}  // namespace

std::vector<LinearisedContact> linearise_contacts(const VolumeElement& ve,
                                                  const ContactParameters& contact,
                                                  const std::vector<CapStatus>* caps) {
  const Eigen::Matrix2d F_inverse = ve.deformation_gradient().inverse();
  const auto& g = ve.grains;
  const auto& stored = ve.contacts;
  std::vector<LinearisedContact> out(stored.size());
  for (std::size_t k = 0; k < stored.size(); ++k) {
    LinearisedContact& c = out[k];
    c.i = stored.i[k];
    c.j = stored.j[k];
    c.branch = ve.branch(static_cast<std::size_t>(c.i), static_cast<std::size_t>(c.j));
    c.reference_branch = F_inverse * c.branch;
    const double ri = g.radius[c.i], rj = g.radius[c.j], d = c.branch.norm();
    const double fn = contact.kn * (ri + rj - d), ft = stored.ft[k], M = stored.moment[k];
    c.status = status_of(stored.bonded[k] != 0, fn, ft, contact);
    if (c.status == ContactStatus::open) continue;
    c.rolling_capped =
        c.status != ContactStatus::bonded && std::fabs(M) >= (1.0 - kCapMargin) * contact.lr * fn;
    if (caps && c.status != ContactStatus::bonded) {
      c.status = (*caps)[k].sliding ? ContactStatus::sliding : ContactStatus::sticking;
      c.rolling_capped = (*caps)[k].rolling_capped;
    }
    const Eigen::Vector2d n = c.branch / d, t(-n.y(), n.x());
    c.force = fn * n + ft * t;
    c.response = response_matrix(c, d, ri, rj, fn, ft, M, contact);
  }
  return out;
}

std::vector<std::uint64_t> status_signature(const std::vector<LinearisedContact>& contacts) {
  std::vector<std::uint64_t> signature;
  signature.reserve(contacts.size());
  for (const LinearisedContact& c : contacts)
    signature.push_back((static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.i)) << 34) |
                        (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.j)) << 3) |
                        (static_cast<std::uint64_t>(c.status) << 1) | (c.rolling_capped ? 1u : 0u));
  return signature;
}

}  // namespace csm::micro
