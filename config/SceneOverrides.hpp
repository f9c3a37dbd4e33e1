#pragma once
/// Internal to config/: applying `--set key.path=value` overrides to a parsed scene document.
#include "config/SceneFile.hpp"

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>

namespace csm::config {

/// Writes each override into `root` (a map), creating missing sections. Returns, per overridden
/// key path, the `--set` argument it came from, so messages about it can name the argument.
/// Throws SceneError for an unknown key, a section given as a key, a key given twice, or a value
/// that is not YAML.
std::map<std::string, std::string> apply_overrides(YAML::Node& root, const Overrides& overrides,
                                                   const std::string& label);

/// The schema's key closest to `name` among `candidates` within two edits, or "" if none is.
std::string closest_key(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace csm::config
