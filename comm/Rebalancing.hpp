#pragma once
/// Rebalancing of the MPI farm: the measured cost of every gp, the decision to repartition
/// after a commit, and the migration of committed point states to their new owners.
#include "comm/FarmLayout.hpp"
#include "comm/FarmSettings.hpp"
#include "comm/GpPartition.hpp"
#include "comm/PointHost.hpp"
#include "macro/MaterialPoints.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace csm::comm {

/// A proposed repartition: the new owner of every gp, the measured max/mean load ratio that
/// called for it and the ratio the new owners are predicted to have.
struct Rebalance {
  std::vector<int> target;
  double measured = 1.0;
  double predicted = 1.0;
};

/// The master's load balance (MpiFarm owns it): the gp graph, the wall time measured per gp
/// since the last commit, and the count and log of the rebalances done.
class LoadBalancer {
 public:
  /// Throws std::invalid_argument on a graph without one entry per gp (fallback_graph if
  /// empty) or a threshold below 1.
  LoadBalancer(std::size_t n_gp, GpGraph graph, const FarmSettings& settings);

  [[nodiscard]] const GpGraph& graph() const { return graph_; }
  [[nodiscard]] int count() const { return count_; }

  /// Adds each gp's measured wall time (out[gp].stats.wall_s) to its cost.
  void add_costs(const std::vector<macro::PointResponse>& out);
  /// A repartition when the measured imbalance of `owner` exceeds the threshold and a new
  /// partition (keeping as many gps with their owner as it can) predicts a smaller one.
  [[nodiscard]] std::optional<Rebalance> plan(const std::vector<int>& owner, int ranks) const;
  /// Counts a rebalance that moved `moved` gps after load step `step`, and logs it.
  void record(const Rebalance& done, std::size_t moved, std::int64_t step);
  /// Starts the measurement of the next load step.
  void forget_costs();

 private:
  double threshold_;
  std::ostream* log_;
  GpGraph graph_;
  std::vector<double> costs_;
  int count_ = 0;
};

/// Collective: each rank gives away the points that `target` (one owner per gp) moves
/// elsewhere and adopts those it receives; layout.owner becomes `target`. Returns the number
/// of gps that moved.
std::size_t exchange_states(FarmLayout& layout, PointHost& points, const std::vector<int>& target);

}  // namespace csm::comm
