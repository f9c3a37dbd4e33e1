// ContactForces: the DEM kernel's contact pass (the Verlet list, the touching pairs, the contact
// law, the force and torque sums) and its by-products (unbalanced force, bonding, stored
// contacts). Over 250 lines on purpose: the hot loop and its helpers stay in one translation
// unit so that the compiler inlines them (the kernel's speed in docs/PERFORMANCE.md).
#include "micro/ContactForces.hpp"

#include "micro/PeriodicCell.hpp"
#include "micro/UnbalancedForce.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace csm::micro {
namespace {

/// The force and torque on grain i over its run of pairs (i, j₁), (i, j₂), … (the pairs are
/// sorted by i), summed in registers and stored once when the run ends, so that consecutive
/// pairs of one grain do not wait for each other's stores (3 % of a step, measured). The
/// subtractions are those of fx[i] −= … in the same order, and no pair of the run reaches grain
/// i through its j (j > i): the same bits.
class GrainRunSum {
 public:
  GrainRunSum(double* fx, double* fy, double* torque) : fx_(fx), fy_(fy), torque_(torque) {}

  void subtract(int grain, double x, double y, double t) {
    if (grain != grain_) {
      store();
      grain_ = grain;
      x_ = fx_[grain];
      y_ = fy_[grain];
      t_ = torque_[grain];
    }
    x_ -= x;
    y_ -= y;
    t_ -= t;
  }
  /// Writes the sums of the run under way back; call it before the arrays are read.
  void store() const {
    if (grain_ < 0) return;
    fx_[grain_] = x_;
    fy_[grain_] = y_;
    torque_[grain_] = t_;
  }

 private:
  double *fx_, *fy_, *torque_;
  int grain_ = -1;
  double x_ = 0.0, y_ = 0.0, t_ = 0.0;
};

}  // namespace

ContactForces::ContactForces(VolumeElement& ve, const ContactParameters& parameters,
                             double viscous_damping)
    : ContactForces(ve, parameters, viscous_damping, NeighbourList(list_skin(ve))) {}

ContactForces::ContactForces(VolumeElement& ve, const ContactParameters& parameters,
                             double viscous_damping, NeighbourList list)
    : ve_(ve),
      law_(parameters),
      damping_coefficient_(2.0 * viscous_damping * std::sqrt(parameters.kn)),
      list_(std::move(list)) {
  if (list_.skin() != list_skin(ve)) list_ = NeighbourList(list_skin(ve));
  const std::size_t n = ve.grain_count();
  for (auto* a : {&ux_, &uy_, &fx_, &fy_, &torque_}) a->assign(n, 0.0);
  mass_.resize(n);
  for (std::size_t g = 0; g < n; ++g) mass_[g] = ve.mass(g);
  const auto& c = ve.contacts;
  pairs_.resize(c.size());
  state_.resize(c.size());
  for (std::size_t p = 0; p < c.size(); ++p) {
    pairs_[p] = GrainPair(c.i[p], c.j[p]);
    state_[p] = PairState{c.ft[p], c.moment[p], 0.0, 1, c.bonded[p]};
  }
  if (!list_.needs_rebuild(ve.cell, ve.grains)) merge_candidates();
}

void ContactForces::refresh_list() {
  if (!list_.needs_rebuild(ve_.cell, ve_.grains)) return;
  list_.build(ve_.cell, ve_.grains);
  merge_candidates();
}

void ContactForces::merge_candidates() {
  // Merge the sorted new candidates with the sorted old pairs: states carry over, and active
  // pairs that left the candidate set (stretched bonds) stay in it; inactive old pairs go.
  const auto& fresh = list_.pairs();
  std::vector<GrainPair> pairs;
  std::vector<PairState> state;
  const auto append = [&](GrainPair key, const PairState& s) {
    pairs.push_back(key);
    state.push_back(s);
  };
  constexpr GrainPair kEnd{INT32_MAX, INT32_MAX};
  std::size_t a = 0, b = 0;
  while (a < fresh.size() || b < pairs_.size()) {
    const auto key_new = a < fresh.size() ? fresh[a] : kEnd;
    const auto key_old = b < pairs_.size() ? pairs_[b] : kEnd;
    if (key_new < key_old) {
      append(key_new, PairState{});
      ++a;
      continue;
    }
    if (key_old == key_new || state_[b].active) append(key_old, state_[b]);
    if (key_old == key_new) ++a;
    ++b;
  }
  pairs_.swap(pairs);
  state_.swap(state);
}

void ContactForces::compute(const Eigen::Matrix2d& L, double dt) {
  refresh_list();
  const auto& g = ve_.grains;
  const std::size_t n = g.size();
  const double H00 = ve_.cell(0, 0), H01 = ve_.cell(0, 1), H10 = ve_.cell(1, 0),
               H11 = ve_.cell(1, 1);
  for (std::size_t k = 0; k < n; ++k) {
    ux_[k] = H00 * g.vx[k] + H01 * g.vy[k];
    uy_[k] = H10 * g.vx[k] + H11 * g.vy[k];
  }
  std::fill(fx_.begin(), fx_.end(), 0.0);
  std::fill(fy_.begin(), fy_.end(), 0.0);
  std::fill(torque_.begin(), torque_.end(), 0.0);
  // Block after block of touching pairs; the sums run on across the blocks in the sorted
  // order, so the blocking changes no bit.
  const double affine_spin = 0.5 * (L(1, 0) - L(0, 1));
  PairSums sums;
  for (std::size_t next = 0; next < pairs_.size();) {
    next = collect_touching(L, next);
    touching_->kinematics(affine_spin, dt);
    apply_contact_law(sums);
  }
  const double inv_area = 1.0 / ve_.area();
  stress_ << sums.s00 * inv_area, sums.s01 * inv_area, sums.s10 * inv_area, sums.s11 * inv_area;
  active_ = sums.count;
  ve_.broken_bonds += sums.broken;
}

std::size_t ContactForces::collect_touching(const Eigen::Matrix2d& L, std::size_t begin) {
  const auto& g = ve_.grains;
  const double H00 = ve_.cell(0, 0), H01 = ve_.cell(0, 1), H10 = ve_.cell(1, 0),
               H11 = ve_.cell(1, 1);
  const double L00 = L(0, 0), L01 = L(0, 1), L10 = L(1, 0), L11 = L(1, 1);
  const double *sx = g.sx.data(), *sy = g.sy.data(), *radius = g.radius.data(),
               *omega = g.omega.data(), *ux = ux_.data(), *uy = uy_.data();
  const PairState* state = state_.data();
  const GrainPair* pairs = pairs_.data();
  TouchingPairs& t = *touching_;
  std::size_t m = 0, p = begin;
  for (; p < pairs_.size() && m < TouchingPairs::kCapacity; ++p) {
    const auto [i, j] = pairs[p];
    double dsx = sx[j] - sx[i], dsy = sy[j] - sy[i];
    nearest_image(dsx, dsy);
    const double lx = H00 * dsx + H01 * dsy, ly = H10 * dsx + H11 * dsy;
    const double ri = radius[i], rj = radius[j];
    const double d2 = lx * lx + ly * ly;
    // Written at m whether or not the pair touches, kept by advancing m: the stores take no
    // branch on pairs that come and go in the skin (GCC branches only on the active flag,
    // which an active pair keeps from step to step).
    const bool touching = state[p].active || d2 < (ri + rj) * (ri + rj);
    t.pair[m] = static_cast<std::int32_t>(p);
    t.lx[m] = lx;
    t.ly[m] = ly;
    t.ri[m] = ri;
    t.rj[m] = rj;
    // Relative velocity of j's centre: affine L·l plus fluctuations.
    t.vx[m] = L00 * lx + L01 * ly + ux[j] - ux[i];
    t.vy[m] = L10 * lx + L11 * ly + uy[j] - uy[i];
    t.omega_i[m] = omega[i];
    t.omega_j[m] = omega[j];
    m += touching ? 1 : 0;
  }
  t.count = m;
  return p;
}

void ContactForces::apply_contact_law(PairSums& sums) {
  const TouchingPairs& t = *touching_;
  const BondedContactLaw law = law_;  // a local copy: stores below cannot change its constants
  const double damping = damping_coefficient_;
  const double* radius = ve_.grains.radius.data();
  const GrainPair* pairs = pairs_.data();
  double *fx = fx_.data(), *fy = fy_.data(), *torque = torque_.data();
  PairState* state = state_.data();
  double s00 = sums.s00, s01 = sums.s01, s10 = sums.s10, s11 = sums.s11;
  std::int64_t count = 0, broken = 0;
  GrainRunSum on_i(fx, fy, torque);
  for (std::size_t k = 0; k < t.count; ++k) {
    const std::size_t p = static_cast<std::size_t>(t.pair[k]);
    const auto [i, j] = pairs[p];
    double fn = 0.0;
    bool broke = false;
    PairState& s = state[p];
    const auto outcome =
        law.update(t.overlap[k], t.dut[k], t.dtheta[k], s.bonded, s.ft, s.moment, fn, broke);
    broken += broke ? 1 : 0;
    if (outcome == ContactOutcome::lost) {
      s.active = 0;
      continue;
    }
    s.active = 1;
    ++count;
    if (damping > 0.0) {
      const double mi = mass_[i], mj = mass_[j];
      const double dashpot = -damping * std::sqrt(mi * mj / (mi + mj)) * t.vn[k];
      fn = s.bonded ? fn + dashpot : std::max(0.0, fn + dashpot);
    }
    s.fn = fn;
    const double ft = s.ft, M = s.moment;
    const double nx = t.nx[k], ny = t.ny[k], tx = -ny, ty = nx;
    const double fjx = fn * nx + ft * tx, fjy = fn * ny + ft * ty;
    fx[j] += fjx;
    fy[j] += fjy;
    torque[j] += M - radius[j] * ft;
    on_i.subtract(i, fjx, fjy, radius[i] * ft + M);
    // Love–Weber with the force on i (by j) and the branch from i to j: tension positive.
    const double lx = t.lx[k], ly = t.ly[k];
    s00 -= fjx * lx;
    s01 -= fjx * ly;
    s10 -= fjy * lx;
    s11 -= fjy * ly;
  }
  on_i.store();
  sums.s00 = s00;
  sums.s01 = s01;
  sums.s10 = s10;
  sums.s11 = s11;
  sums.count += count;
  sums.broken += broken;
}

double ContactForces::unbalanced_force_ratio(double force_floor) const {
  // |f^c| = √(fn² + ft²) in the contact frame, summed here rather than in the pair loop: the
  // ratio is asked once per hold window, the loop runs every step (its square root and
  // loop-carried sum were the hottest instructions of a step).
  double contact_force_sum = 0.0;
  for (const PairState& s : state_)
    if (s.active) contact_force_sum += std::sqrt(s.fn * s.fn + s.ft * s.ft);
  return micro::unbalanced_force_ratio(fx_, fy_, contact_force_sum, active_, force_floor);
}

void ContactForces::bond_touching(double gap_tolerance) {
  refresh_list();
  const auto& g = ve_.grains;
  const Eigen::Matrix2d& H = ve_.cell;
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const auto [i, j] = pairs_[p];
    double dsx = g.sx[j] - g.sx[i], dsy = g.sy[j] - g.sy[i];
    nearest_image(dsx, dsy);
    const double gap = (H * Eigen::Vector2d(dsx, dsy)).norm() - g.radius[i] - g.radius[j];
    if (!state_[p].active && gap >= gap_tolerance) continue;
    state_[p].active = 1;
    state_[p].bonded = 1;
  }
}

void ContactForces::store_contacts() const {
  auto& c = ve_.contacts;
  c.clear();
  for (std::size_t p = 0; p < pairs_.size(); ++p)
    if (state_[p].active)
      c.push_back(pairs_[p].first, pairs_[p].second, state_[p].bonded == 1, state_[p].ft,
                  state_[p].moment);
}

}  // namespace csm::micro
