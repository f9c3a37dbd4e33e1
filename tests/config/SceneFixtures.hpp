#pragma once
/// Shared inputs of the scene loader tests: a minimal valid scene and the repository's scenes.
#include "config/SceneFile.hpp"

#include <map>
#include <sstream>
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

/// Every key of a resolved scene (to_yaml: sections at the margin, keys indented) by its path,
/// with its value as to_yaml writes it.
inline std::map<std::string, std::string> resolved(const Scene& scene) {
  std::map<std::string, std::string> values;
  std::istringstream text(to_yaml(scene));
  std::string section;
  for (std::string line; std::getline(text, line);) {
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    const bool nested = line.rfind("  ", 0) == 0;
    const std::string key = line.substr(nested ? 2 : 0, colon - (nested ? 2 : 0));
    const std::string value = colon + 2 <= line.size() ? line.substr(colon + 2) : "";
    if (!nested && value.empty())
      section = key;
    else
      values[nested ? section + "." + key : key] = value;
  }
  return values;
}

}  // namespace csm::config::testing
