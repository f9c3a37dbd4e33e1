#pragma once
/// The memory a count read from a file or a scene may claim, checked before it is allocated.
///
/// A hostile or mistaken file can declare 10⁹ grains or rows in a few bytes; allocating them
/// first would end the process with std::bad_alloc or the kernel's OOM killer instead of a
/// message. Every reader compares the bytes a count implies (the count times a per-item
/// estimate that is a lower bound of what the reader then holds) with this process's limit:
/// the machine's physical memory (sysconf), or the address-space limit (ulimit -v) when it is
/// lower. Stateless; the callers throw their own error types with the message.
#include <cstdint>
#include <optional>
#include <string>

namespace csm::micro {

/// How many bytes this process may hold, and where that number comes from.
struct MemoryLimit {
  std::uint64_t bytes = 0;
  bool from_ulimit = false;  ///< the address-space limit (ulimit -v), below physical memory
};

/// The machine's physical memory (_SC_PHYS_PAGES · _SC_PAGESIZE), or RLIMIT_AS when lower.
[[nodiscard]] MemoryLimit memory_limit();

/// "12.3 GB" (decimal units, 3 significant digits), for messages.
[[nodiscard]] std::string byte_text(double bytes);

/// Nothing when `count` items of `bytes_each` fit in `limit`; else the message
/// "<what>: <count> x <bytes_each> B = <X>, more than the <Y> of <source>; <how to raise it>".
/// Overflow-safe for any count (a count near 2⁶³ is refused, not wrapped).
[[nodiscard]] std::optional<std::string> beyond_memory(std::uint64_t count,
                                                       std::uint64_t bytes_each,
                                                       const std::string& what,
                                                       const MemoryLimit& limit = memory_limit());

}  // namespace csm::micro
