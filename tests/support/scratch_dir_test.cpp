// Tests tests/support/scratch_dir.hpp: scratch paths differ between calls, folders and
// processes, and no test names a fixed temporary path of its own.
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

TEST(ScratchPaths, TwoCallsAndTwoFoldersOfOneTestAreDistinct) {
  EXPECT_NE(usv::test::unique_scratch_path("same"), usv::test::unique_scratch_path("same"));
  const usv::test::ScratchDir a, b;
  EXPECT_NE(a.path(), b.path());
  std::ofstream(a.file("x")) << "a";
  EXPECT_TRUE(fs::exists(a.file("x")));  // b's creation left a's folder alone
  const fs::path helper = usv::test::scratch_folder("same");
  EXPECT_NE(helper, usv::test::scratch_folder("same"));
  EXPECT_TRUE(fs::is_directory(helper));
}

TEST(ScratchPaths, AnotherProcessGetsAnotherPath) {
  // a child of this process, first call there as here: only the process id tells them apart
  int pipe_ends[2];
  ASSERT_EQ(::pipe(pipe_ends), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    const std::string mine = usv::test::unique_scratch_path("twin").string();
    const ssize_t written = ::write(pipe_ends[1], mine.data(), mine.size());
    ::_exit(written == static_cast<ssize_t>(mine.size()) ? 0 : 1);
  }
  ::close(pipe_ends[1]);
  std::string theirs;
  char buffer[512];
  for (ssize_t n; (n = ::read(pipe_ends[0], buffer, sizeof buffer)) > 0;) theirs.append(buffer, n);
  ::close(pipe_ends[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_NE(theirs, usv::test::unique_scratch_path("twin").string());
  EXPECT_NE(theirs.find(std::to_string(child)), std::string::npos) << theirs;
}

// Every temporary path of the tests comes from scratch_dir.hpp (the fuzz harnesses' one file per
// process, fuzz/fuzz_input.hpp, is keyed by its process id): a fixed name elsewhere would let
// two suites run at once delete each other's files.
TEST(ScratchPaths, NoTestNamesAFixedOne) {
  // spelled in two parts, so that this file does not match itself
  const std::vector<std::string> patterns = {std::string("temp_directory") + "_path(",
                                             std::string("\"/") + "tmp"};
  const std::vector<std::string> allowed = {"support/scratch_dir.hpp", "fuzz/fuzz_input.hpp"};
  std::vector<std::string> offenders;
  for (const auto& entry : fs::recursive_directory_iterator(USV_TESTS_DIR)) {
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
    const std::string relative = fs::relative(entry.path(), USV_TESTS_DIR).string();
    bool skip = false;
    for (const std::string& a : allowed) skip |= relative == a;
    if (skip) continue;
    std::ifstream in(entry.path());
    std::ostringstream text;
    text << in.rdbuf();
    for (const std::string& p : patterns) {
      if (text.str().find(p) != std::string::npos) offenders.push_back(relative + ": " + p);
    }
  }
  EXPECT_TRUE(offenders.empty()) << "use support/scratch_dir.hpp in: " << [&] {
    std::string all;
    for (const std::string& o : offenders) all += "\n  " + o;
    return all;
  }();
}

}  // namespace
