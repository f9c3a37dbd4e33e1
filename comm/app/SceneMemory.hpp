#pragma once
/// The memory a scene's run needs at least, checked against this machine's before the mesh and
/// the VEs are allocated (micro/MemoryBudget.hpp). Stateless.
#include "config/Scene.hpp"
#include "micro/MemoryBudget.hpp"

#include <optional>
#include <string>

namespace csm::app {

/// Lower bounds of what a run holds per item, in bytes: a grain's committed and trial state
/// (13 doubles each) with its share of contacts (about 1.5 a grain, 25 bytes each, twice); a
/// Gauss point's farm record, tangent and fields; an element's share of the sparse stiffness
/// (16 dofs, each coupled to about 40) and vectors.
inline constexpr double kBytesPerGrain = 280.0;
inline constexpr double kBytesPerGaussPoint = 1000.0;
inline constexpr double kBytesPerElement = 1000.0;

/// The bytes rank 0 of `ranks` holds at least: its share of the Gauss points' VEs and the
/// whole macro problem.
[[nodiscard]] double scene_bytes(const config::Scene& scene, int ranks);

/// Nothing when `scene_bytes` fits in `limit`; else the message naming the keys, the bytes
/// needed and the limit, and what to change.
[[nodiscard]] std::optional<std::string> scene_beyond_memory(
    const config::Scene& scene, int ranks, const micro::MemoryLimit& limit = micro::memory_limit());

}  // namespace csm::app
