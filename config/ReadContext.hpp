#pragma once
/// ReadContext: what the walk of a scene knows besides the document (owned by the walk).
#include "config/SceneError.hpp"

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>

namespace csm::config {

/// The 1-based line of a node, 0 when yaml-cpp does not know it.
inline int line_of(const YAML::Node& node) {
  return node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
}

/// What the walk knows besides the document: where the text came from, which keys an override
/// set, and which keys were given (with their lines), for defaults and cross-key messages.
class ReadContext {
 public:
  ReadContext(std::string label, std::map<std::string, std::string> overridden)
      : label_(std::move(label)), overridden_(std::move(overridden)) {}

  [[noreturn]] void fail(const std::string& path, const YAML::Node& node,
                         const std::string& detail) const {
    fail_at(path, line_of(node), detail);
  }
  [[noreturn]] void fail_given(const std::string& path, const std::string& detail) const {
    const auto it = given_.find(path);
    fail_at(path, it == given_.end() ? 0 : it->second, detail);
  }
  void note_given(const std::string& path, const YAML::Node& node) { given_[path] = line_of(node); }
  [[nodiscard]] bool given(const std::string& path) const { return given_.count(path) > 0; }

 private:
  [[noreturn]] void fail_at(const std::string& path, int line, const std::string& detail) const {
    const auto it = overridden_.find(path);
    if (it != overridden_.end()) throw SceneError("--set " + it->second, 0, path, detail);
    throw SceneError(label_, line, path, detail);
  }

  std::string label_;
  std::map<std::string, std::string> overridden_;
  std::map<std::string, int> given_;
};

}  // namespace csm::config
