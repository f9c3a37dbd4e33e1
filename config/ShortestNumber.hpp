#pragma once
/// The shortest decimal text of a double that reads back to the same bits (std::to_chars).
#include <charconv>
#include <string>

namespace csm::config {

inline std::string shortest_text(double x) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  return std::string(buffer, end);
}

}  // namespace csm::config
