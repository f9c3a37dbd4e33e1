#include "micro/ContactForces.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "micro/PeriodicCell.hpp"

namespace csm::micro {
namespace {

/// Verlet skin as a fraction of the mean radius: rebuilds every few hundred quasi-static steps.
constexpr double kSkinFraction = 0.3;

}  // namespace

ContactForces::ContactForces(VolumeElement& ve, const ContactParameters& parameters,
                             double viscous_damping)
    : ve_(ve), law_(parameters),
      damping_coefficient_(2.0 * viscous_damping * std::sqrt(parameters.kn)),
      list_(kSkinFraction * ve.mean_radius()) {
  const std::size_t n = ve.grain_count();
  for (auto* a : {&ux_, &uy_, &fx_, &fy_, &torque_}) a->assign(n, 0.0);
  const auto& c = ve.contacts;
  pi_ = c.i;
  pj_ = c.j;
  active_flag_.assign(c.size(), 1);
  bonded_ = c.bonded;
  ft_ = c.ft;
  moment_ = c.moment;
}

void ContactForces::refresh_list() {
  if (!list_.needs_rebuild(ve_.cell, ve_.grains)) return;
  list_.build(ve_.cell, ve_.grains);
  // Merge the sorted new candidates with the sorted old pairs: states carry over, and active
  // pairs that left the candidate set (stretched bonds) stay in it; inactive old pairs go.
  const auto& fresh = list_.pairs();
  std::vector<std::int32_t> pi, pj;
  std::vector<std::uint8_t> active, bonded;
  std::vector<double> ft, moment;
  const auto append = [&](std::pair<std::int32_t, std::int32_t> key, std::uint8_t is_active,
                          std::uint8_t is_bonded, double f_t, double m) {
    pi.push_back(key.first);
    pj.push_back(key.second);
    active.push_back(is_active);
    bonded.push_back(is_bonded);
    ft.push_back(f_t);
    moment.push_back(m);
  };
  constexpr std::pair<std::int32_t, std::int32_t> kEnd{INT32_MAX, INT32_MAX};
  std::size_t a = 0, b = 0;
  while (a < fresh.size() || b < pi_.size()) {
    const auto key_new = a < fresh.size() ? fresh[a] : kEnd;
    const auto key_old = b < pi_.size() ? std::pair(pi_[b], pj_[b]) : kEnd;
    if (key_new < key_old) {
      append(key_new, 0, 0, 0.0, 0.0);
      ++a;
      continue;
    }
    if (key_old == key_new || active_flag_[b])
      append(key_old, active_flag_[b], bonded_[b], ft_[b], moment_[b]);
    if (key_old == key_new) ++a;
    ++b;
  }
  pi_.swap(pi);
  pj_.swap(pj);
  active_flag_.swap(active);
  bonded_.swap(bonded);
  ft_.swap(ft);
  moment_.swap(moment);
}

void ContactForces::compute(const Eigen::Matrix2d& L, double dt) {
  refresh_list();
  const auto& g = ve_.grains;
  const Eigen::Matrix2d& H = ve_.cell;
  for (std::size_t k = 0; k < g.size(); ++k) {
    ux_[k] = H(0, 0) * g.vx[k] + H(0, 1) * g.vy[k];
    uy_[k] = H(1, 0) * g.vx[k] + H(1, 1) * g.vy[k];
  }
  std::fill(fx_.begin(), fx_.end(), 0.0);
  std::fill(fy_.begin(), fy_.end(), 0.0);
  std::fill(torque_.begin(), torque_.end(), 0.0);
  stress_.setZero();
  contact_force_sum_ = 0.0;
  active_ = 0;
  const double w = 0.5 * (L(1, 0) - L(0, 1));
  for (std::size_t p = 0; p < pi_.size(); ++p) pair_force(p, L, w, dt);
  stress_ /= ve_.area();
}

void ContactForces::pair_force(std::size_t p, const Eigen::Matrix2d& L, double w, double dt) {
  const auto& g = ve_.grains;
  const Eigen::Matrix2d& H = ve_.cell;
  const int i = pi_[p], j = pj_[p];
  double dsx = g.sx[j] - g.sx[i], dsy = g.sy[j] - g.sy[i];
  nearest_image(dsx, dsy);
  const double lx = H(0, 0) * dsx + H(0, 1) * dsy, ly = H(1, 0) * dsx + H(1, 1) * dsy;
  const double ri = g.radius[i], rj = g.radius[j];
  const double d2 = lx * lx + ly * ly;
  if (!active_flag_[p] && d2 >= (ri + rj) * (ri + rj)) return;
  const double d = std::sqrt(d2);
  const double nx = lx / d, ny = ly / d, tx = -ny, ty = nx;
  // Relative velocity of j's centre: affine L·l plus fluctuations.
  const double vx = L(0, 0) * lx + L(0, 1) * ly + ux_[j] - ux_[i];
  const double vy = L(1, 0) * lx + L(1, 1) * ly + uy_[j] - uy_[i];
  const double omega_n = (vx * tx + vy * ty) / d;
  const double wi = g.omega[i] + w, wj = g.omega[j] + w;
  const double dut = (omega_n * (ri + rj) - wi * ri - wj * rj) * dt;
  const double dtheta = (g.omega[j] - g.omega[i]) * dt;
  double fn = 0.0;
  bool broke = false;
  const auto outcome =
      law_.update(ri + rj - d, dut, dtheta, bonded_[p], ft_[p], moment_[p], fn, broke);
  if (broke) ++ve_.broken_bonds;
  if (outcome == ContactOutcome::lost) {
    active_flag_[p] = 0;
    return;
  }
  active_flag_[p] = 1;
  ++active_;
  if (damping_coefficient_ > 0.0) {
    const double mi = ve_.mass(i), mj = ve_.mass(j);
    const double dashpot = -damping_coefficient_ * std::sqrt(mi * mj / (mi + mj)) *
                           (vx * nx + vy * ny);
    fn = bonded_[p] ? fn + dashpot : std::max(0.0, fn + dashpot);
  }
  const double ft = ft_[p], M = moment_[p];
  const double fjx = fn * nx + ft * tx, fjy = fn * ny + ft * ty;
  fx_[j] += fjx;
  fy_[j] += fjy;
  fx_[i] -= fjx;
  fy_[i] -= fjy;
  torque_[i] -= ri * ft + M;
  torque_[j] += M - rj * ft;
  // Love–Weber with the force on i (by j) and the branch from i to j: tension positive.
  stress_(0, 0) -= fjx * lx;
  stress_(0, 1) -= fjx * ly;
  stress_(1, 0) -= fjy * lx;
  stress_(1, 1) -= fjy * ly;
  contact_force_sum_ += std::sqrt(fjx * fjx + fjy * fjy);
}

double ContactForces::unbalanced_force_ratio() const {
  if (active_ == 0 || contact_force_sum_ == 0.0) return 0.0;
  double resultant = 0.0;
  for (std::size_t k = 0; k < fx_.size(); ++k)
    resultant += std::sqrt(fx_[k] * fx_[k] + fy_[k] * fy_[k]);
  const double mean_resultant = resultant / static_cast<double>(fx_.size());
  const double mean_contact = contact_force_sum_ / static_cast<double>(active_);
  return mean_resultant / mean_contact;
}

void ContactForces::bond_touching(double gap_tolerance) {
  refresh_list();
  const auto& g = ve_.grains;
  const Eigen::Matrix2d& H = ve_.cell;
  for (std::size_t p = 0; p < pi_.size(); ++p) {
    const int i = pi_[p], j = pj_[p];
    double dsx = g.sx[j] - g.sx[i], dsy = g.sy[j] - g.sy[i];
    nearest_image(dsx, dsy);
    const double gap = (H * Eigen::Vector2d(dsx, dsy)).norm() - g.radius[i] - g.radius[j];
    if (!active_flag_[p] && gap >= gap_tolerance) continue;
    active_flag_[p] = 1;
    bonded_[p] = 1;
  }
}

void ContactForces::store_contacts() const {
  auto& c = ve_.contacts;
  c.clear();
  for (std::size_t p = 0; p < pi_.size(); ++p)
    if (active_flag_[p]) c.push_back(pi_[p], pj_[p], bonded_[p] == 1, ft_[p], moment_[p]);
}

}  // namespace csm::micro
