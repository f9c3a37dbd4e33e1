#pragma once
/// Argument checks of micro/: each throws std::invalid_argument naming the offending quantity.
#include <cmath>
#include <stdexcept>
#include <string>

namespace csm::micro {

inline void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}

inline void require_positive(double value, const char* name) {
  require(std::isfinite(value) && value > 0.0,
          std::string(name) + " must be finite and > 0, got " + std::to_string(value));
}

inline void require_non_negative(double value, const char* name) {
  require(std::isfinite(value) && value >= 0.0,
          std::string(name) + " must be finite and >= 0, got " + std::to_string(value));
}

}  // namespace csm::micro
