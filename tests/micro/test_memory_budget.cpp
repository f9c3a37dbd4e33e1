// The memory limit of a count read from a file or a scene (micro/MemoryBudget.hpp), with real
// numbers: what fits, what does not, the message, and RLIMIT_AS lowering the limit.
#include "micro/MemoryBudget.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdint>

namespace csm::micro {
namespace {

constexpr std::uint64_t kGiB = 1ULL << 30;

TEST(MemoryBudget, CountsThatFitPassAndOthersAreRefusedWithTheNumbers) {
  const MemoryLimit sixteen{16 * kGiB, false};
  // 10⁷ grains of 280 B = 2.8 GB fit in 16 GiB = 17.2 GB; 10⁹ grains = 280 GB do not.
  EXPECT_FALSE(beyond_memory(10'000'000, 280, "grains", sixteen));
  const auto why = beyond_memory(1'000'000'000, 280, "points/grain", sixteen);
  ASSERT_TRUE(why);
  EXPECT_EQ(*why,
            "points/grain: 1000000000 x 280 B = 280 GB, more than the 17.2 GB of this machine's "
            "physical memory");
  // The boundary: exactly the limit fits, one more item does not.
  EXPECT_FALSE(beyond_memory(16 * kGiB / 8, 8, "x", sixteen));
  EXPECT_TRUE(beyond_memory(16 * kGiB / 8 + 1, 8, "x", sixteen));
}

TEST(MemoryBudget, HugeCountsDoNotWrapAround) {
  // 2⁶² rows of 8 B overflow 64 bits when multiplied; they must be refused, not wrap to 0.
  const auto why = beyond_memory(1ULL << 62, 8, "rows", {kGiB, true});
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("= 36.9 EB"), std::string::npos) << *why;
  EXPECT_NE(why->find("1.07 GB of this process's address-space limit (raise it with ulimit -v)"),
            std::string::npos)
      << *why;
}

TEST(MemoryBudget, LimitIsPhysicalMemoryOrTheLowerAddressSpaceLimit) {
  const auto physical = static_cast<std::uint64_t>(sysconf(_SC_PHYS_PAGES)) *
                        static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_AS, &saved), 0);
  if (saved.rlim_cur == RLIM_INFINITY || saved.rlim_cur >= physical) {
    EXPECT_EQ(memory_limit().bytes, physical);
    EXPECT_FALSE(memory_limit().from_ulimit);
  }
  // Lower the soft limit to 64 GiB or below physical memory (never below what this test uses),
  // then restore it: the soft limit may be raised back up to the hard one.
  rlimit lowered = saved;
  lowered.rlim_cur = std::min<rlim_t>(physical - 1, saved.rlim_cur);
  ASSERT_EQ(setrlimit(RLIMIT_AS, &lowered), 0);
  const MemoryLimit limit = memory_limit();
  ASSERT_EQ(setrlimit(RLIMIT_AS, &saved), 0);
  EXPECT_EQ(limit.bytes, physical - 1);
  EXPECT_TRUE(limit.from_ulimit);
}

TEST(MemoryBudget, ByteTextHasThreeSignificantDigits) {
  EXPECT_EQ(byte_text(999.0), "999 B");
  EXPECT_EQ(byte_text(1.0e3), "1 kB");
  EXPECT_EQ(byte_text(1073741824.0), "1.07 GB");
  EXPECT_EQ(byte_text(2.8e11), "280 GB");
}

}  // namespace
}  // namespace csm::micro
