#include "micro/MemoryBudget.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <limits>

namespace csm::micro {

MemoryLimit memory_limit() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  MemoryLimit limit{pages > 0 && page > 0
                        ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page)
                        : std::numeric_limits<std::uint64_t>::max(),
                    false};
  rlimit address_space{};
  if (getrlimit(RLIMIT_AS, &address_space) == 0 && address_space.rlim_cur != RLIM_INFINITY &&
      address_space.rlim_cur < limit.bytes)
    limit = {static_cast<std::uint64_t>(address_space.rlim_cur), true};
  return limit;
}

std::string byte_text(double bytes) {
  constexpr const char* kUnits[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB", "ZB", "YB"};
  int unit = 0;
  while (bytes >= 1000.0 && unit < 8) {
    bytes /= 1000.0;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.3g %s", bytes, kUnits[unit]);
  return text;
}

std::optional<std::string> beyond_memory(std::uint64_t count, std::uint64_t bytes_each,
                                         const std::string& what, const MemoryLimit& limit) {
  if (bytes_each == 0 || count <= limit.bytes / bytes_each) return std::nullopt;
  const double needed = static_cast<double>(count) * static_cast<double>(bytes_each);
  return what + ": " + std::to_string(count) + " x " + std::to_string(bytes_each) +
         " B = " + byte_text(needed) + ", more than the " +
         byte_text(static_cast<double>(limit.bytes)) +
         (limit.from_ulimit ? " of this process's address-space limit (raise it with ulimit -v)"
                            : " of this machine's physical memory");
}

}  // namespace csm::micro
