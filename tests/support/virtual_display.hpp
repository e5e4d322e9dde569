#pragma once
// A display for the tests that open X windows (teleop, viewer): the one in DISPLAY, or else a
// virtual one this test process starts (Xvfb picks a free display number; stopped when the
// process exits), so a bare `ctest` passes on a machine without X. Without Xvfb the tests skip
// with a message, except under CI, which must run them (tools/quickstart.sh installs xvfb).

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace usv::test {

class VirtualDisplay {
 public:
  /// Empty when a display is available (DISPLAY set, or Xvfb started); else why not.
  static const std::string& unavailable() {
    static VirtualDisplay display;
    return display.why_;
  }

 private:
  VirtualDisplay() {
    const char* current = std::getenv("DISPLAY");
    if (current != nullptr && *current != '\0') return;
    int pipe_fds[2];
    if (::pipe(pipe_fds) != 0) {
      why_ = "no DISPLAY, and no pipe for Xvfb";
      return;
    }
    pid_ = ::fork();
    if (pid_ == 0) {
      ::close(pipe_fds[0]);
      const std::string fd = std::to_string(pipe_fds[1]);
      std::freopen("/dev/null", "w", stderr);
      std::freopen("/dev/null", "w", stdout);
      ::execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x800x24", "-nolisten",
               "tcp", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(pipe_fds[1]);
    // Xvfb writes its display number to the pipe once it accepts clients; EOF means it failed
    std::string number;
    char c;
    while (::read(pipe_fds[0], &c, 1) == 1 && c != '\n') number += c;
    ::close(pipe_fds[0]);
    if (number.empty()) {
      int status = 0;
      ::waitpid(pid_, &status, 0);
      pid_ = -1;
      why_ = WIFEXITED(status) && WEXITSTATUS(status) == 127
                 ? "no DISPLAY and no Xvfb installed (apt-get install xvfb)"
                 : "no DISPLAY, and Xvfb did not start";
      return;
    }
    ::setenv("DISPLAY", (":" + number).c_str(), 1);
  }
  ~VirtualDisplay() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  pid_t pid_ = -1;
  std::string why_;
};

}  // namespace usv::test

// First statement of a test that opens windows: gets a display or skips (fails under CI).
#define USV_REQUIRE_DISPLAY()                                                       \
  do {                                                                              \
    const std::string& usv_no_display = ::usv::test::VirtualDisplay::unavailable(); \
    if (!usv_no_display.empty()) {                                                  \
      if (std::getenv("CI") != nullptr) FAIL() << usv_no_display << " (CI)";        \
      GTEST_SKIP() << usv_no_display;                                               \
    }                                                                               \
  } while (0)
