// Tests engine/src/util/memory.cpp: what the process can still allocate (MemAvailable and
// RLIMIT_AS), the refusal of a request that needs more, and the out-of-memory line of the mains.
#include "usv/memory.hpp"

#include "usv/error.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

constexpr std::uint64_t kMiB = std::uint64_t{1} << 20;

TEST(Memory, BytesAreWrittenWithTheirUnit) {
  EXPECT_EQ(usv::format_bytes(512), "512 B");
  EXPECT_EQ(usv::format_bytes(3 * 1024 + 102), "3.10 KiB");
  EXPECT_EQ(usv::format_bytes(25 * kMiB / 2 * 1024), "12.5 GiB");
  EXPECT_EQ(usv::format_bytes(300 * kMiB), "300 MiB");
}

TEST(Memory, AbsurdRequestsSaturateInsteadOfWrapping) {
  EXPECT_EQ(usv::memory_product(3, 4, 5), 17u);
  EXPECT_EQ(usv::memory_product(UINT64_MAX / 2, 3), UINT64_MAX);
  EXPECT_EQ(usv::memory_product(1, UINT64_MAX, 1), UINT64_MAX);
}

TEST(Memory, ARequestBeyondWhatIsAvailableIsRefusedNamingItsFlagAndWhatFits) {
  EXPECT_EQ(usv::require_memory({"--worlds 4", 4, 1024, 10, "worlds of phase2"}), 4106u);
  const usv::MemoryRequest absurd{"--worlds 5", 5, UINT64_MAX / 4, 0, "worlds of phase2"};
  try {
    usv::require_memory(absurd);
    FAIL() << "accepted";
  } catch (const usv::InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("--worlds 5: 5 worlds of phase2 need about 16.0 EiB (4.00 EiB each), more "
                      "than the ",
                      0),
              0u)
        << m;
    EXPECT_NE(m.find("this process can still allocate ("), std::string::npos) << m;
    EXPECT_NE(m.find("); at most 0 fit"), std::string::npos) << m;
  }
}

// In a child, so that the limit stays there: RLIMIT_AS, less what the child has mapped, binds
// where it is tighter than MemAvailable, and the refusal says so.
TEST(Memory, TheAddressSpaceLimitBindsWhereItIsTighter) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer maps terabytes of shadow memory: no address-space limit";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "AddressSanitizer maps terabytes of shadow memory: no address-space limit";
#endif
#endif
  const pid_t child = ::fork();
  if (child == 0) {
    // the child's mappings as they are (VmSize, proc(5)), and 64 MiB more
    unsigned long mapped_kb = 0;
    if (std::FILE* f = std::fopen("/proc/self/status", "r")) {
      char line[256];
      while (std::fgets(line, sizeof line, f) != nullptr) {
        if (std::sscanf(line, "VmSize: %lu kB", &mapped_kb) == 1) break;
      }
      std::fclose(f);
    }
    rlimit limit{};
    ::getrlimit(RLIMIT_AS, &limit);
    limit.rlim_cur = mapped_kb * 1024 + 64 * kMiB;
    if (::setrlimit(RLIMIT_AS, &limit) != 0) ::_exit(10);
    const usv::AvailableMemory a = usv::available_memory();
    if (a.bytes > 64 * kMiB || a.bytes < 32 * kMiB) ::_exit(11);
    if (a.limit.find("RLIMIT_AS (ulimit -v)") == std::string::npos) ::_exit(12);
    try {
      usv::require_memory({"--episodes 2", 2, 64 * kMiB, 0, "expert episodes"});
      ::_exit(13);
    } catch (const usv::InputError& e) {
      if (std::string(e.what()).find("RLIMIT_AS") == std::string::npos) ::_exit(14);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10 setrlimit, 11 bytes, 12 limit, 13 accepted, 14 message";
}

TEST(Memory, TheOutOfMemoryLineSaysWhatIsLeft) {
  testing::internal::CaptureStderr();
  usv::report_out_of_memory("usv");
  const std::string line = testing::internal::GetCapturedStderr();
  EXPECT_EQ(line.rfind("usv: error: out of memory (std::bad_alloc): an allocation failed (", 0), 0u)
      << line;
  EXPECT_NE(line.find("ask for fewer worlds, episodes or obstacles\n"), std::string::npos) << line;
}

}  // namespace
