// METIS partitions of gps by measured cost, and the imbalance measure.
#include "comm/GpPartition.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace csm::comm {
namespace {

TEST(GpPartition, FallbackGraphLinksElementsAndNeighbours) {
  const GpGraph graph = fallback_graph(12);  // 3 elements of 4 gps
  ASSERT_EQ(graph.size(), 12u);
  // gp 0 sees its own element (1,2,3) and the next one (4..7): 7 neighbours.
  EXPECT_EQ(graph[0].size(), 7u);
  // gp 5 sees elements 0, 1 and 2 minus itself: 11.
  EXPECT_EQ(graph[5].size(), 11u);
  for (std::size_t a = 0; a < graph.size(); ++a)
    for (std::size_t b : graph[a])
      EXPECT_NE(std::find(graph[b].begin(), graph[b].end(), a), graph[b].end());
}

TEST(GpPartition, ImbalanceIsMaxOverMean) {
  // loads: rank 0 = 1 + 2 = 3, rank 1 = 1; mean 2, max 3.
  EXPECT_DOUBLE_EQ(imbalance({0, 0, 1}, {1.0, 2.0, 1.0}, 2), 1.5);
  EXPECT_DOUBLE_EQ(imbalance({0, 1}, {0.0, 0.0}, 2), 1.0);
}

TEST(GpPartition, UnitCostsSplitEvenly) {
  const std::vector<int> owner = partition_gps(fallback_graph(40), std::vector<double>(40, 1.0), 2);
  const auto on_zero = std::count(owner.begin(), owner.end(), 0);
  EXPECT_GE(on_zero, 18);
  EXPECT_LE(on_zero, 22);
}

TEST(GpPartition, CostlyBandGetsFewerGpsPerRank) {
  // gps 0..7 cost 10 (a shear band), the other 32 cost 1: total 112, 56 per rank of 2.
  std::vector<double> costs(40, 1.0);
  std::fill(costs.begin(), costs.begin() + 8, 10.0);
  const std::vector<int> owner = partition_gps(fallback_graph(40), costs, 2);
  EXPECT_LT(imbalance(owner, costs, 2), 1.1);
  EXPECT_GT(imbalance(std::vector<int>(owner.size(), 0), costs, 2), 1.9);
}

TEST(GpPartition, FewerGpsThanRanksGetOneEach) {
  EXPECT_EQ(partition_gps(fallback_graph(2), {1.0, 5.0}, 3), (std::vector<int>{0, 1}));
}

TEST(GpPartition, RelabellingKeepsGpsWithTheirOwners) {
  // The proposal is the current partition with parts 0 and 1 swapped and one gp moved.
  const std::vector<int> current{0, 0, 0, 1, 1, 1, 2, 2};
  const std::vector<int> proposed{1, 1, 1, 0, 0, 2, 2, 2};
  EXPECT_EQ(keep_owners(current, proposed, 3), (std::vector<int>{0, 0, 0, 1, 1, 2, 2, 2}));
}

TEST(GpPartition, MalformedGraphIsRefused) {
  EXPECT_THROW((void)partition_gps({{1}, {}}, {1.0, 1.0}, 2), std::invalid_argument);
  EXPECT_THROW((void)partition_gps({{0}, {}}, {1.0, 1.0}, 2), std::invalid_argument);
  EXPECT_THROW((void)partition_gps(fallback_graph(3), {1.0}, 2), std::invalid_argument);
}

}  // namespace
}  // namespace csm::comm
