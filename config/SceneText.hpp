#pragma once
/// Helpers of the scene text as a reader meets it (stateless): the excerpt a message quotes of a
/// value, and the check that the text is UTF-8.
#include <cstddef>
#include <string>

namespace csm::config {

/// The text whole up to 60 characters, else its start and its length, so that a value of 10⁷
/// characters still makes a message of one short line.
inline std::string excerpt(const std::string& text) {
  constexpr std::size_t kShown = 60;
  if (text.size() <= kShown) return text;
  return text.substr(0, kShown) + "... (" + std::to_string(text.size()) + " characters)";
}

/// The 1-based line of the first byte that is not part of a UTF-8 sequence, 0 when all are.
inline int invalid_utf8_line(const std::string& text) {
  int line = 1;
  for (std::size_t k = 0; k < text.size();) {
    const auto byte = static_cast<unsigned char>(text[k]);
    const int follow = byte < 0x80           ? 0
                       : (byte >> 5) == 0x6  ? 1
                       : (byte >> 4) == 0xE  ? 2
                       : (byte >> 3) == 0x1E ? 3
                                             : -1;
    if (follow < 0 || text.size() - k <= static_cast<std::size_t>(follow)) return line;
    for (int f = 1; f <= follow; ++f)
      if ((static_cast<unsigned char>(text[k + f]) >> 6) != 0x2) return line;
    line += byte == '\n' ? 1 : 0;
    k += 1 + static_cast<std::size_t>(follow);
  }
  return 0;
}

}  // namespace csm::config
