#include "comm/app/SceneMemory.hpp"

#include <cmath>

namespace csm::app {

double scene_bytes(const config::Scene& scene, int ranks) {
  const double elements = static_cast<double>(scene.specimen.nx) * scene.specimen.ny;
  const double gps_here = std::ceil(4.0 * elements / std::max(ranks, 1));
  return gps_here * (scene.grains.count * kBytesPerGrain + kBytesPerGaussPoint) +
         elements * kBytesPerElement;
}

std::optional<std::string> scene_beyond_memory(const config::Scene& scene, int ranks,
                                               const micro::MemoryLimit& limit) {
  const double needed = scene_bytes(scene, ranks);
  if (needed <= static_cast<double>(limit.bytes)) return std::nullopt;
  const auto& s = scene.specimen;
  return "specimen.nx x specimen.ny = " + std::to_string(s.nx) + " x " + std::to_string(s.ny) +
         " elements of grains.count = " + std::to_string(scene.grains.count) + " grains a VE on " +
         std::to_string(ranks) + (ranks == 1 ? " rank" : " ranks") + " need at least " +
         micro::byte_text(needed) + " on rank 0 (" +
         std::to_string(static_cast<int>(kBytesPerGrain)) +
         " B a grain, 1 kB a Gauss point and an element), more than the " +
         micro::byte_text(static_cast<double>(limit.bytes)) +
         (limit.from_ulimit ? " of the address-space limit (raise it with ulimit -v)"
                            : " of this machine's physical memory") +
         "; use fewer elements or grains, or more ranks";
}

}  // namespace csm::app
