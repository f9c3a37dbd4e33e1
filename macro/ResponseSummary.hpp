#pragma once
/// Small summaries of a batch of gp responses that the load stepping and the Newton solver both
/// report (stateless functions over the responses the caller owns).
#include "macro/MaterialPoints.hpp"

#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace csm::macro {

/// The most overloaded gp of a batch: its largest rupture index and its id (0, 0 for none).
struct LargestRuptureIndex {
  double zeta = 0.0;
  std::size_t gp = 0;
};

inline LargestRuptureIndex largest_rupture_index(const std::vector<PointResponse>& responses) {
  LargestRuptureIndex largest;
  for (std::size_t gp = 0; gp < responses.size(); ++gp) {
    if (responses[gp].stats.largest_rupture_index <= largest.zeta) continue;
    largest = {responses[gp].stats.largest_rupture_index, gp};
  }
  return largest;
}

/// Four significant digits: std::to_string's fixed six decimals print an increment of 1e-7 as 0.
inline std::string significant(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", x);
  return text;
}

}  // namespace csm::macro
