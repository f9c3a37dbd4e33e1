#include "micro/IncrementForces.hpp"

#include "micro/PeriodicCell.hpp"
#include "micro/UnbalancedForce.hpp"

#include <algorithm>
#include <cmath>

namespace csm::micro {
namespace {

std::int8_t sign_of(double x) { return x < 0.0 ? -1 : 1; }

bool contains(const std::vector<IncrementForces::GrainPair>& sorted,
              IncrementForces::GrainPair pair) {
  return std::binary_search(sorted.begin(), sorted.end(), pair);
}

void insert_sorted(std::vector<IncrementForces::GrainPair>& sorted,
                   IncrementForces::GrainPair pair) {
  const auto at = std::lower_bound(sorted.begin(), sorted.end(), pair);
  if (at == sorted.end() || *at != pair) sorted.insert(at, pair);
}

/// The nearest-image branch from i to j of `ve`.
Eigen::Vector2d branch_of(const VolumeElement& ve, IncrementForces::GrainPair pair) {
  const auto& g = ve.grains;
  double dsx = g.sx[pair.second] - g.sx[pair.first], dsy = g.sy[pair.second] - g.sy[pair.first];
  nearest_image(dsx, dsy);
  return ve.cell * Eigen::Vector2d(dsx, dsy);
}

}  // namespace

IncrementForces::IncrementForces(const VolumeElement& start, const ContactParameters& contact)
    : start_(start), law_(contact), mean_radius_(start.mean_radius()) {
  // The active set starts from the caps of the start's last equilibrium (the margin of
  // ContactLinearisation: the stored forces were capped at the normal force of that state).
  const auto& c = start.contacts;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (c.bonded[k]) continue;
    const GrainPair pair(c.i[k], c.j[k]);
    const double fn = law_.kn * (start.grains.radius[pair.first] +
                                 start.grains.radius[pair.second] - start_branch(pair).norm());
    Assumed a;
    if (std::fabs(c.ft[k]) >= (1.0 - kCapMargin) * law_.mu * fn) a.slide = sign_of(c.ft[k]);
    if (std::fabs(c.moment[k]) >= (1.0 - kCapMargin) * law_.lr * fn) a.roll = sign_of(c.moment[k]);
    if (a.slide != 0 || a.roll != 0) assumed_.emplace(pair, a);
  }
}

IncrementForces::StartState IncrementForces::start_state(GrainPair pair) const {
  const auto& c = start_.contacts;
  std::size_t lo = 0, hi = c.size();
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (GrainPair(c.i[mid], c.j[mid]) < pair)
      lo = mid + 1;
    else
      hi = mid;
  }
  if (lo == c.size() || GrainPair(c.i[lo], c.j[lo]) != pair) return {};
  const bool broken = contains(broken_, pair);
  return {static_cast<std::uint8_t>(c.bonded[lo] && !broken), c.ft[lo], c.moment[lo], true};
}

Eigen::Vector2d IncrementForces::start_branch(GrainPair pair) const {
  return branch_of(start_, pair);
}

void IncrementForces::compute(const VolumeElement& end, double spin,
                              const std::vector<GrainPair>& candidates) {
  const auto& g = end.grains;
  const auto& g0 = start_.grains;
  const std::size_t n = g.size();
  for (auto* a : {&fx_, &fy_, &torque_}) a->assign(n, 0.0);
  touching_.clear();
  ft_.clear();
  moment_.clear();
  contact_force_sum_ = 0.0;
  double s00 = 0.0, s01 = 0.0, s10 = 0.0, s11 = 0.0;
  // The stored contacts of the start (bonds stretched beyond the list's reach included) merged
  // with the candidates, in sorted order.
  std::vector<GrainPair> pairs;
  pairs.reserve(start_.contacts.size() + candidates.size());
  for (std::size_t k = 0; k < start_.contacts.size(); ++k)
    pairs.emplace_back(start_.contacts.i[k], start_.contacts.j[k]);
  const auto stored_end = static_cast<std::ptrdiff_t>(pairs.size());
  pairs.insert(pairs.end(), candidates.begin(), candidates.end());
  std::inplace_merge(pairs.begin(), pairs.begin() + stored_end, pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  for (const GrainPair& pair : pairs) {
    const auto [i, j] = pair;
    const Eigen::Vector2d l = branch_of(end, pair);
    const double ri = g.radius[i], rj = g.radius[j], rho = ri + rj, d = l.norm();
    StartState s = start_state(pair);
    if (!s.bonded && !touches_still(pair, d < rho)) continue;
    const Eigen::Vector2d n0 = start_branch(pair).normalized(), nv = l / d;
    const double turned = std::atan2(n0.x() * nv.y() - n0.y() * nv.x(), n0.dot(nv));
    const double dtheta_i = g.theta[i] - g0.theta[i], dtheta_j = g.theta[j] - g0.theta[j];
    const double dut = rho * turned - (dtheta_i + spin) * ri - (dtheta_j + spin) * rj;
    const double overlap = rho - d, fn = law_.kn * overlap;
    const double ft_trial = s.ft - law_.kt * dut;
    const double M_trial = s.moment - law_.kr * (dtheta_j - dtheta_i);
    PairStatus status{pair, s.bonded != 0, 0, 0, 0, 0, fn};
    s.ft = ft_trial;
    s.moment = M_trial;
    if (!s.bonded) {
      if (const auto a = assumed_.find(pair); a != assumed_.end()) {
        status.slide = a->second.slide;
        status.roll = a->second.roll;
      }
      const double ft_cap = law_.mu * fn, M_cap = law_.lr * fn;
      status.wants_slide = std::fabs(ft_trial) > ft_cap ? sign_of(ft_trial) : 0;
      status.wants_roll = std::fabs(M_trial) > M_cap ? sign_of(M_trial) : 0;
      if (status.slide != 0) s.ft = status.slide * ft_cap;
      if (status.roll != 0) s.moment = status.roll * M_cap;
    }
    touching_.push_back(status);
    ft_.push_back(s.ft);
    moment_.push_back(s.moment);
    contact_force_sum_ += std::sqrt(fn * fn + s.ft * s.ft);
    const Eigen::Vector2d t(-nv.y(), nv.x());
    const Eigen::Vector2d f = fn * nv + s.ft * t;  // on j
    fx_[j] += f.x();
    fy_[j] += f.y();
    torque_[j] += s.moment - rj * s.ft;
    fx_[i] -= f.x();
    fy_[i] -= f.y();
    torque_[i] -= ri * s.ft + s.moment;
    s00 -= f.x() * l.x();
    s01 -= f.x() * l.y();
    s10 -= f.y() * l.x();
    s11 -= f.y() * l.y();
  }
  stress_ << s00, s01, s10, s11;
  stress_ /= end.area();
}

double IncrementForces::unbalanced_force_ratio(double force_floor) const {
  return micro::unbalanced_force_ratio(fx_, fy_, contact_force_sum_,
                                       static_cast<std::int64_t>(touching_.size()), force_floor);
}

double IncrementForces::unbalanced_torque_ratio(double force_floor) const {
  std::vector<double> arm(torque_.size());
  for (std::size_t g = 0; g < arm.size(); ++g) arm[g] = torque_[g] / mean_radius_;
  const std::vector<double> none(torque_.size(), 0.0);
  return micro::unbalanced_force_ratio(arm, none, contact_force_sum_,
                                       static_cast<std::int64_t>(touching_.size()), force_floor);
}

std::int64_t IncrementForces::break_overloaded_bonds() {
  std::int64_t added = 0;
  for (std::size_t k = 0; k < touching_.size(); ++k) {
    const PairStatus& s = touching_[k];
    if (!s.bonded || law_.rupture_index(s.fn, ft_[k], moment_[k]) <= 1.0) continue;
    insert_sorted(broken_, s.pair);
    ++added;
  }
  return added;
}

std::vector<CapStatus> IncrementForces::caps() const {
  std::vector<CapStatus> out(touching_.size());
  for (std::size_t k = 0; k < touching_.size(); ++k)
    out[k] = CapStatus{touching_[k].slide != 0, touching_[k].roll != 0};
  return out;
}

int IncrementForces::update_active_set() {
  int changed = 0;
  // A flip is a change of the assumed cap or of its direction; the second flip leaves the contact
  // on the cap it is on (or moves it to the one its trial force wants).
  const auto flip = [&changed](std::int8_t& assumed, std::int8_t wanted, int& flips) {
    if (flips >= 2 || assumed == wanted) return;
    if (++flips >= 2 && wanted == 0) return;
    ++changed;
    assumed = wanted;
  };
  for (const PairStatus& s : touching_) {
    if (s.bonded || (s.slide == s.wants_slide && s.roll == s.wants_roll)) continue;
    Assumed& a = assumed_[s.pair];
    flip(a.slide, s.wants_slide, a.coulomb_flips);
    flip(a.roll, s.wants_roll, a.rolling_flips);
  }
  return changed;
}

bool IncrementForces::touches_still(GrainPair pair, bool overlapping) {
  Touch& t = touches_[pair];
  if (t.seen && t.touching != overlapping && t.flips < 2) ++t.flips;
  t.seen = true;
  t.touching = overlapping;
  return overlapping && t.flips < 2;
}

int IncrementForces::release_grazing_contacts() {
  int released = 0;
  for (auto& entry : touches_) {
    Touch& t = entry.second;
    if (t.flips < 2 || t.released || !t.touching) continue;
    t.flips = 0;
    t.released = true;
    ++released;
  }
  return released;
}

int IncrementForces::fixed_on_cap() const {
  int n = 0;
  for (const auto& entry : assumed_)
    n += entry.second.coulomb_flips >= 2 || entry.second.rolling_flips >= 2 ? 1 : 0;
  return n;
}

IncrementForces::ActiveSet IncrementForces::active_set() const {
  ActiveSet out;
  for (const auto& [pair, a] : assumed_)
    if (a.slide != 0 || a.roll != 0) out.emplace(pair, std::make_pair(a.slide, a.roll));
  return out;
}

void IncrementForces::assume(const ActiveSet& caps) {
  assumed_.clear();
  for (const auto& [pair, cap] : caps) {
    Assumed a;
    a.slide = cap.first;
    a.roll = cap.second;
    assumed_.emplace(pair, a);
  }
}

void IncrementForces::store_contacts(VolumeElement& end) const {
  auto& c = end.contacts;
  c.clear();
  for (std::size_t k = 0; k < touching_.size(); ++k)
    c.push_back(touching_[k].pair.first, touching_[k].pair.second, touching_[k].bonded, ft_[k],
                moment_[k]);
  end.broken_bonds = start_.broken_bonds + static_cast<std::int64_t>(broken_.size());
}

}  // namespace csm::micro
