#pragma once
/// Shared inputs of the scene loader tests: a minimal valid scene and the repository's scenes.
#include <string>

namespace csm::config::testing {

/// Only the REQUIRED keys, one per line; lines 1-9, so text appended starts on line 10.
inline const std::string kMinimalScene =
    "specimen:\n"
    "  width: 0.01\n"
    "  height: 0.02\n"
    "  nx: 2\n"
    "  ny: 4\n"
    "loading:\n"
    "  test: compression\n"
    "  confining_pressure: 7.0e6\n"
    "  final_axial_strain: 0.05\n";

/// The minimal scene with the first occurrence of `from` replaced by `to`.
inline std::string minimal_with(const std::string& from, const std::string& to) {
  std::string text = kMinimalScene;
  const std::size_t at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// A file of the source tree, e.g. `repo_path("config/scenes/smoke.yaml")`.
inline std::string repo_path(const std::string& relative) {
  return std::string(CSM_SOURCE_DIR) + "/" + relative;
}

}  // namespace csm::config::testing
