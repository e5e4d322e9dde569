#pragma once
// Kills a running `usv` at chosen points, for the crash-safety tests (docs/reliability.md): after
// a delay, or while it writes a file atomically. write_file_atomic writes "<file>.tmp.<pid>"
// and renames it into place; an inotify watch sees the temporary appear, the process is stopped
// (SIGSTOP, waited for), and if the temporary is still there the kill lands inside the write.

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <poll.h>
#include <string>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace usv::test {

/// `usv <arguments>` started in the background, output to `log`.
inline pid_t spawn_usv(const std::vector<std::string>& arguments, const std::string& log) {
  const std::string program = std::string(std::getenv("USV_BINARY_DIR")) + "/usv";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv{const_cast<char*>(program.c_str())};
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

/// How a killed or finished process ended.
struct Ending {
  bool killed = false;    // by our SIGKILL (else it exited by itself)
  int exit_code = -1;     // when it exited
  bool in_write = false;  // the kill landed while a temporary file was being written
};

/// Waits for the process to exit; returns its exit code.
inline int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// Kills `pid` after `delay` unless it exits first.
inline Ending kill_after(pid_t pid, std::chrono::microseconds delay) {
  const auto until = std::chrono::steady_clock::now() + delay;
  int status = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      return Ending{false, WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)};
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return Ending{true};
}

/// Kills `pid` when the `nth` temporary of `file` (in its folder) appears, unless it exits
/// first; `in_write` says whether the temporary was still unrenamed when the process stopped.
inline Ending kill_in_write(pid_t pid, const std::string& file, int nth) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(file).parent_path();
  const std::string prefix = fs::path(file).filename().string() + ".tmp.";
  // a fresh run creates its folder only after it starts: watching a folder that does not exist
  // yet would see none of its writes (and the kill would never land)
  std::error_code error;
  fs::create_directories(dir, error);
  const int fd = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  ::inotify_add_watch(fd, dir.c_str(), IN_CREATE);
  int seen = 0, status = 0;
  alignas(inotify_event) char buffer[4096];
  while (true) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      ::close(fd);
      return Ending{false, WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)};
    }
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 2) <= 0) continue;
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    for (ssize_t i = 0; i < n;) {
      const auto* event = reinterpret_cast<const inotify_event*>(buffer + i);
      i += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
      if (event->len == 0 || std::string(event->name).rfind(prefix, 0) != 0) continue;
      if (++seen < nth) continue;
      ::kill(pid, SIGSTOP);
      ::waitpid(pid, &status, WUNTRACED);
      if (!WIFSTOPPED(status)) {  // it exited before the stop landed
        ::close(fd);
        return Ending{false, WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)};
      }
      const bool in_write = fs::exists(dir / event->name);
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      ::close(fd);
      return Ending{true, -1, in_write};
    }
  }
}

}  // namespace usv::test
