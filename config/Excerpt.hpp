#pragma once
/// excerpt(): a value as a scene message quotes it (stateless).
#include <string>

namespace csm::config {

/// The text whole up to 60 characters, else its start and its length, so that a value of 10⁷
/// characters still makes a message of one short line.
inline std::string excerpt(const std::string& text) {
  constexpr std::size_t kShown = 60;
  if (text.size() <= kShown) return text;
  return text.substr(0, kShown) + "... (" + std::to_string(text.size()) + " characters)";
}

}  // namespace csm::config
