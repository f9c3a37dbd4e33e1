#include "micro/LeftOutGrains.hpp"

#include "micro/PeriodicCell.hpp"

#include <algorithm>
#include <numeric>

namespace csm::micro {
namespace {

/// A rattler pressed by its one contact is moved this far beyond it (fraction of ⟨a⟩), so that
/// the contact is lost rather than left touching at zero overlap.
constexpr double kRattlerClearance = 1.0e-9;

}  // namespace

bool place_left_out_grains(VolumeElement& end, const VolumeElement& start,
                           const std::vector<bool>& left_out, const IncrementForces& forces,
                           double spin, const std::vector<IncrementForces::GrainPair>& candidates) {
  const std::size_t n = end.grain_count();
  std::vector<std::size_t> root(n);
  std::iota(root.begin(), root.end(), std::size_t{0});
  const auto find = [&root](std::size_t g) {
    while (root[g] != g) g = root[g] = root[root[g]];
    return g;
  };
  std::vector<bool> bonded(n, false), touching(n, false);
  for (const auto& c : forces.touching()) {
    touching[static_cast<std::size_t>(c.pair.first)] = true;
    touching[static_cast<std::size_t>(c.pair.second)] = true;
    if (!c.bonded) continue;
    const auto i = static_cast<std::size_t>(c.pair.first),
               j = static_cast<std::size_t>(c.pair.second);
    bonded[i] = bonded[j] = true;
    if (left_out[i] && left_out[j]) {
      const std::size_t a = find(i), b = find(j);
      root[std::max(a, b)] = std::min(a, b);
    }
  }
  const Eigen::Matrix2d to_end = end.cell.inverse() * start.cell;
  auto& g = end.grains;
  bool moved = false;
  const auto move_to = [&moved](double& coordinate, double value) {
    moved = moved || coordinate != value;
    coordinate = value;
  };
  const auto& g0 = start.grains;
  for (std::size_t k = 0; k < n; ++k) {
    if (!left_out[k]) continue;
    move_to(g.theta[k], g0.theta[k] - spin);
    const std::size_t r = find(k);
    if (r == k) continue;  // the first grain of its cluster stays where it is
    double dsx = g0.sx[k] - g0.sx[r], dsy = g0.sy[k] - g0.sy[r];
    const double wrap_x = nearest_integer(dsx), wrap_y = nearest_integer(dsy);
    const Eigen::Vector2d shape = to_end * Eigen::Vector2d(dsx - wrap_x, dsy - wrap_y);
    move_to(g.sx[k], g.sx[r] + wrap_x + shape.x());
    move_to(g.sy[k], g.sy[r] + wrap_y + shape.y());
  }
  // The overlaps of the loose grains: one is a push that nothing balances, two or more a cage,
  // which the next stiffness takes in (the grain then has the contacts of K). K is kept over
  // several corrections, so a grain it holds can have become loose since: a rattler whose one
  // overlap the grazing rule left open answered the iteration with no force and the DEM's end
  // test with a whole contact force (that test failed 77 % of the implicit increments that
  // failed on the 1x1 paper element at 7 MPa, mostly through such grains: docs/TRADEOFFS.md).
  const auto loose = [&](std::size_t k) { return (left_out[k] || !touching[k]) && !bonded[k]; };
  std::vector<int> overlaps(n, 0);
  std::vector<std::size_t> pressed;
  for (std::size_t at = 0; at < candidates.size(); ++at) {
    const auto i = static_cast<std::size_t>(candidates[at].first),
               j = static_cast<std::size_t>(candidates[at].second);
    if (!(loose(i) || loose(j)) || end.branch(i, j).norm() >= g.radius[i] + g.radius[j]) continue;
    ++overlaps[i];
    ++overlaps[j];
    pressed.push_back(at);
  }
  const Eigen::Matrix2d H_inverse = end.cell.inverse();
  for (const std::size_t at : pressed) {
    const auto i = static_cast<std::size_t>(candidates[at].first),
               j = static_cast<std::size_t>(candidates[at].second);
    const bool move_j = loose(j) && overlaps[j] == 1, move_i = loose(i) && overlaps[i] == 1;
    if (!(move_i || move_j)) continue;
    const Eigen::Vector2d l = end.branch(i, j);
    const double gap = g.radius[i] + g.radius[j] - l.norm() + kRattlerClearance * end.mean_radius();
    const Eigen::Vector2d away = H_inverse * (l.normalized() * gap);
    const std::size_t pushed = move_j ? j : i;
    const double sign = move_j ? 1.0 : -1.0;
    g.sx[pushed] += sign * away.x();
    g.sy[pushed] += sign * away.y();
    moved = true;
  }
  return moved;
}

}  // namespace csm::micro
