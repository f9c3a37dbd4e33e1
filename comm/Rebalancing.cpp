#include "comm/Rebalancing.hpp"

#include <algorithm>
#include <iomanip>
#include <stdexcept>
#include <string>
#include <utility>

namespace csm::comm {

LoadBalancer::LoadBalancer(std::size_t n_gp, GpGraph graph, const FarmSettings& settings)
    : threshold_(settings.rebalance_threshold),
      log_(settings.log),
      graph_(graph.empty() ? fallback_graph(n_gp) : std::move(graph)),
      costs_(n_gp, 0.0) {
  if (graph_.size() != n_gp)
    throw std::invalid_argument("MpiFarm: the gp graph does not have one entry per gp");
  if (!(threshold_ >= 1.0))
    throw std::invalid_argument(
        "MpiFarm: rebalance_threshold is a max/mean load ratio and must be >= 1, got " +
        std::to_string(threshold_));
}

void LoadBalancer::add_costs(const std::vector<macro::PointResponse>& out) {
  for (std::size_t gp = 0; gp < costs_.size(); ++gp) costs_[gp] += out[gp].stats.wall_s;
}

std::optional<Rebalance> LoadBalancer::plan(const std::vector<int>& owner, int ranks) const {
  const double ratio = imbalance(owner, costs_, ranks);
  if (ranks <= 1 || !(ratio > threshold_)) return std::nullopt;
  Rebalance proposal{keep_owners(owner, partition_gps(graph_, costs_, ranks), ranks), ratio, 0.0};
  proposal.predicted = imbalance(proposal.target, costs_, ranks);
  if (!(proposal.predicted < ratio)) return std::nullopt;
  return proposal;
}

void LoadBalancer::record(const Rebalance& done, std::size_t moved, std::int64_t step) {
  ++count_;
  if (!log_) return;
  *log_ << "rebalance after load step " << step << ": measured imbalance " << std::setprecision(3)
        << done.measured << " > " << threshold_ << ", moved " << moved << " of " << costs_.size()
        << " gps, predicted imbalance " << done.predicted << "\n";
}

void LoadBalancer::forget_costs() { std::fill(costs_.begin(), costs_.end(), 0.0); }

std::size_t exchange_states(FarmLayout& layout, PointHost& points, const std::vector<int>& target) {
  const std::vector<std::string> outgoing = points.give_away(target, layout.rank, layout.ranks);
  for (const std::string& bytes : exchange_bytes(layout.comm, outgoing))
    if (!bytes.empty()) points.adopt(bytes);
  std::size_t moved = 0;
  for (std::size_t gp = 0; gp < layout.n_gp; ++gp) moved += target[gp] != layout.owner[gp];
  layout.owner = target;
  return moved;
}

}  // namespace csm::comm
