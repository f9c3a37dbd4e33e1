#pragma once
/// SceneError: the one error a scene file, text or override can raise, naming where it went wrong.
#include <stdexcept>
#include <string>

namespace csm::config {

/// A rejected scene: the source (file path, `<text>` or the `--set` argument), the 1-based line
/// (0 when unknown), the full key path (e.g. `contact.friction`, empty for the whole document) and
/// what is wrong. `what()` reads like a compiler message: `scene.yaml:12: contact.friction: ...`.
class SceneError : public std::runtime_error {
 public:
  SceneError(std::string source, int line, std::string key, std::string detail);

  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] const std::string& key() const { return key_; }
  [[nodiscard]] const std::string& detail() const { return detail_; }

 private:
  std::string source_;
  int line_;
  std::string key_;
  std::string detail_;
};

}  // namespace csm::config
