#include "config/SceneError.hpp"

#include <sstream>

namespace csm::config {
namespace {

std::string compose(const std::string& source, int line, const std::string& key,
                    const std::string& detail) {
  std::ostringstream text;
  text << source;
  if (line > 0) text << ':' << line;
  text << ": ";
  if (!key.empty()) text << key << ": ";
  text << detail;
  return text.str();
}

}  // namespace

SceneError::SceneError(std::string source, int line, std::string key, std::string detail)
    : std::runtime_error(compose(source, line, key, detail)),
      source_(std::move(source)),
      line_(line),
      key_(std::move(key)),
      detail_(std::move(detail)) {}

}  // namespace csm::config
