#pragma once
/// Partitioning of Gauss points over ranks by measured cost (METIS on a gp adjacency graph).
#include <cstddef>
#include <vector>

namespace csm::comm {

/// Neighbours of each gp (symmetric, no self loops): gps of the same and of adjacent elements,
/// so that a partition keeps spatial blocks together. Empty means "use fallback_graph".
using GpGraph = std::vector<std::vector<std::size_t>>;

/// A simple graph for when the caller gives none: the 4 gps of a Q8 element are connected and
/// each element's gps are connected to the next element's (a chain of elements).
[[nodiscard]] GpGraph fallback_graph(std::size_t n_gp);

/// Owner rank of each gp for `parts` ranks, balancing `costs` (seconds per gp; any positive
/// scale). Deterministic for given inputs. Throws std::invalid_argument on a malformed graph.
[[nodiscard]] std::vector<int> partition_gps(const GpGraph& graph, const std::vector<double>& costs,
                                             int parts);

/// `proposed` with its part labels permuted so that as many gps as possible stay with their
/// `current` owner (greedy on the largest overlaps): METIS numbers parts arbitrarily, and a
/// rebalance should move only the gps it must.
[[nodiscard]] std::vector<int> keep_owners(const std::vector<int>& current,
                                           const std::vector<int>& proposed, int parts);

/// Largest over mean of the per-rank sums of `costs` under `owner` (1 = perfect balance).
[[nodiscard]] double imbalance(const std::vector<int>& owner, const std::vector<double>& costs,
                               int parts);

}  // namespace csm::comm
