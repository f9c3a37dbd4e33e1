#pragma once
/// Reading and writing scene files: YAML text in, a validated Scene out, and back.
///
/// Every function throws SceneError on bad input, with one message naming the key path and line.
#include "config/Scene.hpp"

#include <string>
#include <vector>

namespace csm::config {

/// Overrides `key.path=value`, as given to `--set`. Each value is read as a YAML scalar or flow
/// collection (e.g. `contact.friction=0.4`, `localisation.element=[0,4]`) and validated like the
/// same key in the file; a key may be overridden once.
using Overrides = std::vector<std::string>;

/// Where a scene text comes from: the label used in messages and the name used when the text
/// has no `name` key.
struct SceneOrigin {
  std::string label = "<text>";
  std::string default_name = "scene";
};

/// Loads, overrides and validates a scene file; `name` defaults to the file's stem.
Scene load_scene_file(const std::string& path, const Overrides& overrides = {});

/// Loads, overrides and validates a scene from YAML text.
Scene load_scene_text(const std::string& text, const Overrides& overrides = {},
                      const SceneOrigin& origin = {});

/// The fully resolved scene as YAML: every key, defaults filled, doubles in their shortest exact
/// form, so that `load_scene_text(to_yaml(s)) == s`.
std::string to_yaml(const Scene& scene);

/// Every key path of the schema (`name`, `specimen.width`, ...), in file order.
std::vector<std::string> scene_key_paths();

}  // namespace csm::config
