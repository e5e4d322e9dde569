// Tests engine/io/src/files.cpp: an atomic write replaces the file whole and removes the stale
// temporaries that killed writers of the same file left, never a live writer's.
#include "usv/files.hpp"

#include "support/scratch_dir.hpp"

#include "usv/error.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The pid of a process that has exited and been waited for: no process has it (until the
// kernel hands it out again, which takes a wrap of the whole pid range).
pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

// A child that lives until its pipe is closed.
struct LiveChild {
  LiveChild() {
    if (::pipe(ends) != 0) ADD_FAILURE() << "pipe";
    pid = ::fork();
    if (pid == 0) {
      ::close(ends[1]);
      char c;
      while (::read(ends[0], &c, 1) > 0) {
      }
      ::_exit(0);
    }
    ::close(ends[0]);
  }
  ~LiveChild() {
    ::close(ends[1]);
    int status = 0;
    ::waitpid(pid, &status, 0);
  }
  int ends[2] = {-1, -1};
  pid_t pid = 0;
};

TEST(IoFiles, AtomicWriteReplacesTheFileAndLeavesNoTemporary) {
  const usv::test::ScratchDir dir;
  const std::string file = dir.file("out.txt");
  usv::write_file_atomic(file, "first");
  usv::write_file_atomic(file, "second");
  EXPECT_EQ(read(file), "second");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});
  EXPECT_THROW(usv::write_file_atomic(dir.file("no/such/folder.txt"), "x"), usv::InputError);
}

TEST(IoFiles, AStaleTemporaryOfADeadWriterIsRemoved) {
  const usv::test::ScratchDir dir;
  const std::string file = dir.file("policy.usvpol");
  const std::string stale = file + ".tmp." + std::to_string(dead_pid());
  std::ofstream(stale) << "half a policy";
  usv::write_file_atomic(file, "whole");
  EXPECT_EQ(read(file), "whole");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"policy.usvpol"});
}

TEST(IoFiles, ALiveWritersTemporaryAndOtherFilesAreKept) {
  const usv::test::ScratchDir dir;
  const std::string file = dir.file("metrics.csv");
  const LiveChild writer;
  ASSERT_EQ(::kill(writer.pid, 0), 0);
  const pid_t gone = dead_pid();
  const std::string live = file + ".tmp." + std::to_string(writer.pid);
  // another file's stale temporary is its own write's to remove; names that only look alike
  // are no temporaries at all
  const std::string other = dir.file("checkpoint.usvckpt.tmp." + std::to_string(gone));
  const std::string lookalike = file + ".tmp.12ab";
  const std::string longer = file + ".tmp." + std::to_string(gone) + ".keep";
  for (const std::string& path : {live, other, lookalike, longer}) std::ofstream(path) << "x";
  usv::write_file_atomic(file, "rows");
  EXPECT_EQ(read(file), "rows");
  const std::vector<std::string> entries = dir.entries();
  EXPECT_EQ(entries.size(), 5u);
  for (const std::string& path : {live, other, lookalike, longer}) {
    EXPECT_EQ(read(path), "x") << path;
  }
}

}  // namespace
