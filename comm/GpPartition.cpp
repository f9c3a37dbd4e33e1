#include "comm/GpPartition.hpp"

#include <metis.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace csm::comm {

GpGraph fallback_graph(std::size_t n_gp) {
  constexpr std::size_t kGpPerElement = 4;
  GpGraph graph(n_gp);
  auto link = [&](std::size_t a, std::size_t b) {
    graph[a].push_back(b);
    graph[b].push_back(a);
  };
  for (std::size_t a = 0; a < n_gp; ++a) {
    const std::size_t element = a / kGpPerElement;
    for (std::size_t b = a + 1; b < n_gp && b / kGpPerElement <= element + 1; ++b) link(a, b);
  }
  return graph;
}

namespace {
void check_graph(const GpGraph& graph) {
  for (std::size_t a = 0; a < graph.size(); ++a)
    for (std::size_t b : graph[a]) {
      if (b >= graph.size() || b == a)
        throw std::invalid_argument("gp graph: gp " + std::to_string(a) +
                                    " has an invalid neighbour " + std::to_string(b));
      if (std::find(graph[b].begin(), graph[b].end(), a) == graph[b].end())
        throw std::invalid_argument("gp graph is not symmetric: " + std::to_string(a) + " -> " +
                                    std::to_string(b) + " has no way back");
    }
}

/// METIS wants integer vertex weights: costs scaled so the largest is 10^6, at least 1.
std::vector<idx_t> integer_weights(const std::vector<double>& costs) {
  const double largest = costs.empty() ? 0.0 : *std::max_element(costs.begin(), costs.end());
  std::vector<idx_t> weights(costs.size(), 1);
  if (!(largest > 0.0)) return weights;
  for (std::size_t i = 0; i < costs.size(); ++i)
    weights[i] = std::max<idx_t>(1, static_cast<idx_t>(std::lround(1e6 * costs[i] / largest)));
  return weights;
}
}  // namespace

std::vector<int> partition_gps(const GpGraph& graph, const std::vector<double>& costs, int parts) {
  if (costs.size() != graph.size())
    throw std::invalid_argument("partition_gps: " + std::to_string(costs.size()) + " costs for " +
                                std::to_string(graph.size()) + " gps");
  if (parts < 1) throw std::invalid_argument("partition_gps: part count must be positive");
  std::vector<int> owner(graph.size(), 0);
  if (parts == 1 || graph.empty()) return owner;
  check_graph(graph);
  // METIS cannot split fewer vertices than parts; one gp per rank is then the best there is.
  if (graph.size() <= static_cast<std::size_t>(parts)) {
    std::iota(owner.begin(), owner.end(), 0);
    return owner;
  }

  std::vector<idx_t> xadj{0};
  std::vector<idx_t> adjncy;
  for (const auto& neighbours : graph) {
    for (std::size_t b : neighbours) adjncy.push_back(static_cast<idx_t>(b));
    xadj.push_back(static_cast<idx_t>(adjncy.size()));
  }
  std::vector<idx_t> vwgt = integer_weights(costs);
  idx_t nvtxs = static_cast<idx_t>(graph.size());
  idx_t ncon = 1;
  idx_t nparts = parts;
  idx_t objval = 0;
  std::vector<idx_t> part(graph.size(), 0);
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;  // the same partition on every run and every rank
  options[METIS_OPTION_NUMBERING] = 0;
  const int rc =
      METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), vwgt.data(), nullptr, nullptr,
                          &nparts, nullptr, nullptr, options, &objval, part.data());
  if (rc != METIS_OK)
    throw std::runtime_error("METIS_PartGraphKway failed with code " + std::to_string(rc));
  std::transform(part.begin(), part.end(), owner.begin(),
                 [](idx_t p) { return static_cast<int>(p); });
  return owner;
}

std::vector<int> keep_owners(const std::vector<int>& current, const std::vector<int>& proposed,
                             int parts) {
  const auto n = static_cast<std::size_t>(parts);
  std::vector<std::size_t> overlap(n * n, 0);  // overlap[new part * n + old owner]
  for (std::size_t gp = 0; gp < proposed.size(); ++gp)
    ++overlap[static_cast<std::size_t>(proposed[gp]) * n + static_cast<std::size_t>(current[gp])];
  std::vector<int> label(n, -1);
  std::vector<bool> taken(n, false);
  for (std::size_t round = 0; round < n; ++round) {
    std::size_t best = n * n;
    for (std::size_t k = 0; k < n * n; ++k)
      if (label[k / n] < 0 && !taken[k % n] && (best == n * n || overlap[k] > overlap[best]))
        best = k;
    label[best / n] = static_cast<int>(best % n);
    taken[best % n] = true;
  }
  std::vector<int> owner(proposed.size());
  for (std::size_t gp = 0; gp < proposed.size(); ++gp)
    owner[gp] = label[static_cast<std::size_t>(proposed[gp])];
  return owner;
}

double imbalance(const std::vector<int>& owner, const std::vector<double>& costs, int parts) {
  std::vector<double> load(static_cast<std::size_t>(parts), 0.0);
  for (std::size_t gp = 0; gp < owner.size(); ++gp)
    load[static_cast<std::size_t>(owner[gp])] += costs[gp];
  const double total = std::accumulate(load.begin(), load.end(), 0.0);
  if (!(total > 0.0)) return 1.0;
  return *std::max_element(load.begin(), load.end()) / (total / parts);
}

}  // namespace csm::comm
