// Tests tools/usv with sizes the machine cannot hold
// (docs/reliability.md#sizes-the-machine-cannot-hold): refused before anything is allocated,
// naming the flag, the estimate and what is available, with exit 2, under an address-space
// limit and under the machine's own memory.
#include "support/scratch_dir.hpp"
#include "support/usv_cli.hpp"

#include "usv/memory.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

using usv::test::CommandResult;

// `usv <arguments>` with its address space limited to `kilobytes` (ulimit -v), as a user's
// shell or a batch system may set it.
CommandResult usv_limited(long kilobytes, const std::string& arguments) {
  const std::string binary = std::string(std::getenv("USV_BINARY_DIR")) + "/usv";
  return usv::test::run("sh -c 'ulimit -v " + std::to_string(kilobytes) + " && exec " + binary +
                        " " + arguments + "'");
}

bool has(const CommandResult& r, const std::string& text) {
  return r.output.find(text) != std::string::npos;
}

// Inside the flag's range (1 << 22), beyond an 8 GB address space: this ended in
// std::bad_alloc's terminate before the worlds were sized.
TEST(UsvCliSizes, BenchEnvBeyondTheAddressSpaceLimitIsRefusedNamingTheFlag) {
  const CommandResult r = usv_limited(8000000, "bench env --scenario phase2 --worlds 4194304");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r, "usv: error: --worlds 4194304: 4194304 worlds of phase2 need about "))
      << r.output;
  EXPECT_TRUE(has(r, "this process can still allocate (the address-space limit RLIMIT_AS"))
      << r.output;
  EXPECT_TRUE(has(r, "fit")) << r.output;
  EXPECT_FALSE(has(r, "terminate")) << r.output;
}

// A million expert episodes of phase 1 (200 steps of 97 floats each at most) take over 100 GiB:
// more than the machine's MemAvailable, refused before the expert runs, and nothing written.
TEST(UsvCliSizes, DemosGenerateOfMoreThanTheMachineHoldsIsRefused) {
  const std::uint64_t gib = std::uint64_t{1} << 30;
  if (usv::available_memory().bytes > 100 * gib) GTEST_SKIP() << "this machine holds them";
  const usv::test::ScratchDir dir;
  const std::string out = dir.file("expert.usvdemo");
  const CommandResult r =
      usv::test::usv("demos generate --scenario phase1 --episodes 1000000 --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r,
                  "usv: error: --episodes 1000000: 1000000 expert episodes of up to 200 "
                  "steps of phase1 and their file image need about "))
      << r.output;
  EXPECT_TRUE(has(r, "this process can still allocate")) << r.output;
  EXPECT_TRUE(dir.entries().empty());
}

// The other commands that take --worlds size them the same way, and so does the random chart
// generator its obstacles.
TEST(UsvCliSizes, EveryWorldCountIsSizedBeforeItIsAllocated) {
  CommandResult r = usv_limited(2000000, "bench dynamics --worlds 4194304 --seconds 0.01");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r, "--worlds 4194304: 4194304 worlds of the vessel dynamics need")) << r.output;
  r = usv_limited(2000000, "bench chart --worlds 4194304 --steps 1 --repeats 1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r, "--worlds 4194304: 4194304 worlds of phase2 need")) << r.output;
  // a random chart's obstacles are counted before any is placed
  r = usv::test::usv("chart generate --size 100000 --density 100000 --out /nonexistent/x.toml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r, "--size 100000 m and --density 100000 per km^2: 1000000000 obstacles"))
      << r.output;
}

}  // namespace
